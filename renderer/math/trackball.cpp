// Stage: math. See trackball.h.
#include "renderer/math/trackball.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace zbuf {

glm::dvec3 arcballPoint(glm::dvec2 ball) {
  const double r2 = glm::dot(ball, ball);
  if (r2 >= 1.0) {
    const glm::dvec2 rim = ball / std::sqrt(r2);
    return {rim.x, rim.y, 0.0};
  }
  return {ball.x, ball.y, std::sqrt(1.0 - r2)};
}

glm::dquat arcballRotation(glm::dvec2 from, glm::dvec2 to) {
  const glm::dvec3 a = arcballPoint(from), b = arcballPoint(to);
  // Shoemake: q = (a . b, a x b) turns by twice the angle from a to b.
  const glm::dquat q(glm::dot(a, b), glm::cross(a, b));
  const double n = glm::length(q);
  return n > 0 ? q / n : glm::dquat(1, 0, 0, 0);
}

glm::dquat twistAbout(const glm::dquat& rotation, const glm::dvec3& axis) {
  const glm::dvec3 v(rotation.x, rotation.y, rotation.z);
  const glm::dvec3 p = glm::dot(v, axis) * axis;
  const glm::dquat twist(rotation.w, p.x, p.y, p.z);
  const double n = glm::length(twist);
  return n > 1e-15 ? twist / n : glm::dquat(1, 0, 0, 0);
}

double twistAngle(const glm::dquat& twist, const glm::dvec3& axis) {
  const double s = glm::dot(glm::dvec3(twist.x, twist.y, twist.z), axis);
  return 2.0 * std::atan2(s, twist.w);
}

double snapAngle(double angle, double step) { return step > 0 ? std::round(angle / step) * step : angle; }

glm::dquat applyWorldRotation(const glm::dquat& local, const glm::dquat& parentWorld, const glm::dquat& delta) {
  return glm::normalize(glm::inverse(parentWorld) * delta * parentWorld * local);
}

}  // namespace zbuf
