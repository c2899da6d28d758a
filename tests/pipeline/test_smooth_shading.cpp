// Smooth shading (raster/rasterize_smooth.h): the weights are OpenGL's perspective-correct
// interpolation, the coverage, depth and counts are the flat render's, and equal vertex colours
// give exactly that colour.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <random>

#include "renderer/raster/rasterize_smooth.h"
#include "renderer/render/software_renderer.h"
#include "renderer/scene/generators.h"
#include "renderer/scene/triangle_colors.h"
#include "renderer/scene/triangulate.h"
#include "renderer/view/view.h"

using namespace zbuf;

namespace {

// Perspective-correct interpolation written the other way, as the GL specification states it:
// screen-space barycentrics a of the window positions, then f = sum(a_i f_i / w_i) / sum(a_i / w_i).
double expectedChannel(const glm::vec4 c[3], const double f[3], int width, int height, int px, int py) {
  double x[3], y[3];
  for (int i = 0; i < 3; ++i) {
    x[i] = (double(c[i].x) / c[i].w + 1) * 0.5 * width;
    y[i] = (1 - double(c[i].y) / c[i].w) * 0.5 * height;
  }
  const double qx = px + 0.5, qy = py + 0.5;
  const double area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
  const double a0 = ((x[1] - qx) * (y[2] - qy) - (x[2] - qx) * (y[1] - qy)) / area;
  const double a1 = ((x[2] - qx) * (y[0] - qy) - (x[0] - qx) * (y[2] - qy)) / area;
  const double a2 = 1 - a0 - a1;
  const double num = a0 * f[0] / c[0].w + a1 * f[1] / c[1].w + a2 * f[2] / c[2].w;
  const double den = a0 / c[0].w + a1 / c[1].w + a2 / c[2].w;
  return num / den;
}

}  // namespace

TEST_CASE("smooth colours are the vertices' interpolated perspective-correct at each pixel centre", "[raster][smooth]") {
  const std::uint64_t seed = 20261215;
  INFO("seed " << seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> pos(-0.9f, 0.9f), w(0.3f, 4.0f);
  std::uniform_int_distribution<std::uint32_t> colour(0, 0xFFFFFF);
  const int width = 96, height = 64;
  int checked = 0, offByOne = 0;
  for (int trial = 0; trial < 50; ++trial) {
    glm::vec4 c[3];
    std::uint32_t rgb[3];
    for (int i = 0; i < 3; ++i) {
      const float wi = w(rng);
      c[i] = {pos(rng) * wi, pos(rng) * wi, 0.0f, wi};
      rgb[i] = colour(rng);
    }
    const SmoothColors shade = smoothColors(c, rgb, width, height);
    for (int py = 0; py < height; py += 3)
      for (int px = 0; px < width; px += 3) {
        const glm::dvec3 q(px + 0.5, py + 0.5, 0);
        double f[3][3];
        for (int i = 0; i < 3; ++i)
          for (int ch = 0; ch < 3; ++ch) f[ch][i] = double((rgb[i] >> (16 - 8 * ch)) & 0xFF);
        // Inside the triangle only: the weights are all positive there.
        double r[3];
        bool inside = true;
        for (int ch = 0; ch < 3; ++ch) {
          r[ch] = expectedChannel(c, f[ch], width, height, px, py);
          const double lo = std::min({f[ch][0], f[ch][1], f[ch][2]}), hi = std::max({f[ch][0], f[ch][1], f[ch][2]});
          inside = inside && r[ch] >= lo - 1e-9 && r[ch] <= hi + 1e-9;
        }
        if (!inside) continue;
        const std::uint32_t got = smoothColorAt(shade, px, py);
        for (int ch = 0; ch < 3; ++ch) {
          const double d = std::abs(double((got >> (16 - 8 * ch)) & 0xFF) - r[ch]);
          CAPTURE(trial, px, py, ch, r[ch]);
          CHECK(d <= 0.5 + 1e-6);  // the nearest integer to the exact value
          offByOne += d > 0.5;
        }
        ++checked;
      }
  }
  CHECK(checked > 2000);
  CHECK(offByOne == 0);
}

TEST_CASE("three equal vertex colours give exactly that colour, wherever the pixel is", "[raster][smooth]") {
  const glm::vec4 c[3] = {{-0.5f, -0.5f, 0.1f, 1.0f}, {2.0f, -1.0f, 0.5f, 3.0f}, {0.1f, 0.7f, 0.2f, 0.8f}};
  for (const std::uint32_t colour : {0x000001u, 0x7F80FFu, 0xFFFFFFu, 0x123456u}) {
    const std::uint32_t rgb[3] = {colour, colour, colour};
    const SmoothColors shade = smoothColors(c, rgb, 300, 200);
    for (int py = 0; py < 200; py += 7)
      for (int px = 0; px < 300; px += 7) REQUIRE(smoothColorAt(shade, px, py) == colour);
  }
}

TEST_CASE("a smooth render has the flat render's coverage, depth and counts", "[render][smooth]") {
  const TriangleSoup soup = triangulate(generateScene("random:3000:seed=11:size=0.4"));
  for (const FrustumMode mode : {FrustumMode::Discard, FrustumMode::Clip}) {
    CAPTURE(toString(mode));
    ViewParams v;
    v.width = 160, v.height = 120, v.d1 = mode == FrustumMode::Clip ? 0.8 : 5, v.d2 = mode == FrustumMode::Clip ? 1.5 : 4;
    RenderJob job = samplePasses(v, std::nullopt, 1, DepthFormat::Z24, mode).front();
    const RenderResult flat = renderSoftware(soup, triangleColors(soup, ColorMode::Random), job);
    job.shading = Shading::Smooth;
    // Random colours on all three vertices: the very same picture.
    const RenderResult smoothRandom = renderSoftware(soup, vertexColors(soup, ColorMode::Random), job);
    CHECK(smoothRandom.rgb == flat.rgb);
    CHECK(smoothRandom.depthZ24 == flat.depthZ24);
    CHECK(smoothRandom.counts.fragmentsWritten == flat.counts.fragmentsWritten);
    CHECK(smoothRandom.counts.rasterized == flat.counts.rasterized);
    // Lit per vertex: other colours, the same pixels covered and the same depth.
    const RenderResult lit = renderSoftware(soup, vertexColors(soup, ColorMode::Shaded), job);
    CHECK(lit.depthZ24 == flat.depthZ24);
    CHECK(lit.counts.fragmentsTested == flat.counts.fragmentsTested);
    std::size_t covered = 0, differ = 0;
    for (std::size_t i = 0; i < flat.depthZ24.size(); ++i) {
      const bool a = flat.rgb[3 * i] | flat.rgb[3 * i + 1] | flat.rgb[3 * i + 2];
      covered += a;
      differ += a && lit.rgb[3 * i] != flat.rgb[3 * i];
    }
    CHECK(covered > 1000);
    CHECK(differ > covered / 2);
  }
}

TEST_CASE("a smooth job with one colour per triangle is refused in words", "[render][smooth][errors]") {
  const TriangleSoup soup = triangulate(generateScene("random:10:seed=1"));
  ViewParams v;
  RenderJob job = samplePasses(v, std::nullopt, 1, DepthFormat::Z24).front();
  job.shading = Shading::Smooth;
  SoftwareRenderer renderer(1);
  REQUIRE_THROWS_WITH(renderer.redraw(soup, triangleColors(soup, ColorMode::Random), job),
                      Catch::Contains("colours for 10 triangles, smooth shading"));
}
