// The fill rule (contract 4.7): pixel centres exactly on an edge belong to exactly one of
// the two triangles sharing it; llvmpipe's owner is the triangle whose left edge it is
// (interior towards +x), or, for a horizontal edge, whose bottom edge it is (interior
// towards +y in GL window coordinates). These tests place triangles in window coordinates.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>

#include "tests/support/window_scene.h"

using namespace zbuf;
using zbuf::test::WindowScene;

namespace {

const glm::vec2 kDirections[8] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};

int total(const std::vector<int>& v) {
  int s = 0;
  for (int x : v) s += x;
  return s;
}

}  // namespace

TEST_CASE("a pixel centre on an edge shared by two tiny triangles is drawn once, by the edge's owner, in all eight orientations", "[raster][fill-rule]") {
  const glm::vec2 centre(8.5f, 8.5f);
  for (int k = 0; k < 8; ++k) {
    const glm::vec2 d = kDirections[k];
    CAPTURE(k, d.x, d.y);
    const glm::vec2 a = centre - 0.5f * d, b = centre + 0.5f * d;
    const glm::vec2 left(-d.y, d.x);  // the side of a -> b a counter-clockwise triangle lies on
    WindowScene scene(16, 16);
    scene.add(a, b, centre + 0.375f * left);   // triangle 0, on the left of a -> b
    scene.add(b, a, centre - 0.375f * left);   // triangle 1, on the right
    const RenderResult r = scene.render(ColorMode::Id);
    REQUIRE(r.counts.rasterized == 2);
    CHECK(r.counts.fragmentsWritten == 1);
    const bool leftOwns = left.x > 0 || (left.x == 0 && left.y > 0);
    CHECK(r.colorAt(8, 8) == (leftOwns ? 1u : 2u));
  }
}

TEST_CASE("eight triangles fanned around a vertex at a pixel centre draw it exactly once", "[raster][fill-rule]") {
  const glm::vec2 centre(10.5f, 9.5f);
  WindowScene scene(20, 20);
  for (int k = 0; k < 8; ++k)
    scene.add(centre, centre + 3.0f * kDirections[k], centre + 3.0f * kDirections[(k + 1) % 8]);
  const std::vector<int> writes = scene.writesPerPixel();
  CHECK(writes[9 * 20 + 10] == 1);
  // Every centre strictly inside the octagon once; none twice anywhere.
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) {
      CAPTURE(i, j);
      const float x = i + 0.5f - centre.x, y = j + 0.5f - centre.y;
      const bool inside = std::abs(x) < 3 && std::abs(y) < 3 && std::abs(x) + std::abs(y) < 3;
      CHECK(writes[j * 20 + i] <= 1);
      if (inside) CHECK(writes[j * 20 + i] == 1);
    }
}

TEST_CASE("two triangles forming a quad leave no gap and no double hit on the diagonal", "[raster][fill-rule]") {
  // Both diagonals, with corners on pixel centres so that many centres lie on edges.
  for (int diagonal = 0; diagonal < 2; ++diagonal) {
    CAPTURE(diagonal);
    WindowScene scene(24, 24);
    const glm::vec2 p00(2.5f, 3.5f), p10(20.5f, 3.5f), p11(20.5f, 19.5f), p01(2.5f, 19.5f);
    if (diagonal == 0) {
      scene.add(p00, p10, p11);
      scene.add(p00, p11, p01);
    } else {
      scene.add(p00, p10, p01);
      scene.add(p10, p11, p01);
    }
    const std::vector<int> writes = scene.writesPerPixel();
    for (int j = 0; j < 24; ++j)
      for (int i = 0; i < 24; ++i) {
        CAPTURE(i, j);
        // The quad owns its left and bottom sides: columns 2..19, rows 3..18.
        const bool inside = i >= 2 && i <= 19 && j >= 3 && j <= 18;
        CHECK(writes[j * 24 + i] == (inside ? 1 : 0));
      }
  }
}

TEST_CASE("a closed grid of small jittered triangles covers its region with no hole and no double hit", "[raster][fill-rule]") {
  const unsigned seed = GENERATE(1u, 2u, 3u);
  std::mt19937 rng(seed);
  INFO("seed " << seed);
  // Interior vertices on a half-pixel lattice, so that edges run through pixel centres
  // and meet at them; the outer boundary sits off the centres at 2.25 and 29.75.
  const int n = 9;
  const float lo = 2.25f, hi = 29.75f, step = (hi - lo) / n;
  std::vector<glm::vec2> v((n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      glm::vec2 p(lo + i * step, lo + j * step);
      if (i > 0 && i < n && j > 0 && j < n) {
        const int dy = int(rng() % 3) - 1;  // drawn one by one: a seed makes the same grid in every build
        const int dx = int(rng() % 3) - 1;
        p = glm::round(p * 2.0f) / 2.0f + glm::vec2(dx, dy) * 0.5f;
      }
      v[j * (n + 1) + i] = p;
    }
  WindowScene scene(32, 32);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const glm::vec2 a = v[j * (n + 1) + i], b = v[j * (n + 1) + i + 1];
      const glm::vec2 c = v[(j + 1) * (n + 1) + i + 1], d = v[(j + 1) * (n + 1) + i];
      if ((i + j + seed) % 2) {
        scene.add(a, b, c);
        scene.add(a, c, d);
      } else {
        scene.add(a, b, d);
        scene.add(b, c, d);
      }
    }
  const std::vector<int> writes = scene.writesPerPixel();
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i) {
      CAPTURE(i, j);
      const float x = i + 0.5f, y = j + 0.5f;
      const bool inside = x > lo && x < hi && y > lo && y < hi;
      CHECK(writes[j * 32 + i] == (inside ? 1 : 0));
    }
  CHECK(total(writes) == 28 * 28);  // centres 2.5 .. 29.5
}
