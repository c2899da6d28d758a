// Stage: scene. A path in, the file's bytes out, with bounded work on any input: the head
// (the first bytes) is read first so that a caller can reject a file by its header before
// the rest is read, and no more than a stated number of bytes is ever read, whatever the
// file claims (a sparse 2 GB file, a link to /dev/zero, a pipe that never ends). Pipes,
// FIFOs and /dev/stdin work: the head is kept, not read twice.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "renderer/scene/limits.h"

namespace zbuf {

// How many bytes of the head are read before the rest: enough for any header line.
constexpr std::size_t kSceneFileHeadBytes = 4096;

class SceneFile {
 public:
  // Opens `path` and reads its head. Throws SceneError ("PATH: cannot open (reason)", "PATH:
  // is a directory").
  SceneFile(const std::string& path, std::uint64_t maxBytes);
  ~SceneFile();
  SceneFile(const SceneFile&) = delete;
  SceneFile& operator=(const SceneFile&) = delete;

  const std::string& path() const { return path_; }
  std::string_view head() const { return bytes_; }
  bool regular() const { return regular_; }  // a regular file (not a pipe, FIFO or device)
  bool empty() const { return bytes_.empty() && atEnd_; }

  // Throws SceneError naming the file and the limit when a regular file is larger than
  // maxBytes (for a reader that opens the file itself, such as Assimp).
  void checkSize() const;

  // The whole file, head included. Throws SceneError naming the file and the limit when it
  // is (or turns out to be) larger than maxBytes.
  std::string readAll();

 private:
  [[noreturn]] void tooLarge(const std::string& size) const;
  void readMore(std::size_t upTo);

  std::string path_;
  std::uint64_t maxBytes_;
  int fd_ = -1;
  bool regular_ = false, atEnd_ = false;
  std::uint64_t statSize_ = 0;
  std::string bytes_;
};

}  // namespace zbuf
