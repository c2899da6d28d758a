// Unit tests of the trackball and rotation helpers (math/trackball.h).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "renderer/math/trackball.h"

using namespace zbuf;

TEST_CASE("An arcball drag turns the ball's point under the mouse to the point it is dragged to",
          "[math][trackball]") {
  const glm::dvec2 from(0.1, -0.2), to(0.4, 0.3);
  const glm::dquat q = arcballRotation(from, to);
  // Shoemake's arcball turns by twice the arc: the first point goes past the second by the
  // same arc, and the rotation's axis is perpendicular to both.
  const glm::dvec3 a = arcballPoint(from), b = arcballPoint(to);
  const glm::dvec3 axis = glm::normalize(glm::cross(a, b));
  CHECK(std::abs(glm::dot(glm::axis(q), axis)) == Approx(1).epsilon(1e-9));
  CHECK(glm::angle(q) == Approx(2 * std::acos(glm::dot(a, b))).epsilon(1e-9));
  // There and back is no rotation.
  const glm::dquat back = arcballRotation(to, from) * q;
  CHECK(std::abs(back.w) == Approx(1).epsilon(1e-12));
  // Outside the ball the point is on the rim: the drag spins about the view axis.
  const glm::dvec3 rim = arcballPoint({3, 4});
  CHECK(rim == glm::dvec3(0.6, 0.8, 0));
  const glm::dquat spin = arcballRotation({2, 0}, {0, 2});
  CHECK(std::abs(glm::axis(spin).z) == Approx(1));
}

TEST_CASE("A thousand random trackball drags compose to a rotation that stays orthonormal to 1e-6",
          "[math][trackball]") {
  const unsigned seed = 20261215;
  INFO("seed " << seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  glm::dquat q(1, 0, 0, 0);
  const glm::dquat parent = glm::normalize(glm::dquat(0.3, 0.5, -0.2, 0.7));
  for (int i = 0; i < 1000; ++i) {
    const glm::dvec2 from{u(rng), u(rng)};  // drawn in order: a seed makes the same drags in every build
    const glm::dvec2 to{u(rng), u(rng)};
    const glm::dquat delta = arcballRotation(from, to);
    q = applyWorldRotation(q, parent, delta);
  }
  const glm::dmat3 m = glm::mat3_cast(q);
  const glm::dmat3 mtm = glm::transpose(m) * m;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) CHECK(std::abs(mtm[c][r] - (c == r ? 1.0 : 0.0)) < 1e-6);
  CHECK(glm::determinant(m) == Approx(1).epsilon(1e-6));
}

TEST_CASE("An axis constraint keeps only the turn about the axis, and snapping rounds it to the step",
          "[math][trackball]") {
  const glm::dvec3 z(0, 0, 1);
  const glm::dquat q = glm::angleAxis(0.7, glm::normalize(glm::dvec3(1, 2, 3)));
  const glm::dquat t = twistAbout(q, z);
  const glm::dvec3 axis = glm::axis(t);
  CHECK(std::abs(axis.z) == Approx(1));
  // The twist about z of a rotation about z is the rotation itself.
  const glm::dquat rz = glm::angleAxis(0.4, z);
  CHECK(twistAngle(twistAbout(rz, z), z) == Approx(0.4));
  const double step = std::numbers::pi / 12;  // 15 degrees
  CHECK(snapAngle(0.4, step) == Approx(2 * step));
  CHECK(snapAngle(-0.2, step) == Approx(-step));
  CHECK(snapAngle(0.4, 0) == 0.4);
}

TEST_CASE("A world rotation of a child of a rotated parent turns the child in the world, not in its parent",
          "[math][trackball]") {
  const glm::dquat parent = glm::angleAxis(std::numbers::pi / 2, glm::dvec3(0, 0, 1));
  const glm::dquat local(1, 0, 0, 0);
  const glm::dquat delta = glm::angleAxis(0.3, glm::dvec3(1, 0, 0));  // about world x
  const glm::dquat next = applyWorldRotation(local, parent, delta);
  const glm::dquat world = parent * next;
  const glm::dquat expected = delta * parent;
  CHECK(std::abs(glm::dot(world, expected)) == Approx(1).epsilon(1e-12));
}
