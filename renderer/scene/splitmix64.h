// Stage: scene. The random numbers of the generators (generators.cpp, fractals.cpp):
// SplitMix64 (Steele, Lea and Flood 2014), tiny, well mixed and fully specified, where the
// standard library's distributions are not, so a seed gives the same scene on every
// platform and compiler.
#pragma once

#include <cstdint>

namespace zbuf {

struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [-1, 1): 24 random bits, exact in float.
  float symmetric() { return static_cast<float>(next() >> 40) * (2.0f / 16777216.0f) - 1.0f; }
  // Uniform in [-1, 1): 53 random bits, exact in double.
  double symmetricDouble() { return double(next() >> 11) * (2.0 / 9007199254740992.0) - 1.0; }
};

}  // namespace zbuf
