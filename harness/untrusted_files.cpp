// Files from untrusted folders. See untrusted_files.h.
#include "harness/untrusted_files.h"

#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace zbuf {

std::string readUntrustedFile(const std::string& path, std::size_t maxBytes) {
  // O_NOFOLLOW refuses a link; O_NONBLOCK keeps a FIFO from blocking the open, and fstat then
  // refuses it as not regular.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    if (e == ELOOP) throw std::runtime_error(path + ": is a symbolic link, which is not followed");
    if (e == ENOENT) throw std::runtime_error(path + ": not there");
    throw std::runtime_error(path + ": cannot be read");
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw std::runtime_error(path + ": not a regular file");
  }
  if (std::size_t(st.st_size) > maxBytes) {
    ::close(fd);
    throw std::runtime_error(path + ": " + std::to_string(st.st_size) + " bytes, more than the " +
                             std::to_string(maxBytes) + " allowed");
  }
  std::string bytes(std::size_t(st.st_size), '\0');
  std::size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += std::size_t(n);
  }
  ::close(fd);
  bytes.resize(got);  // a file that shrank while read is read as far as it goes
  return bytes;
}

bool isPlainRelativePath(const std::string& relative) {
  if (relative.empty() || relative.front() == '/' || relative.find('\0') != std::string::npos) return false;
  std::size_t start = 0;
  while (start <= relative.size()) {
    const std::size_t end = std::min(relative.find('/', start), relative.size());
    const std::string part = relative.substr(start, end - start);
    if (part.empty() || part == "." || part == "..") return false;
    start = end + 1;
  }
  return true;
}

namespace {

bool isRealFolder(const fs::path& p) {
  std::error_code ec;
  return fs::symlink_status(p, ec).type() == fs::file_type::directory;
}

std::size_t copyTree(const fs::path& from, const fs::path& to, std::size_t maxFileBytes, int depthLeft) {
  std::size_t copied = 0;
  std::error_code ec;
  fs::create_directories(to);
  for (const fs::directory_entry& e : fs::directory_iterator(from, ec)) {
    const fs::file_type type = e.symlink_status(ec).type();
    if (type == fs::file_type::directory) {
      if (depthLeft > 0) copied += copyTree(e.path(), to / e.path().filename(), maxFileBytes, depthLeft - 1);
    } else if (type == fs::file_type::regular) {
      std::string bytes;
      try {
        bytes = readUntrustedFile(e.path().string(), maxFileBytes);
      } catch (const std::runtime_error&) {
        continue;  // replaced by a link or grown too large since it was listed: not copied
      }
      const fs::path target = to / e.path().filename();
      std::ofstream out(target, std::ios::binary | std::ios::trunc);
      out.write(bytes.data(), std::streamsize(bytes.size()));
      if (!out) throw std::runtime_error(target.string() + ": cannot be written");
      ++copied;
    }
  }
  return copied;
}

}  // namespace

std::size_t copyRegularFiles(const std::string& base, const std::string& relative, const std::string& to,
                             std::size_t maxFileBytes, int maxDepth) {
  if (!isPlainRelativePath(relative)) return 0;
  fs::path p = base;
  if (!isRealFolder(p)) return 0;
  for (const fs::path& part : fs::path(relative)) {
    p /= part;
    if (!isRealFolder(p)) return 0;  // not there, or a link out of the folder
  }
  return copyTree(p, to, maxFileBytes, maxDepth);
}

}  // namespace zbuf
