// Unit tests of the matrix package (renderer/math/transform.h): every constructor against
// GLM's own and against values worked out by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include <glm/gtc/epsilon.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/vector_relational.hpp>

#include "renderer/math/transform.h"
#include "tests/support/matrices.h"

using namespace zbuf;

namespace {

bool near(const glm::dmat4& a, const glm::dmat4& b, double tol = 1e-12) { return test::nearlyEqual(a, b, tol); }

double rad(double deg) { return deg * std::numbers::pi / 180; }

}  // namespace

TEST_CASE("translation matches glm::translate and moves points", "[math]") {
  const glm::dvec3 t(1.5, -2, 7);
  CHECK(near(translation(t), glm::translate(glm::dmat4(1), t)));
  const glm::dvec4 p = translation(t) * glm::dvec4(1, 1, 1, 1);
  CHECK(p == glm::dvec4(2.5, -1, 8, 1));
}

TEST_CASE("rotations match glm::rotate about each axis, in degrees", "[math]") {
  for (double deg : {0.0, 30.0, 90.0, -135.0, 270.0, 1000.0}) {
    CAPTURE(deg);
    CHECK(near(rotationX(deg), glm::rotate(glm::dmat4(1), rad(deg), glm::dvec3(1, 0, 0))));
    CHECK(near(rotationY(deg), glm::rotate(glm::dmat4(1), rad(deg), glm::dvec3(0, 1, 0))));
    CHECK(near(rotationZ(deg), glm::rotate(glm::dmat4(1), rad(deg), glm::dvec3(0, 0, 1))));
  }
}

TEST_CASE("a quarter turn about z takes x to y, counter-clockwise (right-handed)", "[math]") {
  const glm::dvec4 p = rotationZ(90) * glm::dvec4(1, 0, 0, 1);
  CHECK(p.x == Approx(0).margin(1e-15));
  CHECK(p.y == Approx(1));
  const glm::dvec4 q = rotationX(90) * glm::dvec4(0, 1, 0, 1);  // y to z
  CHECK(q.z == Approx(1));
  const glm::dvec4 s = rotationY(90) * glm::dvec4(0, 0, 1, 1);  // z to x
  CHECK(s.x == Approx(1));
}

TEST_CASE("frustum matches glm::frustum and the glFrustum matrix entry by entry", "[math]") {
  const double l = -1.2, r = 0.8, b = -0.5, t = 0.75, n = 2, f = 9;
  const glm::dmat4 m = frustum(l, r, b, t, n, f);
  CHECK(near(m, glm::frustum(l, r, b, t, n, f)));
  // glm indexes [column][row].
  CHECK(m[0][0] == Approx(2 * n / (r - l)));
  CHECK(m[2][0] == Approx((r + l) / (r - l)));
  CHECK(m[1][1] == Approx(2 * n / (t - b)));
  CHECK(m[2][1] == Approx((t + b) / (t - b)));
  CHECK(m[2][2] == Approx(-(f + n) / (f - n)));
  CHECK(m[3][2] == Approx(-2 * f * n / (f - n)));
  CHECK(m[2][3] == -1);
  CHECK(m[3][3] == 0);
}

TEST_CASE("the near and far planes map to NDC z = -1 and +1", "[math]") {
  const glm::dmat4 m = frustum(-1, 1, -1, 1, 2, 10);
  const glm::dvec4 pn = m * glm::dvec4(0, 0, -2, 1), pf = m * glm::dvec4(0, 0, -10, 1);
  CHECK(pn.z / pn.w == Approx(-1));
  CHECK(pf.z / pf.w == Approx(1));
  const glm::dvec4 corner = m * glm::dvec4(1, 1, -2, 1);  // the near window's corner
  CHECK(corner.x / corner.w == Approx(1));
  CHECK(corner.y / corner.w == Approx(1));
}

TEST_CASE("perspective matches glm::perspective", "[math]") {
  for (double fov : {10.0, 40.0, 90.0, 170.0}) {
    CAPTURE(fov);
    CHECK(near(perspective(fov, 4.0 / 3.0, 0.5, 20), glm::perspective(rad(fov), 4.0 / 3.0, 0.5, 20.0)));
  }
}

TEST_CASE("the sub-pixel frustum shifts the image by exactly the asked fraction of a pixel", "[math]") {
  const int w = 200, h = 100;
  const double l = -2, r = 2, b = -1, t = 1, n = 1, f = 5;
  const glm::dmat4 base = frustum(l, r, b, t, n, f);
  const glm::dmat4 shifted = subpixelFrustum(l, r, b, t, n, f, 0.25, -0.375, w, h);
  for (const glm::dvec4 p : {glm::dvec4(0.3, 0.2, -2, 1), glm::dvec4(-1, 0.5, -4.5, 1)}) {
    const glm::dvec4 a = base * p, s = shifted * p;
    const double dxPixels = (s.x / s.w - a.x / a.w) * w / 2;
    const double dyPixels = (s.y / s.w - a.y / a.w) * h / 2;
    CHECK(dxPixels == Approx(0.25));
    CHECK(dyPixels == Approx(-0.375));
  }
  CHECK(near(subpixelFrustum(l, r, b, t, n, f, 0, 0, w, h), base));
}

TEST_CASE("ortho matches glm::ortho and maps its volume onto the NDC cube", "[math][projection]") {
  CHECK(near(ortho(-2, 3, -1, 1.5, -0.5, 7), glm::ortho(-2.0, 3.0, -1.0, 1.5, -0.5, 7.0)));
  const glm::dmat4 p = ortho(-2, 3, -1, 1.5, -0.5, 7);
  CHECK(glm::all(glm::epsilonEqual(p * glm::dvec4(-2, -1, 0.5, 1), glm::dvec4(-1, -1, -1, 1), 1e-12)));
  CHECK(glm::all(glm::epsilonEqual(p * glm::dvec4(3, 1.5, -7, 1), glm::dvec4(1, 1, 1, 1), 1e-12)));
  // The sub-pixel shift moves the image by (pixdx, pixdy) pixels.
  const glm::dmat4 s = subpixelOrtho(-2, 3, -1, 1.5, -0.5, 7, 0.25, -0.5, 100, 50);
  const glm::dvec4 a = p * glm::dvec4(0.3, 0.2, -1, 1), b = s * glm::dvec4(0.3, 0.2, -1, 1);
  CHECK((b.x - a.x) * 100 / 2 == Approx(0.25));
  CHECK((b.y - a.y) * 50 / 2 == Approx(-0.5));
}

TEST_CASE("the oblique shear keeps the centre plane and moves depth along (cos phi, sin phi)",
          "[math][projection]") {
  const double d1 = 4, L = 0.5, phi = 30;
  const glm::dmat4 s = obliqueShear(L, phi, d1);
  const glm::dvec4 onPlane = s * glm::dvec4(1.25, -0.5, -d1, 1);
  CHECK(glm::all(glm::epsilonEqual(onPlane, glm::dvec4(1.25, -0.5, -d1, 1), 1e-12)));
  const double d = 3;  // behind the centre plane
  const glm::dvec4 behind = s * glm::dvec4(1.25, -0.5, -d1 - d, 1);
  CHECK(behind.x - 1.25 == Approx(L * d * std::cos(rad(phi))));
  CHECK(behind.y + 0.5 == Approx(L * d * std::sin(rad(phi))));
  CHECK(behind.z == -d1 - d);
}
