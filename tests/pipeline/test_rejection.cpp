// Triangles the pipeline drops, each under its counted reason (contract section 4):
// back faces, edge-on triangles, the frustum rule, degenerate input.
#include <catch2/catch.hpp>

#include "renderer/view/view.h"
#include "tests/support/window_scene.h"

using namespace zbuf;
using zbuf::test::WindowScene;

namespace {

std::uint64_t accounted(const Counts& c) {
  return c.degenerate3d + c.outside + c.backfacing + c.degenerate2d + c.rasterized;
}

}  // namespace

TEST_CASE("a clockwise triangle is culled as backfacing and draws nothing", "[pipeline][cull]") {
  WindowScene s(16, 16);
  s.add({2, 2}, {2, 12}, {12, 2});  // clockwise in GL window coordinates
  s.add({2, 2}, {12, 2}, {2, 12});  // the same, counter-clockwise
  const RenderResult r = s.render(ColorMode::Id);
  CHECK(r.counts.backfacing == 1);
  CHECK(r.counts.rasterized == 1);
  CHECK(r.colorAt(4, 4) == 2);
  CHECK(accounted(r.counts) == r.counts.input);
}

TEST_CASE("a triangle seen edge-on is degenerate_2d, as is one smaller than a sub-pixel", "[pipeline][degenerate]") {
  WindowScene s(16, 16);
  // Not degenerate in 3D (it spans z), but all three vertices project onto one line.
  s.add({2, 2}, {8, 8}, {14, 14}, 0.1f, 0.9f, 0.5f);
  // Distinct in 3D, but within 1/512 pixel of each other: they snap to one point.
  s.add({5.0f, 5.0f}, {5.001f, 5.0f}, {5.0f, 5.001f});
  const RenderResult r = s.render();
  CHECK(r.counts.degenerate3d == 0);
  CHECK(r.counts.degenerate2d == 2);
  CHECK(r.counts.fragmentsTested == 0);
}

TEST_CASE("a vertex exactly on any of the six frustum planes discards its triangle", "[pipeline][frustum]") {
  // Identity matrices: clip = world with w = 1, so the planes are x, y, z = -1 and +1.
  const int axis = GENERATE(0, 1, 2);
  const float side = GENERATE(-1.0f, 1.0f);
  CAPTURE(axis, side);
  for (const float offset : {0.0f, 1e-3f, -1e-3f}) {
    CAPTURE(offset);
    TriangleSoup soup;
    glm::vec3 a(-0.5f, -0.5f, 0), b(0.5f, -0.5f, 0), c(0, 0.5f, 0);
    c[axis] = side * (1.0f - offset);  // offset > 0 just inside, < 0 just outside
    if (axis == 2) c.x = 0, c.y = 0.5f;
    soup.add(a, b, c, 0);
    RenderJob job;
    job.width = 16, job.height = 16;
    const RenderResult r = renderSoftware(soup, std::vector<std::uint32_t>{1}, job);
    if (offset > 0) {
      CHECK(r.counts.outside == 0);
    } else {
      CHECK(r.counts.outside == 1);
      CHECK(r.counts.fragmentsTested == 0);
    }
  }
}

TEST_CASE("a triangle with a vertex behind the observer, or in the observer's plane, is discarded", "[pipeline][frustum]") {
  ViewParams view;  // d1 = 5: the observer is at world z = 5
  const ViewMatrices m = makeViewMatrices(view, std::nullopt);
  RenderJob job{view.width, view.height, m.eyeFromWorld, m.clipFromEye, DepthFormat::Z24};
  for (const float z : {6.0f, 5.0f, 4.9f}) {
    CAPTURE(z);
    TriangleSoup soup;
    soup.add({-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0, 0.01f, z}, 0);
    const RenderResult r = renderSoftware(soup, std::vector<std::uint32_t>{1}, job);
    CHECK(r.counts.outside == 1);  // 4.9 is in front of the observer but nearer than near
  }
  TriangleSoup inside;
  inside.add({-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0, 0.5f, 0}, 0);
  CHECK(renderSoftware(inside, std::vector<std::uint32_t>{1}, job).counts.rasterized == 1);
}

TEST_CASE("degenerate input is counted and never reaches the rasterizer", "[pipeline][degenerate]") {
  TriangleSoup soup;
  const float inf = std::numeric_limits<float>::infinity(), nan = std::nanf("");
  soup.add({0, 0, 0}, {0, 0, 0}, {0, 0, 0}, 0);
  soup.add({0, 0, 0}, {0.1f, 0, 0}, {0.2f, 0, 0}, 0);
  soup.add({0, 0, 0}, {0.1f, 0, 0}, {nan, 0, 0}, 0);
  soup.add({0, 0, 0}, {0.1f, 0, 0}, {0, inf, 0}, 0);
  soup.add({-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0, 0.5f, 0}, 0);
  RenderJob job;
  job.width = 8, job.height = 8;
  const RenderResult r = renderSoftware(soup, std::vector<std::uint32_t>{7}, job);
  CHECK(r.counts.input == 5);
  CHECK(r.counts.degenerate3d == 4);
  CHECK(r.counts.rasterized == 1);
  CHECK(accounted(r.counts) == r.counts.input);
  CHECK(r.colorAt(4, 4) == 7);
}

TEST_CASE("a scene of 2000 scattered triangles accounts for every triangle exactly once", "[pipeline][counts]") {
  WindowScene s(64, 48);
  for (int k = 0; k < 2000; ++k) {
    const float t = float(k);
    s.add({std::fmod(t * 7.31f, 64.0f), std::fmod(t * 3.17f, 48.0f)},
          {std::fmod(t * 1.71f + 9, 64.0f), std::fmod(t * 5.3f + 3, 48.0f)},
          {std::fmod(t * 2.9f + 30, 64.0f), std::fmod(t * 0.7f + 20, 48.0f)},
          std::fmod(t * 0.013f, 1.0f), 0.5f, 0.25f);
  }
  const RenderResult r = s.render();
  CHECK(accounted(r.counts) == r.counts.input);
  CHECK(r.counts.fragmentsWritten <= r.counts.fragmentsTested);
  CHECK(r.counts.backfacing > 0);
  CHECK(r.counts.rasterized > 0);
}
