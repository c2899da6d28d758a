// Stage: math. See transform.h. The matrices are written out entry by entry, as the
// handout's matrix package is, so that each can be checked against the papers by eye and
// against GLM's own constructors by the tests.
#include "renderer/math/transform.h"

#include <cmath>
#include <numbers>

namespace zbuf {
namespace {

double radians(double degrees) { return degrees * (std::numbers::pi / 180.0); }

// glm matrices are indexed m[column][row].
glm::dmat4 fromRows(double r00, double r01, double r02, double r03,  //
                    double r10, double r11, double r12, double r13,  //
                    double r20, double r21, double r22, double r23,  //
                    double r30, double r31, double r32, double r33) {
  glm::dmat4 m;
  m[0] = {r00, r10, r20, r30};
  m[1] = {r01, r11, r21, r31};
  m[2] = {r02, r12, r22, r32};
  m[3] = {r03, r13, r23, r33};
  return m;
}

}  // namespace

glm::dmat4 translation(const glm::dvec3& t) {
  return fromRows(1, 0, 0, t.x,  //
                  0, 1, 0, t.y,  //
                  0, 0, 1, t.z,  //
                  0, 0, 0, 1);
}

glm::dmat4 rotationX(double degrees) {
  const double c = std::cos(radians(degrees)), s = std::sin(radians(degrees));
  return fromRows(1, 0, 0, 0,   //
                  0, c, -s, 0,  //
                  0, s, c, 0,   //
                  0, 0, 0, 1);
}

glm::dmat4 rotationY(double degrees) {
  const double c = std::cos(radians(degrees)), s = std::sin(radians(degrees));
  return fromRows(c, 0, s, 0,   //
                  0, 1, 0, 0,   //
                  -s, 0, c, 0,  //
                  0, 0, 0, 1);
}

glm::dmat4 rotationZ(double degrees) {
  const double c = std::cos(radians(degrees)), s = std::sin(radians(degrees));
  return fromRows(c, -s, 0, 0,  //
                  s, c, 0, 0,   //
                  0, 0, 1, 0,   //
                  0, 0, 0, 1);
}

glm::dmat4 rotation(const glm::dvec3& axis, double degrees) {
  const double length = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
  if (length == 0 || degrees == 0) return glm::dmat4(1.0);
  const double x = axis.x / length, y = axis.y / length, z = axis.z / length;
  const double c = std::cos(radians(degrees)), s = std::sin(radians(degrees)), k = 1 - c;
  return fromRows(x * x * k + c, x * y * k - z * s, x * z * k + y * s, 0,  //
                  y * x * k + z * s, y * y * k + c, y * z * k - x * s, 0,  //
                  z * x * k - y * s, z * y * k + x * s, z * z * k + c, 0,  //
                  0, 0, 0, 1);
}

glm::dmat4 scaling(const glm::dvec3& v) {
  return fromRows(v.x, 0, 0, 0,  //
                  0, v.y, 0, 0,  //
                  0, 0, v.z, 0,  //
                  0, 0, 0, 1);
}

glm::dmat4 frustum(double l, double r, double b, double t, double n, double f) {
  return fromRows(2 * n / (r - l), 0, (r + l) / (r - l), 0,  //
                  0, 2 * n / (t - b), (t + b) / (t - b), 0,  //
                  0, 0, -(f + n) / (f - n), -2 * f * n / (f - n),  //
                  0, 0, -1, 0);
}

glm::dmat4 perspective(double fovyDegrees, double aspect, double n, double f) {
  const double top = n * std::tan(radians(fovyDegrees) / 2);
  const double right = top * aspect;
  return frustum(-right, right, -top, top, n, f);
}

glm::dmat4 subpixelFrustum(double l, double r, double b, double t, double n, double f,
                           double pixdx, double pixdy, int width, int height) {
  const double dx = -pixdx * (r - l) / width;
  const double dy = -pixdy * (t - b) / height;
  return frustum(l + dx, r + dx, b + dy, t + dy, n, f);
}

glm::dmat4 ortho(double l, double r, double b, double t, double n, double f) {
  return fromRows(2 / (r - l), 0, 0, -(r + l) / (r - l),  //
                  0, 2 / (t - b), 0, -(t + b) / (t - b),  //
                  0, 0, -2 / (f - n), -(f + n) / (f - n),  //
                  0, 0, 0, 1);
}

glm::dmat4 subpixelOrtho(double l, double r, double b, double t, double n, double f, double pixdx, double pixdy,
                         int width, int height) {
  const double dx = -pixdx * (r - l) / width;
  const double dy = -pixdy * (t - b) / height;
  return ortho(l + dx, r + dx, b + dy, t + dy, n, f);
}

glm::dmat4 obliqueShear(double length, double phiDegrees, double d1) {
  const double a = length * std::cos(radians(phiDegrees)), b = length * std::sin(radians(phiDegrees));
  return fromRows(1, 0, -a, -a * d1,  //
                  0, 1, -b, -b * d1,  //
                  0, 0, 1, 0,         //
                  0, 0, 0, 1);
}

}  // namespace zbuf
