// Stage: scene. See scene_file.h. POSIX read(2), not iostreams: it reads pipes and devices
// in bounded chunks and tells errors apart from the end of the file.
#include "renderer/scene/scene_file.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "renderer/scene/load_scene.h"

namespace zbuf {

SceneFile::SceneFile(const std::string& path, std::uint64_t maxBytes) : path_(path), maxBytes_(maxBytes) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw SceneError(path + ": cannot open (" + std::strerror(errno) + ")");
  struct stat st {};
  if (::fstat(fd_, &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      ::close(fd_);
      fd_ = -1;
      throw SceneError(path + ": is a directory");
    }
    regular_ = S_ISREG(st.st_mode);
    if (regular_) statSize_ = std::uint64_t(st.st_size);
  }
  readMore(kSceneFileHeadBytes);
}

SceneFile::~SceneFile() {
  if (fd_ >= 0) ::close(fd_);
}

void SceneFile::tooLarge(const std::string& size) const {
  throw SceneError(path_ + ": the file is " + size + ", larger than a scene file may be: " + fileLimitHint(maxBytes_));
}

void SceneFile::readMore(std::size_t upTo) {
  char buf[1 << 16];
  while (!atEnd_ && bytes_.size() < upTo) {
    const std::size_t want = std::min(sizeof buf, upTo - bytes_.size());
    const ssize_t n = ::read(fd_, buf, want);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw SceneError(path_ + ": cannot read (" + std::strerror(errno) + ")");
    if (n == 0) {
      atEnd_ = true;
      break;
    }
    bytes_.append(buf, std::size_t(n));
  }
}

void SceneFile::checkSize() const {
  // A regular file says its size: refuse before reading (sparse files cost nothing to make).
  if (regular_ && statSize_ > maxBytes_) tooLarge(std::to_string(statSize_ >> 20) + " MiB");
}

std::string SceneFile::readAll() {
  checkSize();
  if (regular_) bytes_.reserve(std::size_t(statSize_));
  // One byte past the limit tells "exactly at the limit" from "larger".
  readMore(std::size_t(std::min<std::uint64_t>(maxBytes_ + 1, SIZE_MAX)));
  if (bytes_.size() > maxBytes_) tooLarge("more than " + std::to_string(maxBytes_ >> 20) + " MiB");
  return std::move(bytes_);
}

}  // namespace zbuf
