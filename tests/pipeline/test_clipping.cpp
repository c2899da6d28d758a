// Mode clip (contract 4.3, pipeline/clip_triangle.h): Mesa's clipper, plane by plane.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "renderer/pipeline/clip_triangle.h"
#include "renderer/render/software_renderer.h"
#include "renderer/scene/generators.h"
#include "renderer/scene/triangle_colors.h"
#include "renderer/scene/triangulate.h"
#include "renderer/view/view.h"

using namespace zbuf;

namespace {

const RasterFromNdc kViewport = RasterFromNdc::forCanvas(200, 100);

ClipOutcome clip(const glm::vec4 (&c)[3], ClippedPolygon& out) {
  glm::vec3 r[3];
  std::uint8_t masks[3];
  for (int v = 0; v < 3; ++v) {
    masks[v] = clipMask(c[v]);
    r[v] = rasterFromClip(kViewport, c[v]);
  }
  return clipTriangle(c, r, masks, kViewport, out);
}

bool insideAll(const glm::vec4& c) {
  const float slack = 1e-5f * std::abs(c.w);
  return c.x >= -c.w - slack && c.x <= c.w + slack && c.y >= -c.w - slack && c.y <= c.w + slack &&
         c.z >= -c.w - slack && c.z <= c.w + slack;
}

}  // namespace

TEST_CASE("A vertex on a plane is inside, and beyond it only that plane's bit is set", "[clip]") {
  CHECK(clipMask({1, 0, 0, 1}) == 0);
  CHECK(clipMask({1.5f, 0, 0, 1}) == (1 << 0));
  CHECK(clipMask({-1.5f, 0, 0, 1}) == (1 << 1));
  CHECK(clipMask({0, 2, 0, 1}) == (1 << 2));
  CHECK(clipMask({0, -2, 0, 1}) == (1 << 3));
  CHECK(clipMask({0, 0, -2, 1}) == (1 << 4));  // near
  CHECK(clipMask({0, 0, 2, 1}) == (1 << 5));   // far
  CHECK(clipMask({0, 0, 0.5f, -1}) != 0);     // behind the observer: near (and more)
}

TEST_CASE("Each plane alone cuts one corner off into a quad, every vertex then inside", "[clip]") {
  for (int plane = 0; plane < 6; ++plane) {
    CAPTURE(plane);
    glm::vec4 c[3] = {{-0.5f, -0.5f, 0, 1}, {0.5f, -0.5f, 0, 1}, {0, 0.5f, 0, 1}};
    const int axis = plane / 2;
    const float sign = plane % 2 ? -1.0f : 1.0f;
    c[0][axis] = 3 * sign;  // beyond this plane only
    ClippedPolygon poly;
    REQUIRE(clip(c, poly) == ClipOutcome::Clipped);
    CHECK(poly.count == 4);
    for (int i = 0; i < poly.count; ++i) CHECK(insideAll(poly.pClip[i]));
  }
}

TEST_CASE("Whole triangles are accepted or rejected before any plane is clipped", "[clip]") {
  ClippedPolygon poly;
  const glm::vec4 inside[3] = {{-0.5f, -0.5f, 0, 1}, {0.5f, -0.5f, 0, 1}, {0, 0.5f, 0, 1}};
  CHECK(clip(inside, poly) == ClipOutcome::Inside);
  const glm::vec4 beyondRight[3] = {{2, -0.5f, 0, 1}, {3, -0.5f, 0, 1}, {2.5f, 0.5f, 0, 1}};
  CHECK(clip(beyondRight, poly) == ClipOutcome::Outside);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const glm::vec4 notANumber[3] = {{nan, 0, 0, 1}, {3, -0.5f, 0, 1}, {0, 0.5f, 0, 1}};
  CHECK(clip(notANumber, poly) == ClipOutcome::Outside);
}

TEST_CASE("A triangle spanning the observer keeps only what is in front of the near plane", "[clip]") {
  // w = -z_eye for a perspective P: one vertex behind the observer (w < 0).
  const glm::vec4 c[3] = {{0, 0, 0.5f, -1}, {-0.5f, -0.5f, 0.2f, 2}, {0.5f, -0.5f, 0.2f, 2}};
  ClippedPolygon poly;
  REQUIRE(clip(c, poly) == ClipOutcome::Clipped);
  REQUIRE(poly.count >= 3);
  for (int i = 0; i < poly.count; ++i) {
    CHECK(poly.pClip[i].w > 0);
    CHECK(insideAll(poly.pClip[i]));
    CHECK(std::isfinite(poly.pRaster[i].x));
  }
}

TEST_CASE("A huge triangle across every side plane becomes at most a 9-gon inside the canvas", "[clip]") {
  const glm::vec4 c[3] = {{-1e6f, -1e6f, 0, 1}, {1e6f, -1e5f, 0.1f, 1}, {1e3f, 1e6f, -0.1f, 1}};
  ClippedPolygon poly;
  REQUIRE(clip(c, poly) == ClipOutcome::Clipped);
  CHECK(poly.count >= 4);
  CHECK(poly.count <= kMaxClippedVertices);
  for (int i = 0; i < poly.count; ++i) {
    CHECK(poly.pRaster[i].x >= -0.01f);
    CHECK(poly.pRaster[i].x <= 200.01f);
    CHECK(poly.pRaster[i].y >= -0.01f);
    CHECK(poly.pRaster[i].y <= 100.01f);
  }
}

TEST_CASE("In mode clip every triangle is counted once, and the picture is the same for any thread count",
          "[clip][counts]") {
  const TriangleSoup soup = triangulate(generateScene("random:10000:seed=1:size=0.1"));
  const std::vector<std::uint32_t> colors = triangleColors(soup, ColorMode::Random);
  ViewParams v;
  v.width = 300, v.height = 300, v.d1 = 1, v.d2 = 1.9, v.fov = 60;
  const ViewMatrices m = makeViewMatrices(v, std::nullopt);
  const RenderJob job{300, 300, m.eyeFromWorld, m.clipFromEye, DepthFormat::Z24, FrustumMode::Clip};
  SoftwareRenderer one(1), two(2);
  const Counts c1 = one.redraw(soup, colors, job);
  const Counts c2 = two.redraw(soup, colors, job);
  CHECK(c1 == c2);
  CHECK(one.rgb() == two.rgb());
  CHECK(c1.input == c1.degenerate3d + c1.outside + c1.backfacing + c1.degenerate2d + c1.rasterized);
  CHECK(c1.clipped > 1000);
  CHECK(c1.pieces >= c1.clipped / 2);
  // Mode discard drops what clipping leaves nothing of, and every triangle it keeps is
  // drawn unchanged in mode clip too.
  RenderJob discard = job;
  discard.frustumMode = FrustumMode::Discard;
  const Counts d = SoftwareRenderer(1).redraw(soup, colors, discard);
  CHECK(d.outside >= c1.outside + (c1.rasterized - d.rasterized));
  CHECK(d.rasterized < c1.rasterized);
  CHECK(d.clipped == 0);
}
