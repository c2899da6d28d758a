// The mouse's navigation as slider values (renderer/session/navigation.h): Fit view puts
// every vertex of every bundled example and generator inside the view volume, a turn keeps
// the frustum centre's point where it is, a pan moves the scene with the mouse.
#include <cmath>
#include <string>

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "renderer/session/navigation.h"
#include "renderer/session/viewing_state.h"

using namespace zbuf;

namespace {

// Vertices outside the clip volume (-w <= x, y, z <= w, w > 0) under the view.
std::size_t outside(const ViewParams& view, const std::optional<Camera>& camera, const TriangleSoup& soup) {
  const ViewMatrices m = makeViewMatrices(view, camera);
  const glm::dmat4 clipFromWorld = m.clipFromEye * m.eyeFromWorld;
  std::size_t n = 0;
  for (const glm::vec3& p : soup.positions) {
    const glm::dvec4 c = clipFromWorld * glm::dvec4(glm::dvec3(p), 1);
    if (!(c.w > 0 && std::abs(c.x) <= c.w && std::abs(c.y) <= c.w && std::abs(c.z) <= c.w)) ++n;
  }
  return n;
}

glm::dvec3 windowOf(const ViewParams& view, const std::optional<Camera>& camera, glm::dvec3 pWorld) {
  const ViewMatrices m = makeViewMatrices(view, camera);
  const glm::dvec4 c = m.clipFromEye * m.eyeFromWorld * glm::dvec4(pWorld, 1);
  return {(c.x / c.w + 1) * view.width / 2, (c.y / c.w + 1) * view.height / 2, (c.z / c.w + 1) / 2};
}

}  // namespace

TEST_CASE("Fit view puts every vertex of every bundled example and generator inside the view volume",
          "[session][navigation][fit]") {
  const std::string examples = std::string(ZBUF_SOURCE_DIR) + "/examples/";
  const char* sources[] = {"table.sc", "arm.gltf", "teapot.bpt", "sphere:24x12", "grid:10x10", "random:500",
                           "arm:", "teapot:4", "torus:1,0.3,24x12", "cone:1,2,16x4", "terrain:depth=4",
                           "mountain:depth=4", "ellipsoid:3,1,0.2,16x8"};
  for (const char* source : sources) {
    const std::string s = std::string(source).find(':') == std::string::npos ? examples + source : source;
    const auto scene = loadSceneSource(s, SceneLoadSettings{});
    for (const char* projection : {"perspective", "orthographic", "oblique"})
      for (const auto& [w, h, rx, ry] : {std::tuple{400, 300, 0.0, 0.0}, std::tuple{200, 500, 30.0, -70.0}}) {
        INFO(source << ", " << projection << ", " << w << "x" << h << ", rx " << rx << ", ry " << ry);
        ViewParams v;
        v.width = w, v.height = h, v.rx = rx, v.ry = ry, v.d1 = 1000, v.d2 = 1, v.tx = 50;
        v.projection.kind = *parseProjection(projection);
        if (v.projection.kind == Projection::Oblique) parseOblique("cavalier", v.projection);
        const auto fitted = fitView(v, scene->scene.camera, scene->soup.bounds);
        REQUIRE(fitted);
        CHECK_NOTHROW(validate(*fitted));
        CHECK(outside(*fitted, scene->scene.camera, scene->soup) == 0);
        CHECK(fitted->rx == rx);
        CHECK(fitted->ry == ry);
      }
  }
  ViewParams v;
  CHECK_FALSE(fitView(v, std::nullopt, Bounds3{}));
  Bounds3 unit;
  unit.add(glm::dvec3(-1)), unit.add(glm::dvec3(1));
  v.projection.kind = Projection::ClipSpace;  // the scene is clip coordinates: nothing to fit
  CHECK_FALSE(fitView(v, std::nullopt, unit));
}

TEST_CASE("A turn of the view keeps the point at the frustum centre there and adds to rx and ry",
          "[session][navigation][orbit]") {
  Camera camera;
  camera.position = {10, 2, 0};
  camera.viewDirection = {-1, 0, 0};
  camera.focalDistance = 10;
  for (const std::optional<Camera>& cam : {std::optional<Camera>{}, std::optional<Camera>{camera}}) {
    ViewParams v;
    v.d1 = 8, v.d2 = 6, v.rx = 10, v.ry = -20, v.rz = 5, v.tx = 0.4, v.ty = -0.3, v.tz = 0.2;
    // The world point at the frustum centre: V^-1 (0, 0, -d1).
    const glm::dvec4 centre = glm::inverse(makeViewMatrices(v, cam).eyeFromWorld) * glm::dvec4(0, 0, -v.d1, 1);
    const ViewParams turned = orbitView(v, 15, -40);
    const glm::dvec3 w0 = windowOf(v, cam, glm::dvec3(centre)), w1 = windowOf(turned, cam, glm::dvec3(centre));
    CHECK(glm::length(w1 - w0) < 1e-9);
    CHECK(turned.rx != v.rx);
  }
  // Any turn (the trackball's) keeps it too.
  {
    ViewParams v;
    v.rx = 40, v.ry = 100, v.rz = -30, v.tx = 1, v.ty = 0.5, v.tz = -0.7;
    const glm::dvec4 centre = glm::inverse(makeViewMatrices(v, std::nullopt).eyeFromWorld) * glm::dvec4(0, 0, -v.d1, 1);
    const glm::dmat3 turn(glm::rotate(glm::dmat4(1), 0.7, glm::normalize(glm::dvec3(1, 2, 3))));
    const ViewParams turned = turnView(v, turn);
    CHECK(glm::length(windowOf(turned, std::nullopt, glm::dvec3(centre)) - windowOf(v, std::nullopt, glm::dvec3(centre))) < 1e-9);
    // The whole view turned: the eye-space image of any point is turn times what it was
    // about the frustum centre.
    const glm::dvec3 p(0.3, -0.2, 0.9);
    const glm::dvec3 e0 = glm::dvec3(makeViewMatrices(v, std::nullopt).eyeFromWorld * glm::dvec4(p, 1));
    const glm::dvec3 e1 = glm::dvec3(makeViewMatrices(turned, std::nullopt).eyeFromWorld * glm::dvec4(p, 1));
    const glm::dvec3 c(0, 0, -v.d1);
    CHECK(glm::length((e1 - c) - turn * (e0 - c)) < 1e-9);
  }
  // From no rotation, a turn about one axis is that slider alone.
  ViewParams v;
  CHECK(orbitView(v, 0, 30).ry == Approx(30));
  CHECK(orbitView(v, 0, 30).rx == Approx(0).margin(1e-12));
  CHECK(orbitView(v, -25, 0).rx == Approx(-25));
  const ViewParams around = orbitView(v, 0, 200);
  CHECK(around.ry == Approx(-160));
}

TEST_CASE("A pan moves the frustum centre's point with the mouse and the wheel moves the eye along d1",
          "[session][navigation][pan][dolly]") {
  for (const char* projection : {"perspective", "orthographic"}) {
    INFO(projection);
    ViewParams v;
    v.projection.kind = *parseProjection(projection);
    v.rx = 20, v.ry = 30;
    const glm::dvec4 centre = glm::inverse(makeViewMatrices(v, std::nullopt).eyeFromWorld) * glm::dvec4(0, 0, -v.d1, 1);
    const glm::dvec3 w0 = windowOf(v, std::nullopt, glm::dvec3(centre));
    const glm::dvec3 w1 = windowOf(panView(v, 12, 7), std::nullopt, glm::dvec3(centre));
    CHECK(w1.x - w0.x == Approx(12));
    CHECK(w1.y - w0.y == Approx(-7));  // window y runs up, the canvas's down
  }
  ViewParams v;
  v.d1 = 5, v.d2 = 9.5;
  const ViewParams nearer = dollyView(v, 2);
  CHECK(nearer.d1 == Approx(5 * 0.81));
  CHECK_NOTHROW(validate(nearer));
  CHECK(dollyView(v, -1).d1 == Approx(5 / 0.9));
  CHECK(dollyView(v, -1).d2 == 9.5);
}
