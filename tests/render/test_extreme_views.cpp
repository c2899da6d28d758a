// Extreme views and sizes (issue 15): each renders without a crash or a NaN, counts every
// triangle in exactly one outcome, and gives a picture of the asked size. The views go
// through the viewing state, as the CLI's and the viewer's do, so what the state refuses is
// refused in words (a ViewError) and what it accepts renders.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <string>

#include "renderer/render/software_renderer.h"
#include "renderer/scene/generators.h"
#include "renderer/session/viewing_state.h"

using namespace zbuf;

namespace {

std::shared_ptr<const LoadedScene> sceneOf(Scene scene) {
  auto loaded = std::make_shared<LoadedScene>();
  loaded->scene = std::move(scene);
  loaded->soup = triangulate(loaded->scene);
  loaded->origins = TriangleOrigins(loaded->scene, {});
  return loaded;
}

struct Rendered {
  Counts counts;
  std::vector<std::uint8_t> rgb;
  std::vector<float> depth;
};

Rendered render(const std::shared_ptr<const LoadedScene>& scene, ViewParams v, int samples = 1,
                FrustumMode mode = FrustumMode::Discard) {
  ViewingState state;
  state.setCanvasSize(v.width, v.height);
  state.setSamples(samples);
  state.setFrustumMode(mode);
  state.setScene(scene);
  state.setView(v);
  const RenderRequest r = state.request();
  SoftwareRenderer renderer;
  Rendered out;
  out.counts = renderer.redraw(scene->soup, *r.colorTable, r.passes);
  out.rgb = renderer.rgb();
  out.depth = renderer.depth();
  return out;
}

void checkConsistent(const Rendered& r, const ViewParams& v, std::uint64_t triangles, int passes = 1) {
  const Counts& c = r.counts;
  CHECK(c.input == triangles * std::uint64_t(passes));
  CHECK(c.degenerate3d + c.outside + c.backfacing + c.degenerate2d + c.rasterized == c.input);
  CHECK(c.fragmentsWritten <= c.fragmentsTested);
  CHECK(r.rgb.size() == std::size_t(v.width) * v.height * 3);
  REQUIRE(r.depth.size() == std::size_t(v.width) * v.height);
  std::size_t bad = 0;
  for (const float z : r.depth) bad += !(z >= 0.0f && z <= 1.0f);
  CHECK(bad == 0);
}

ViewParams base(int w = 160, int h = 120) {
  ViewParams v;
  v.width = w, v.height = h;
  return v;
}

}  // namespace

TEST_CASE("fields of view near 0 and near 180 degrees render", "[render][extreme]") {
  const auto scene = sceneOf(generateScene("random:3000:seed=5"));
  for (const double fov : {1e-4, 0.01, 179.9, 179.9999}) {
    CAPTURE(fov);
    ViewParams v = base();
    v.fov = fov;
    // Near 180 degrees the scene shrinks below a pixel (tan(89.99995 deg) is 1.1e6): counted
    // as degenerate_2d, not drawn; near 0 it is magnified past the canvas.
    checkConsistent(render(scene, v), v, 3000);
  }
}

TEST_CASE("a depth range near 0 and near 2 d1 renders, and 2 d1 itself is refused in words", "[render][extreme]") {
  const auto scene = sceneOf(generateScene("random:3000:seed=6"));
  for (const double d2 : {1e-9, 1e-6, 2 * 5 * (1 - 1e-12), 2 * 5 * (1 - 1e-6)}) {
    CAPTURE(d2);
    ViewParams v = base();
    v.d2 = d2;
    checkConsistent(render(scene, v), v, 3000);
    checkConsistent(render(scene, v, 1, FrustumMode::Clip), v, 3000);
  }
  ViewParams v = base();
  v.d2 = 10;
  CHECK_THROWS_AS(render(scene, v), ViewError);
}

TEST_CASE("a tiny and a huge observer distance render", "[render][extreme]") {
  for (const double d1 : {1e-7, 1e-3, 1e6, 1e12}) {
    CAPTURE(d1);
    // The scene scaled with the distance, so that something is in view.
    Scene s = generateScene("random:2000:seed=7");
    for (glm::vec3& p : std::get<PolySet>(s.objects[0].shape).positions) p *= float(d1 / 5);
    const auto scene = sceneOf(std::move(s));
    ViewParams v = base();
    v.d1 = d1, v.d2 = 0.8 * d1;
    const Rendered r = render(scene, v);
    checkConsistent(r, v, scene->soup.input);
    CHECK(r.counts.rasterized > 0);
  }
}

TEST_CASE("angles of a million degrees render as the same angles reduced by whole turns", "[render][extreme]") {
  const auto scene = sceneOf(generateScene("random:3000:seed=8"));
  ViewParams big = base(), reduced = base();
  big.rx = 1e6, big.ry = -1e6, big.rz = 1e6 + 45;   // 1e6 = 2777 * 360 + 280
  reduced.rx = 280, reduced.ry = -280, reduced.rz = 325;
  const Rendered a = render(scene, big), b = render(scene, reduced);
  checkConsistent(a, big, 3000);
  // sin and cos of 17453 radians carry ~1e-12 of error, so at most a few edge pixels move.
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.rgb.size(); i += 3) differ += a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2];
  INFO(differ << " of " << a.rgb.size() / 3 << " pixels differ");
  CHECK(differ <= 10);
  CHECK(a.counts.rasterized == b.counts.rasterized);
}

TEST_CASE("a 1x1 canvas and a 16384x16384 canvas render, and 16385 is refused in words", "[render][extreme][big]") {
  const auto scene = sceneOf(generateScene("random:2000:seed=9"));
  ViewParams one = base(1, 1);
  checkConsistent(render(scene, one, 4), one, 2000, 4);
  ViewParams huge = base(16384, 16384);
  const Rendered r = render(scene, huge);
  checkConsistent(r, huge, 2000);
  CHECK(r.counts.fragmentsWritten > 1'000'000);
  ViewParams over = base(16385, 10);
  CHECK_THROWS_WITH(render(scene, over), Catch::Contains("at most 16384 pixels on a side"));
}

TEST_CASE("256 samples on a big canvas render every pass", "[render][extreme][samples]") {
  const auto scene = sceneOf(generateScene("random:500:seed=10"));
  ViewParams v = base(1280, 720);
  const Rendered r = render(scene, v, 256);
  checkConsistent(r, v, 500, 256);
}

TEST_CASE("a million triangles at one point are all degenerate and draw nothing", "[render][extreme]") {
  Scene s = generateScene("grid:1x1");
  PolySet& ps = std::get<PolySet>(s.objects[0].shape);
  ps.positions.assign(3'000'000, glm::vec3(0.25f, -0.5f, 0.125f));
  ps.polygonStart.resize(1'000'001);
  for (std::size_t p = 0; p < ps.polygonStart.size(); ++p) ps.polygonStart[p] = std::uint32_t(3 * p);
  const auto scene = sceneOf(std::move(s));
  ViewParams v = base();
  for (const FrustumMode mode : {FrustumMode::Discard, FrustumMode::Clip}) {
    const Rendered r = render(scene, v, 1, mode);
    checkConsistent(r, v, 1'000'000);
    CHECK(r.counts.degenerate3d == 1'000'000);
    CHECK(r.counts.fragmentsTested == 0);
  }
}
