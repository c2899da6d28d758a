// The Z-buffer (contract 4.8): GL_LESS against a buffer cleared to far, in f32 and z24.
#include <catch2/catch.hpp>

#include "tests/support/window_scene.h"

using namespace zbuf;
using zbuf::test::WindowScene;

namespace {

// Two triangles that cross each other in depth.
void addCrossing(WindowScene& s, bool swap) {
  auto first = [&] { s.add({2, 2}, {30, 4}, {16, 29}, 0.2f, 0.8f, 0.5f); };
  auto second = [&] { s.add({1, 20}, {6, 1}, {31, 17}, 0.7f, 0.3f, 0.45f); };
  if (swap) {
    second();
    first();
  } else {
    first();
    second();
  }
}

}  // namespace

TEST_CASE("interpenetrating triangles give the same picture in either order, but for exact depth ties", "[zbuffer]") {
  const DepthFormat format = GENERATE(DepthFormat::F32, DepthFormat::Z24);
  CAPTURE(toString(format));
  WindowScene ab(32, 32), ba(32, 32);
  addCrossing(ab, false);
  addCrossing(ba, true);
  const RenderResult r1 = ab.render(ColorMode::Id, format), r2 = ba.render(ColorMode::Id, format);
  // Id colours: in `ab` the first triangle is 1, in `ba` it is 2.
  WindowScene aOnly(32, 32), bOnly(32, 32);
  aOnly.add({2, 2}, {30, 4}, {16, 29}, 0.2f, 0.8f, 0.5f);
  bOnly.add({1, 20}, {6, 1}, {31, 17}, 0.7f, 0.3f, 0.45f);
  const RenderResult ra = aOnly.render(ColorMode::Id, format), rb = bOnly.render(ColorMode::Id, format);
  int both = 0, ties = 0;
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i) {
      CAPTURE(i, j);
      const std::uint32_t c1 = r1.colorAt(i, j), c2 = r2.colorAt(i, j);
      const std::uint32_t a2 = c2 == 2 ? 1 : c2 == 1 ? 2 : 0;  // relabel ba's ids as ab's
      if (ra.colorAt(i, j) && rb.colorAt(i, j)) {
        ++both;
        if (ra.depthAt(i, j) == rb.depthAt(i, j)) {
          ++ties;
          CHECK(c1 == 1);  // the first drawn wins
          CHECK(c2 == 1);
          continue;
        }
        CHECK(c1 == (ra.depthAt(i, j) < rb.depthAt(i, j) ? 1u : 2u));
      }
      CHECK(c1 == a2);
      CHECK(r1.depthAt(i, j) == r2.depthAt(i, j));
    }
  CHECK(both > 50);  // the test really has overlap to decide
  INFO("ties: " << ties);
}

TEST_CASE("of two coincident triangles the first drawn wins everywhere (GL_LESS)", "[zbuffer]") {
  const DepthFormat format = GENERATE(DepthFormat::F32, DepthFormat::Z24);
  WindowScene s(16, 16);
  s.add({1, 1}, {15, 2}, {8, 14}, 0.3f, 0.6f, 0.9f);
  s.add({1, 1}, {15, 2}, {8, 14}, 0.3f, 0.6f, 0.9f);
  const RenderResult r = s.render(ColorMode::Id, format);
  CHECK(r.counts.fragmentsTested == 2 * r.counts.fragmentsWritten);
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) CHECK((r.colorAt(i, j) == 0 || r.colorAt(i, j) == 1));
}

TEST_CASE("a nearer triangle hides a farther one drawn after it, and depth reads back", "[zbuffer]") {
  WindowScene s(16, 16);
  s.add({1, 1}, {15, 1}, {1, 15}, 0.25f, 0.25f, 0.25f);
  s.add({1, 1}, {15, 1}, {1, 15}, 0.75f, 0.75f, 0.75f);
  const RenderResult r = s.render(ColorMode::Id, DepthFormat::Z24);
  CHECK(r.colorAt(3, 3) == 1);
  CHECK(r.depthZ24[std::size_t(16 - 1 - 3) * 16 + 3] == std::uint32_t(std::nearbyint(0.25f * float(kZ24Max))));
  CHECK(r.depthAt(3, 3) == Approx(0.25).margin(1e-7));
  CHECK(r.depthAt(15, 15) == 1.0f);  // background stays far
  CHECK(r.counts.fragmentsWritten == r.counts.fragmentsTested / 2);
}

TEST_CASE("z24 is round-to-nearest-even of the float product z * (2^24 - 1), as llvmpipe stores it", "[zbuffer][z24]") {
  CHECK(toZ24(0.0f) == 0);
  CHECK(toZ24(1.0f) == kZ24Max);
  CHECK(toZ24(0.5f) == 8388608);  // 8388607.5 is not a float: the product rounds up first
  CHECK(toZ24(0.25f) == 4194304);  // 4194303.75 rounds to nearest
}
