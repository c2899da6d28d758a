// Stage: math. The plain data that both the scene (which reads it from Composer files) and
// the view (which turns it into a modelview) share, so that neither depends on the other.
#pragma once

#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <limits>

namespace zbuf {

// A Composer camera: the observer's position, the direction it looks, the up vector, the
// distance to the point of interest, and the full vertical field of view in radians.
struct Camera {
  glm::vec3 position{0, 0, 0};
  glm::vec3 viewDirection{0, 0, -1};
  float focalDistance = 1;
  glm::vec3 orthoUp{0, 1, 0};
  float verticalFov = 0.785398f;

  bool operator==(const Camera&) const = default;
};

// An axis-aligned box; empty until a point is added.
struct Bounds3 {
  glm::dvec3 lo{std::numeric_limits<double>::infinity()};
  glm::dvec3 hi{-std::numeric_limits<double>::infinity()};

  bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
  void add(const glm::dvec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void add(const Bounds3& b) {
    if (!b.empty()) {
      add(b.lo);
      add(b.hi);
    }
  }
};

}  // namespace zbuf
