// Stage: harness, files from folders the harness does not trust (a shard's or a baseline's
// --out folder, written on another machine or by anyone). In: paths; out: their bytes, or
// their pictures copied. Nothing here follows a symbolic link, opens a FIFO or device (which
// could hang the run), or reads more than a stated size, so such a folder cannot make the
// harness read what it should not or stop.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace zbuf {

// The bytes of `path` when it is a regular file (not a link to one) of at most `maxBytes`;
// throws std::runtime_error naming the path otherwise.
std::string readUntrustedFile(const std::string& path, std::size_t maxBytes);

// True when `relative` is a path below a folder: not empty, not absolute, no "." or ".."
// component, no empty component, no NUL byte.
bool isPlainRelativePath(const std::string& relative);

// Copies the regular files below `from` (links and special files skipped, at most `maxDepth`
// folders deep, each file at most `maxFileBytes`) into `to`, replacing files of the same name.
// Every folder on the way from `base` to `from` must be a real folder, not a link. Returns how
// many files were copied; throws std::runtime_error for a file that cannot be written.
std::size_t copyRegularFiles(const std::string& base, const std::string& relative, const std::string& to,
                             std::size_t maxFileBytes, int maxDepth = 4);

}  // namespace zbuf
