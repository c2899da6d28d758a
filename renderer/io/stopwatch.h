// Stage: io, a utility of every floor. Time in milliseconds on the steady clock, as every
// timing zbuf prints or records is given, so that the conversion is written once.
#pragma once

#include <chrono>

namespace zbuf {

using SteadyTime = std::chrono::steady_clock::time_point;

inline double millisecondsOf(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

inline double millisecondsSince(SteadyTime start) { return millisecondsOf(std::chrono::steady_clock::now() - start); }

}  // namespace zbuf
