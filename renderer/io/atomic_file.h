// Stage: io. Bytes in, a file out: written beside the target and renamed over it, so that a
// failed write never leaves half a file, nor destroys the input when the target is the input.
#pragma once

#include <string>
#include <string_view>

namespace zbuf {

// Throws std::runtime_error naming `path` ("PATH: cannot write (why)"); the staged file is
// removed on a failure.
void writeFileAtomically(const std::string& path, std::string_view bytes);

}  // namespace zbuf
