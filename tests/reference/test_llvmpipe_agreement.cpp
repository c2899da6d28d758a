// The software renderer against OSMesa llvmpipe, the strict oracle (contract section 7):
// same scene, same matrices, compared per pixel in colour and in z24. The bar is zero
// differences: same snapping, same fill rule, same depth plane, same z24 rounding.
// (The full conformance harness, with softpipe and the pixel classes, is zbuf conform.)
#include <catch2/catch.hpp>

#include <string>

#include "reference/osmesa_reference.h"
#include "tests/support/matrices.h"
#include "renderer/render/software_renderer.h"
#include "renderer/scene/generators.h"
#include "renderer/scene/triangle_colors.h"
#include "renderer/scene/triangulate.h"
#include "renderer/view/view.h"

using namespace zbuf;

namespace {

struct Difference {
  std::size_t colour = 0, depth = 0, covered = 0;
};

Difference compareWithLlvmpipe(const std::string& spec, ViewParams view) {
  const TriangleSoup soup = triangulate(generateScene(spec));
  const std::vector<std::uint32_t> colors = triangleColors(soup, ColorMode::Random);
  const ViewMatrices m = makeViewMatrices(view, std::nullopt);
  const RenderJob job{view.width, view.height, m.eyeFromWorld, m.clipFromEye, DepthFormat::Z24};
  const RenderResult ours = renderSoftware(soup, colors, job);
  const RenderResult gl = renderReference(soup, colors, job, ReferenceDriver::Llvmpipe);
  Difference d;
  for (std::size_t i = 0; i < ours.depthZ24.size(); ++i) {
    d.colour += ours.rgb[3 * i] != gl.rgb[3 * i] || ours.rgb[3 * i + 1] != gl.rgb[3 * i + 1] ||
                ours.rgb[3 * i + 2] != gl.rgb[3 * i + 2];
    d.depth += ours.depthZ24[i] != gl.depthZ24[i];
    d.covered += ours.depthZ24[i] != kZ24Max;
  }
  return d;
}

}  // namespace

TEST_CASE("random triangle soups match llvmpipe exactly in colour and z24", "[reference][llvmpipe]") {
  struct Case {
    const char* spec;
    int w, h;
    double rx, ry;
  };
  const Case cases[] = {{"random:10000:seed=1", 300, 300, 0, 0},
                        {"random:3000:seed=2:size=0.4", 640, 480, 20, -35},
                        {"random:20000:seed=3:size=0.02", 1024, 768, 5, 10},
                        {"random:500:seed=4", 101, 67, 0, 90}};
  for (const Case& c : cases) {
    CAPTURE(c.spec, c.w, c.h);
    ViewParams view;
    view.width = c.w, view.height = c.h, view.rx = c.rx, view.ry = c.ry;
    const Difference d = compareWithLlvmpipe(c.spec, view);
    CHECK(d.covered > 0);
    CHECK(d.colour == 0);
    CHECK(d.depth == 0);
  }
}

TEST_CASE("closed meshes match llvmpipe exactly, shared edges included", "[reference][llvmpipe]") {
  for (const char* spec : {"sphere:64x32", "grid:40x30", "sphere:7x5"}) {
    CAPTURE(spec);
    ViewParams view;
    view.width = 333, view.height = 250, view.rx = 30, view.ry = 20, view.d2 = 6, view.fov = 30;
    const Difference d = compareWithLlvmpipe(spec, view);
    CHECK(d.covered > 1000);
    CHECK(d.colour == 0);
    CHECK(d.depth == 0);
  }
}

TEST_CASE("the matrix package agrees with OpenGL's own matrix stacks", "[reference][matrices]") {
  ReferenceBackend& gl = osmesaBackend(ReferenceDriver::Llvmpipe);
  Camera cam;
  cam.position = {-64.0f, -0.2f, 47.6f};
  cam.viewDirection = {0.71f, -0.15f, -0.69f};
  cam.orthoUp = {0.137f, 0.988f, -0.076f};
  cam.focalDistance = 83.8f;
  struct Case {
    ViewParams view;
    std::optional<Camera> camera;
    glm::dvec2 shift;
  };
  std::vector<Case> cases;
  ViewParams v;
  cases.push_back({v, std::nullopt, {0, 0}});
  v.rx = 12, v.ry = -70, v.rz = 200, v.tx = 0.5, v.ty = -1, v.tz = 2, v.width = 640, v.height = 200;
  cases.push_back({v, std::nullopt, {0.25, -0.375}});
  v.d1 = 1000, v.d2 = 10, v.fov = 0.5;
  cases.push_back({v, std::nullopt, {0, 0}});
  ViewParams c;
  c.d1 = 83.8, c.d2 = 150, c.fov = 45, c.ry = 15;
  cases.push_back({c, cam, {-0.5, 0.5}});
  for (const Case& k : cases) {
    CAPTURE(k.view.d1, k.view.rx, k.camera.has_value());
    const ViewMatrices ours = makeViewMatrices(k.view, k.camera, k.shift);
    const ViewMatrices theirs = gl.matrices(k.view, k.camera, k.shift);
    // Mesa keeps its matrices in float: compare with a relative tolerance (contract section 8).
    CHECK(test::nearlyEqual(ours.eyeFromWorld, theirs.eyeFromWorld, 1e-6));
    CHECK(test::nearlyEqual(ours.clipFromEye, theirs.clipFromEye, 1e-6));
  }
}

TEST_CASE("parallel projections agree with glOrtho and the orientation on OpenGL's own stacks",
          "[reference][matrices][projection]") {
  ReferenceBackend& gl = osmesaBackend(ReferenceDriver::Llvmpipe);
  Camera cam;
  cam.position = {3.0f, 2.0f, 9.0f};
  cam.viewDirection = {-0.3f, -0.2f, -0.93f};
  cam.orthoUp = {0.0f, 1.0f, 0.0f};
  cam.focalDistance = 9.5f;
  std::vector<std::pair<ProjectionParams, std::optional<Camera>>> cases;
  for (const char* axo : {"isometric", "trimetric:20,-30"}) {
    ProjectionParams q;
    q.kind = Projection::Axonometric;
    parseAxonometric(axo, q);
    cases.push_back({q, std::nullopt});
  }
  for (ObliqueFace face : {ObliqueFace::XY, ObliqueFace::ZY, ObliqueFace::XZ}) {
    ProjectionParams q;
    q.kind = Projection::Oblique;
    parseOblique(face == ObliqueFace::ZY ? "cabinet" : "0.7,30", q);
    q.face = face;
    cases.push_back({q, cam});
  }
  ProjectionParams ortho;
  ortho.kind = Projection::Orthographic;
  cases.push_back({ortho, cam});
  for (const auto& [q, camera] : cases) {
    ViewParams v;
    v.rx = 15, v.ry = -40, v.tx = 0.25, v.width = 320, v.height = 200, v.d1 = 1, v.d2 = 5;  // n < 0
    v.projection = q;
    CAPTURE(toString(q.kind), toString(q.face), camera.has_value());
    const ViewMatrices ours = makeViewMatrices(v, camera, {0.25, -0.375});
    const ViewMatrices theirs = gl.matrices(v, camera, {0.25, -0.375});
    CHECK(test::nearlyEqual(ours.eyeFromWorld, theirs.eyeFromWorld, 1e-6));
    CHECK(test::nearlyEqual(ours.clipFromEye, theirs.clipFromEye, 1e-6));
  }
}

TEST_CASE("the reference records its renderer and counts the fragments it writes", "[reference][llvmpipe]") {
  const TriangleSoup soup = triangulate(generateScene("random:2000:seed=9"));
  const std::vector<std::uint32_t> colors = triangleColors(soup, ColorMode::Random);
  ViewParams view;
  const ViewMatrices m = makeViewMatrices(view, std::nullopt);
  const RenderJob job{view.width, view.height, m.eyeFromWorld, m.clipFromEye, DepthFormat::Z24};
  const RenderResult gl = renderReference(soup, colors, job, ReferenceDriver::Llvmpipe);
  CHECK(gl.renderer.find("llvmpipe") != std::string::npos);
  CHECK(gl.renderer.find("Mesa 22") != std::string::npos);
  CHECK(gl.counts.fragmentsWritten == renderSoftware(soup, colors, job).counts.fragmentsWritten);
  CHECK_THROWS_AS(renderReference(soup, colors, job, ReferenceDriver::Softpipe), ReferenceError);
}
