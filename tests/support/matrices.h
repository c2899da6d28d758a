// Test support: matrices equal within a relative tolerance, entry by entry.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/mat4x4.hpp>

namespace zbuf::test {

inline bool nearlyEqual(const glm::dmat4& a, const glm::dmat4& b, double tol) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (std::abs(a[c][r] - b[c][r]) > tol * std::max(1.0, std::abs(b[c][r]))) return false;
  return true;
}

}  // namespace zbuf::test
