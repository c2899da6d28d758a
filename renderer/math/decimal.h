// Stage: math. A double in, the shortest decimal that reads back as the same double out:
// how command lines and option values print numbers, so that a printed view reproduces the
// very same matrices.
#pragma once

#include <charconv>
#include <string>

namespace zbuf {

inline std::string roundTripDecimal(double value) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  return ec == std::errc() ? std::string(buf, end) : std::string("nan");
}

}  // namespace zbuf
