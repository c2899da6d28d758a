// The comparison (reference/compare.h) on renders whose differences are known: every class
// of mismatch is recognised, and the idiff-style tolerances decide as idiff does.
#include <catch2/catch.hpp>

#include "harness/compare.h"
#include "tests/support/window_scene.h"

using namespace zbuf;
using zbuf::test::WindowScene;

namespace {

struct Pair {
  WindowScene scene{32, 32};
  CompareGeometry geometry() const { return {&scene.soup, ColorMode::Random, scene.job()}; }
};

}  // namespace

TEST_CASE("identical renders match in every pixel", "[compare]") {
  Pair p;
  p.scene.add({2, 2}, {30, 3}, {15, 28}, 0.3f, 0.4f, 0.5f);
  const RenderResult r = p.scene.render(ColorMode::Random);
  const CompareGeometry g = p.geometry();
  const Comparison c = compare(r, r, Tolerances{}, &g);
  CHECK(c.passed);
  CHECK(c.matching == c.pixels);
  CHECK(c.realErrors() == 0);
  CHECK(c.maxDepthError == 0);
  CHECK(std::isinf(c.psnr));
}

TEST_CASE("a missing triangle is a real error, and a pixel on the edge of one is ambiguous", "[compare]") {
  Pair p;
  p.scene.add({2.5f, 2.5f}, {20.5f, 2.5f}, {2.5f, 20.5f});  // edges through pixel centres
  p.scene.add({22, 22}, {30, 22}, {22, 30});
  const RenderResult full = p.scene.render(ColorMode::Random);
  RenderResult without = full;
  // B loses triangle 1 entirely, and one pixel on triangle 0's left edge.
  for (std::size_t i = 0; i < without.depth.size(); ++i) {
    const int x = int(i % 32), row = int(i / 32), y = 31 - row;
    const bool inSecond = x >= 22 && y >= 22 && x + y < 52;
    if (inSecond || (x == 2 && y == 10)) {
      without.rgb[3 * i] = without.rgb[3 * i + 1] = without.rgb[3 * i + 2] = 0;
      without.depth[i] = 1;
    }
  }
  const CompareGeometry g = p.geometry();
  const Comparison c = compare(full, without, Tolerances{}, &g);
  CHECK(c.edge == 1);        // (2, 10): its centre is on the edge x = 2.5
  CHECK(c.extra > 10);       // A drew triangle 1, B did not
  CHECK(c.missing == 0);
  CHECK_FALSE(c.passed);
  REQUIRE_FALSE(c.worst.empty());
  CHECK(c.worst.front().kind == PixelClass::Extra);
  CHECK(c.worst.front().triangleA == 1u);
  // The mask paints the classes their colours.
  const std::size_t edgePixel = std::size_t(31 - 10) * 32 + 2;
  CHECK(c.mask[3 * edgePixel + 2] == (maskColor(PixelClass::Edge, true) & 0xFF));
  // The other way round the same pixels are missing.
  CHECK(compare(without, full, Tolerances{}, &g).missing == c.extra);
}

TEST_CASE("swapped winners of two coplanar triangles are depth ties, of separated ones real errors", "[compare]") {
  Pair p;
  p.scene.add({2, 2}, {30, 2}, {2, 30}, 0.5f, 0.5f, 0.5f);
  p.scene.add({3, 4}, {29, 3}, {4, 28}, 0.5f, 0.5f, 0.5f);  // the same plane, other vertices
  const RenderResult ab = p.scene.render(ColorMode::Random);
  WindowScene swapped(32, 32);
  swapped.soup = p.scene.soup;
  // The other drawn first: its vertices and its id moved to the front.
  for (int v = 0; v < 3; ++v) std::swap(swapped.soup.positions[std::size_t(v)], swapped.soup.positions[std::size_t(3 + v)]);
  std::swap(swapped.soup.index[0], swapped.soup.index[1]);
  const RenderResult ba = swapped.render(ColorMode::Random);
  const CompareGeometry g = p.geometry();
  const Comparison ties = compare(ab, ba, Tolerances{}, &g);
  CHECK(ties.tie > 100);
  CHECK(ties.realErrors() == 0);
  Tolerances noTies;
  noTies.maxTie = 0;
  CHECK_FALSE(compare(ab, ba, noTies, &g).passed);

  Pair q;
  q.scene.add({2, 2}, {30, 2}, {2, 30}, 0.2f, 0.2f, 0.2f);
  q.scene.add({2, 2}, {30, 2}, {2, 30}, 0.8f, 0.8f, 0.8f);  // well behind
  const RenderResult right = q.scene.render(ColorMode::Random);
  WindowScene wrongOrder(32, 32);
  wrongOrder.add({2, 2}, {30, 2}, {2, 30}, 0.8f, 0.8f, 0.8f);
  wrongOrder.add({2, 2}, {30, 2}, {2, 30}, 0.2f, 0.2f, 0.2f);
  std::swap(wrongOrder.soup.index[0], wrongOrder.soup.index[1]);  // same ids, nearer one last
  RenderResult wrong = wrongOrder.render(ColorMode::Random);
  // Paint the far triangle's colour over the near one, as a broken depth test would.
  for (std::size_t i = 0; i < wrong.depth.size(); ++i)
    if (right.rgb[3 * i] | right.rgb[3 * i + 1] | right.rgb[3 * i + 2])
      for (int k = 0; k < 3; ++k) wrong.rgb[3 * i + k] = std::uint8_t(triangleColor(ColorMode::Random, 1, 0) >> (16 - 8 * k));
  const CompareGeometry gq = q.geometry();
  const Comparison c = compare(right, wrong, Tolerances{}, &gq);
  CHECK(c.wrong > 100);
  CHECK(c.tie == 0);
}

TEST_CASE("a pixel centre on an edge two triangles share is drawn by one of them: either passes, neither is a gap",
          "[compare][shared-edge]") {
  // A square split along x = 10.5, through pixel centres; the left edge x = 2.5 is an outline.
  Pair p;
  p.scene.add({2.5f, 2}, {10.5f, 2}, {10.5f, 30});
  p.scene.add({2.5f, 2}, {10.5f, 30}, {2.5f, 30});
  p.scene.add({10.5f, 2}, {20, 2}, {10.5f, 30});
  const RenderResult ref = p.scene.render(ColorMode::Random);
  const CompareGeometry g = p.geometry();
  Tolerances bar;  // edges counted, not bounded
  bar.edgeSubpixels = 2;
  auto column = [&](RenderResult r, int x, std::uint32_t colour) {
    for (int row = 0; row < 32; ++row) {
      const std::size_t i = std::size_t(row) * 32 + std::size_t(x);
      if (!(ref.rgb[3 * i] | ref.rgb[3 * i + 1] | ref.rgb[3 * i + 2])) continue;
      for (int k = 0; k < 3; ++k) r.rgb[3 * i + k] = std::uint8_t(colour >> (16 - 8 * k));
    }
    return r;
  };
  const std::uint32_t left = triangleColor(ColorMode::Random, 0, 0), right = triangleColor(ColorMode::Random, 2, 0);
  // The shared edge's pixels given to the other side, as a renderer owning right edges does.
  const Comparison other = compare(column(ref, 10, ref.colorAt(10, 10) == left ? right : left), ref, bar, &g);
  CHECK(other.passed);
  CHECK(other.edge > 20);
  CHECK(other.realErrors() == 0);
  // Drawn by neither: a gap.
  const Comparison gap = compare(column(ref, 10, 0), ref, bar, &g);
  CHECK_FALSE(gap.passed);
  CHECK(gap.gap > 20);
  CHECK(gap.verdict.find("gap pixels") != std::string::npos);
  bar.maxGap = 100;  // a bar may allow some, as the candidate bar allows a float rasterizer's few
  CHECK(compare(column(ref, 10, 0), ref, bar, &g).passed);
  // An outline's pixels are ambiguous whichever way they go.
  const Comparison outline = compare(column(ref, 2, 0), ref, bar, &g);
  CHECK(outline.passed);
  CHECK(outline.edge > 20);
}

TEST_CASE("two triangles with the same vertices are decided by the depth function, not called a tie",
          "[compare][depth-function]") {
  Pair p;
  p.scene.add({2, 2}, {30, 2}, {2, 30}, 0.4f, 0.5f, 0.6f);
  p.scene.add({2, 2}, {30, 2}, {2, 30}, 0.4f, 0.5f, 0.6f);
  const RenderResult less = p.scene.render(ColorMode::Random);  // GL_LESS: the first drawn stays
  RenderResult lequal = less;                                     // GL_LEQUAL: the second wins
  const std::uint32_t second = triangleColor(ColorMode::Random, 1, 0);
  for (std::size_t i = 0; i < less.depth.size(); ++i)
    if (less.rgb[3 * i] | less.rgb[3 * i + 1] | less.rgb[3 * i + 2])
      for (int k = 0; k < 3; ++k) lequal.rgb[3 * i + k] = std::uint8_t(second >> (16 - 8 * k));
  const CompareGeometry g = p.geometry();
  Tolerances bar;
  bar.edgeSubpixels = 2;
  const Comparison c = compare(lequal, less, bar, &g);
  CHECK_FALSE(c.passed);
  CHECK(c.tie == 0);
  CHECK(c.wrong > 100);
}

TEST_CASE("a depth difference under the same triangle fails beyond the tolerance only", "[compare]") {
  Pair p;
  p.scene.add({2, 2}, {30, 2}, {2, 30}, 0.5f, 0.5f, 0.5f);
  const RenderResult a = p.scene.render(ColorMode::Random, DepthFormat::F32);
  RenderResult b = a;
  for (float& z : b.depth)
    if (z < 1) z += 1e-5f;
  Tolerances tol;
  tol.depthTolerance = 2e-5;
  CHECK(compare(a, b, tol).passed);
  tol.depthTolerance = 5e-6;
  const Comparison c = compare(a, b, tol);
  CHECK_FALSE(c.passed);
  CHECK(c.depth > 100);
  CHECK(c.maxDepthError == Approx(1e-5).epsilon(0.1));
}

TEST_CASE("depth may differ by z24 steps plus a share of the triangle's slope, as glPolygonOffset's units and factor",
          "[compare][depth]") {
  // Left: a triangle facing the viewer (slope 0); right: a steep one, window z from 0.6 to 0.9
  // over 12 pixels (slope 0.025 per pixel, so 1/256 of it is about 1640 z24 steps).
  Pair p;
  p.scene.add({1, 2}, {14, 2}, {1, 30}, 0.5f, 0.5f, 0.5f);
  p.scene.add({17, 2}, {29, 2}, {17, 30}, 0.2f, 0.8f, 0.2f);
  const RenderResult a = p.scene.render(ColorMode::Random, DepthFormat::F32);
  RenderResult b = a;
  const double step = 1.0 / double(kZ24Max);
  for (float& z : b.depth)
    if (z < 1) z = float(double(z) + 100 * step);
  const CompareGeometry g = p.geometry();
  Tolerances tol;
  tol.depthSteps = 4;
  tol.depthSlope = 1.0 / 256;
  const Comparison c = compare(a, b, tol, &g);
  CHECK_FALSE(c.passed);
  CHECK(c.realErrors() == 0);  // depth is its own class
  std::size_t flatPixels = 0;
  for (std::size_t i = 0; i < a.depth.size(); ++i) flatPixels += a.depth[i] < 1 && int(i % 32) < 16;
  CHECK(c.depth == flatPixels);  // the flat triangle's pixels, and none of the steep one's
  CHECK(c.verdict == "depth off by up to 100 z24 steps at " + std::to_string(flatPixels) +
                         " pixels (allowed 4 steps + 0.00390625 x slope)");
  tol.depthSteps = 101;  // 100 steps, plus float rounding
  CHECK(compare(a, b, tol, &g).passed);
  // Without geometry there is no slope to scale: only the steps count.
  tol.depthSteps = 4;
  CHECK(compare(a, b, tol).depth > flatPixels);
}

TEST_CASE("without geometry, idiff's threshold, percent and allowed count decide", "[compare]") {
  Pair p;
  p.scene.add({2, 2}, {30, 2}, {2, 30});
  const RenderResult a = p.scene.render(ColorMode::Random);
  RenderResult b = a;
  for (int k = 0; k < 10; ++k) b.rgb[3 * (5 * 32 + 5 + k)] ^= 0x10;  // ten pixels off by 16 in red
  Tolerances tol;
  Comparison c = compare(a, b, tol);
  CHECK(c.failingPixels == 10);
  CHECK_FALSE(c.passed);
  tol.failThreshold = 16;
  CHECK(compare(a, b, tol).passed);
  tol.failThreshold = 0;
  tol.allowedFailures = 10;
  CHECK(compare(a, b, tol).passed);
  tol.allowedFailures = 0;
  tol.failPercent = 1;  // 1% of 1024 pixels is 10.24
  CHECK(compare(a, b, tol).passed);
  tol.hardFail = 8;
  CHECK_FALSE(compare(a, b, tol).passed);
}

TEST_CASE("smooth colours inside a triangle may differ by the colour bar and no more", "[compare][smooth]") {
  WindowScene scene{32, 32};
  scene.add({2, 2}, {30, 3}, {15, 28});
  const RenderResult ids = scene.render(ColorMode::Id);
  RenderJob job = scene.job();
  job.shading = Shading::Smooth;
  const std::vector<std::uint32_t> colours = {0xFF0000, 0x00FF00, 0x0000FF};
  const RenderResult smooth = renderSoftware(scene.soup, colours, job);
  const CompareGeometry g{&scene.soup, ColorMode::Id, scene.job()};
  Tolerances bar;
  bar.colorTolerance = 1;
  const SmoothComparison same = compareSmooth(smooth, smooth, ids, ids, bar, g);
  CHECK(same.comparison.passed);
  CHECK(same.colourDifferences[0] > 200);
  CHECK(same.colourDifferences[1] + same.colourDifferences[2] + same.colourDifferences[3] == 0);
  // One pixel inside off by 1 (within the bar), another off by 2 (a real error).
  RenderResult other = smooth;
  const std::size_t inside1 = std::size_t(31 - 10) * 32 + 15, inside2 = std::size_t(31 - 12) * 32 + 15;
  REQUIRE(ids.rgb[3 * inside1] + ids.rgb[3 * inside1 + 1] + ids.rgb[3 * inside1 + 2] > 0);
  REQUIRE(ids.rgb[3 * inside2] + ids.rgb[3 * inside2 + 1] + ids.rgb[3 * inside2 + 2] > 0);
  other.rgb[3 * inside1 + 1] = std::uint8_t(other.rgb[3 * inside1 + 1] ^ 1);
  other.rgb[3 * inside2 + 2] = std::uint8_t(other.rgb[3 * inside2 + 2] > 128 ? other.rgb[3 * inside2 + 2] - 2 : other.rgb[3 * inside2 + 2] + 2);
  const SmoothComparison c = compareSmooth(smooth, other, ids, ids, bar, g);
  CHECK(c.colourDifferences[1] == 1);
  CHECK(c.colourDifferences[2] == 1);
  CHECK(c.comparison.wrong == 1);
  CHECK_FALSE(c.comparison.passed);
  bar.colorTolerance = 2;
  CHECK(compareSmooth(smooth, other, ids, ids, bar, g).comparison.passed);
}
