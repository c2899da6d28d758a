// Unit tests of the view (renderer/view/view.h): the slider parameters of contract
// section 2, their validation, and the camera anchor.
#include <catch2/catch.hpp>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "renderer/math/transform.h"
#include "tests/support/matrices.h"
#include "renderer/view/view.h"

using namespace zbuf;

namespace {
bool near(const glm::dmat4& a, const glm::dmat4& b, double tol = 1e-9) { return test::nearlyEqual(a, b, tol); }
}  // namespace

TEST_CASE("near and far planes sit d2/2 either side of the frustum centre", "[view]") {
  ViewParams p;
  p.d1 = 10, p.d2 = 6, p.fov = 60, p.width = 400, p.height = 200;
  const ViewMatrices m = makeViewMatrices(p, std::nullopt);
  CHECK(m.frustum.zNear == 7);
  CHECK(m.frustum.zFar == 13);
  CHECK(m.frustum.top == Approx(7 * std::tan(30 * 3.14159265358979 / 180)));
  CHECK(m.frustum.right == Approx(2 * m.frustum.top));
  CHECK(near(m.clipFromEye, glm::perspective(60 * 3.14159265358979323846 / 180, 2.0, 7.0, 13.0)));
}

TEST_CASE("the modelview is T(t) T(0,0,-d1) Rz Ry Rx, turning the scene about the frustum centre", "[view]") {
  ViewParams p;
  p.d1 = 8, p.d2 = 4, p.rx = 10, p.ry = 20, p.rz = 30, p.tx = 1, p.ty = 2, p.tz = 3;
  const ViewMatrices m = makeViewMatrices(p, std::nullopt);
  const glm::dmat4 expected = translation({1, 2, 3}) * translation({0, 0, -8}) * rotationZ(30) *
                              rotationY(20) * rotationX(10);
  CHECK(near(m.eyeFromWorld, expected));
  // The world origin, the pivot, stays at the frustum centre whatever the rotation.
  ViewParams q = p;
  q.tx = q.ty = q.tz = 0;
  const glm::dvec4 centre = makeViewMatrices(q, std::nullopt).eyeFromWorld * glm::dvec4(0, 0, 0, 1);
  CHECK(centre.x == Approx(0).margin(1e-12));
  CHECK(centre.y == Approx(0).margin(1e-12));
  CHECK(centre.z == Approx(-8));
}

TEST_CASE("bad view parameters are user errors that name the parameter", "[view][errors]") {
  ViewParams p;
  p.d1 = 1, p.d2 = 2;
  CHECK_THROWS_WITH(validate(p), Catch::Contains("d2 must be less than 2*d1"));
  p = ViewParams{};
  p.d1 = 0;
  CHECK_THROWS_WITH(validate(p), Catch::Contains("d1 must be positive"));
  p = ViewParams{};
  p.d2 = -1;
  CHECK_THROWS_WITH(validate(p), Catch::Contains("d2 must be positive"));
  for (double fov : {0.0, 180.0, -5.0, 200.0}) {
    p = ViewParams{};
    p.fov = fov;
    CHECK_THROWS_WITH(validate(p), Catch::Contains("fov must be between 0 and 180"));
  }
  p = ViewParams{};
  p.width = 0;
  CHECK_THROWS_WITH(validate(p), Catch::Contains("canvas must be at least 1x1"));
  p = ViewParams{};
  p.rx = std::nan("");
  CHECK_THROWS_WITH(validate(p), Catch::Contains("finite"));
  CHECK_NOTHROW(validate(ViewParams{}));
}

TEST_CASE("with a camera loaded, d1 = focal distance and no sliders give the camera's own view", "[view][camera]") {
  Camera cam;
  cam.position = {3, 4, 5};
  cam.viewDirection = {-0.5f, -0.6f, -0.7f};
  cam.orthoUp = {0, 1, 0};
  cam.focalDistance = 6;
  cam.verticalFov = 0.6f;
  Bounds3 bounds;
  bounds.add(glm::dvec3(-1, -1, -1));
  bounds.add(glm::dvec3(1, 1, 1));
  const ViewParams p = viewForCamera(cam, bounds, ViewParams{});
  CHECK(p.d1 == 6);
  CHECK(p.fov == Approx(0.6 * 180 / 3.14159265358979));
  const ViewMatrices m = makeViewMatrices(p, cam);
  const glm::dvec3 eye(cam.position);
  const glm::dmat4 lookAt = glm::lookAtRH(eye, eye + glm::dvec3(cam.viewDirection), glm::dvec3(0, 1, 0));
  CHECK(near(m.eyeFromWorld, lookAt));
}

TEST_CASE("the fitted d2 keeps the scene's bounding sphere between near and far", "[view][camera]") {
  Camera cam;
  cam.position = {0, 0, 10};
  cam.viewDirection = {0, 0, -1};
  cam.focalDistance = 10;
  Bounds3 bounds;
  bounds.add(glm::dvec3(-1, -2, -3));
  bounds.add(glm::dvec3(1, 2, 3));
  const ViewParams p = viewForCamera(cam, bounds, ViewParams{});
  const double rho = std::sqrt(1 + 4 + 9.0);
  CHECK(p.d2 == Approx(2.02 * rho));
  CHECK(p.d1 - p.d2 / 2 < 10 - rho);
  CHECK(p.d1 + p.d2 / 2 > 10 + rho);
  SECTION("capped so that the near plane stays in front of the observer") {
    cam.focalDistance = 1;
    const ViewParams q = viewForCamera(cam, bounds, ViewParams{});
    CHECK(q.d2 == Approx(2 * 1 * (1 - 1e-3)));
    CHECK_NOTHROW(validate(q));
  }
  SECTION("no scene: d2 = d1") {
    CHECK(viewForCamera(cam, Bounds3{}, ViewParams{}).d2 == 10);
  }
}

TEST_CASE("A parallel projection keeps the scene's size on the centre plane", "[view][projection]") {
  ViewParams v;
  v.width = 400, v.height = 300, v.d1 = 6, v.d2 = 3, v.fov = 50;
  const ViewMatrices persp = makeViewMatrices(v, std::nullopt);
  for (Projection kind : {Projection::Orthographic, Projection::Oblique}) {
    ViewParams w = v;
    w.projection.kind = kind;
    const ViewMatrices par = makeViewMatrices(w, std::nullopt);
    // A point at the frustum centre's depth (world z = 0 with no rotation) lands where the
    // perspective puts it.
    for (const glm::dvec4 p : {glm::dvec4(0.7, -0.4, 0, 1), glm::dvec4(-1.9, 1.1, 0, 1)}) {
      const glm::dvec4 a = persp.clipFromEye * persp.eyeFromWorld * p, b = par.clipFromEye * par.eyeFromWorld * p;
      CHECK(b.w == 1);
      CHECK(b.x == Approx(a.x / a.w));
      CHECK(b.y == Approx(a.y / a.w));
    }
  }
}

TEST_CASE("A parallel volume may reach behind the observer, a frustum may not", "[view][projection]") {
  ViewParams v;
  v.d1 = 1, v.d2 = 4;
  CHECK_THROWS_WITH(makeViewMatrices(v, std::nullopt), Catch::Contains("d2 must be less than 2*d1"));
  v.projection.kind = Projection::Orthographic;
  const ViewMatrices m = makeViewMatrices(v, std::nullopt);
  CHECK(m.frustum.zNear == -1);
  // Eye z = +0.5 (behind the observer) is inside: z_ndc in (-1, 1).
  const glm::dvec4 c = m.clipFromEye * glm::dvec4(0, 0, 0.5, 1);
  CHECK(c.z > -1);
  CHECK(c.z < 1);
}

TEST_CASE("Projection options parse and print back", "[view][projection]") {
  ProjectionParams q;
  CHECK(parseAxonometric("isometric", q));
  CHECK(q.alpha == Approx(std::atan(1 / std::sqrt(2.0)) * 180 / 3.14159265358979323846));
  CHECK(axonometricArgument(q) == "isometric");
  CHECK(parseAxonometric("dimetric:20,45", q));
  CHECK(q.alpha == 20);
  CHECK(parseAxonometric(axonometricArgument(q), q));
  CHECK(q.beta == 45);
  CHECK_FALSE(parseAxonometric("dimetric:20", q));
  CHECK(parseOblique("cabinet", q));
  CHECK(q.length == 0.5);
  CHECK(obliqueArgument(q) == "cabinet");
  CHECK(parseOblique("0.7,30", q));
  CHECK(obliqueArgument(q) == "0.7,30");
  CHECK(parseOblique("2", q));
  CHECK(q.phi == 45);
  CHECK_FALSE(parseOblique("far", q));
  CHECK(parseProjection("oblique") == Projection::Oblique);
  CHECK_FALSE(parseProjection("fisheye"));
  CHECK(parseObliqueFace("zy") == ObliqueFace::ZY);
}
