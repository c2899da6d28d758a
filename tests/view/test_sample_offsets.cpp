// Supersampling's offsets (renderer/view/sample_offsets.h) and box filter
// (renderer/framebuffer/sample_accumulator.h), contract section 6.
#include <catch2/catch.hpp>

#include <set>
#include <vector>

#include "renderer/framebuffer/sample_accumulator.h"
#include "renderer/render/pass_kernel.h"
#include "renderer/render/render_job.h"
#include "renderer/render/software_renderer.h"
#include "renderer/scene/generators.h"
#include "renderer/scene/triangle_colors.h"
#include "renderer/scene/triangulate.h"
#include "renderer/view/sample_offsets.h"

using namespace zbuf;

TEST_CASE("one sample is the pixel centre, and the Red Book's tables give 2, 3, 4, 8, 15, 24 and 66", "[view][samples]") {
  CHECK(sampleOffsets(1) == std::vector<glm::dvec2>{{0, 0}});
  for (int n : {2, 3, 4, 8, 15, 24, 66}) {
    CAPTURE(n);
    CHECK(isJitterTableSize(n));
    CHECK(sampleOffsets(n).size() == std::size_t(n));
  }
  CHECK(sampleOffsets(2)[0] == glm::dvec2(0.246490, 0.249999));
  CHECK(sampleOffsets(8)[7] == glm::dvec2(0.164216, -0.054399));
  CHECK(sampleOffsets(66)[65] == glm::dvec2(0.145087, 0.221726));
}

TEST_CASE("every N from 1 to 256 has N distinct offsets strictly inside the pixel", "[view][samples]") {
  for (int n = 1; n <= kMaxSamples; ++n) {
    CAPTURE(n);
    const std::vector<glm::dvec2> o = sampleOffsets(n);
    REQUIRE(o.size() == std::size_t(n));
    std::set<std::pair<double, double>> distinct;
    for (const glm::dvec2& p : o) {
      CHECK(p.x > -0.5);
      CHECK(p.x < 0.5);
      CHECK(p.y > -0.5);
      CHECK(p.y < 0.5);
      distinct.insert({p.x, p.y});
    }
    CHECK(distinct.size() == std::size_t(n));
  }
  CHECK_THROWS_WITH(sampleOffsets(0), Catch::Contains("samples must be between 1 and 256"));
  CHECK_THROWS(sampleOffsets(257));
}

TEST_CASE("the box filter rounds halves up and averages depth", "[framebuffer][samples]") {
  SampleAccumulator acc;
  acc.reset(2, 1);
  acc.add({10, 0, 255, 1, 2, 3}, {0.25f, 1.0f});
  acc.add({11, 0, 0, 2, 2, 4}, {0.75f, 1.0f});
  std::vector<std::uint8_t> rgb;
  std::vector<float> depth;
  acc.resolve(rgb, depth);
  CHECK(rgb == std::vector<std::uint8_t>{11, 0, 128, 2, 2, 4});  // 10.5 -> 11, 127.5 -> 128, 1.5 -> 2, 3.5 -> 4
  CHECK(depth == std::vector<float>{0.5f, 1.0f});
}

TEST_CASE("pass k renders under the frustum shifted by the k-th offset, and keeps only triangles inside in every pass", "[render][samples]") {
  ViewParams view;
  view.width = 64, view.height = 48;
  const std::vector<RenderJob> passes = samplePasses(view, std::nullopt, 4, DepthFormat::Z24);
  REQUIRE(passes.size() == 4);
  for (std::size_t k = 0; k < 4; ++k)
    CHECK(passes[k].clipFromEye == makeViewMatrices(view, std::nullopt, sampleOffsets(4)[k]).clipFromEye);
  // A triangle whose vertex is inside the unshifted frustum by less than a sample offset.
  const ViewMatrices m = makeViewMatrices(view, std::nullopt);
  const double x = m.frustum.right / m.frustum.zNear * 5.0 * (1 - 0.1 / 32);  // 0.1 px inside the right edge at z = 0
  TriangleSoup soup;
  soup.add({float(x), 0, 0}, {0, 0.5f, 0}, {0, -0.5f, 0}, 0);
  soup.add({-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0, 0.5f, 0}, 0);
  const std::vector<std::uint32_t> colors = {0xFF0000, 0x00FF00};
  SoftwareRenderer r;
  r.redraw(soup, colors, passes);
  REQUIRE(r.passCounts().size() == 4);
  for (const Counts& c : r.passCounts()) CHECK(c.outside == 1);  // the same in every pass
  CHECK(r.counts().outside == 4);
  CHECK(r.counts().input == 8);
}

TEST_CASE("supersampling antialiases an edge: a pixel it cuts gets a mixed colour", "[render][samples]") {
  const TriangleSoup soup = triangulate(generateScene("grid:1x1"));
  ViewParams view;
  view.width = 40, view.height = 30, view.rz = 17;
  const std::vector<std::uint32_t> white(soup.size(), 0xFFFFFF);
  const RenderResult one = renderSoftware(soup, white, samplePasses(view, std::nullopt, 1, DepthFormat::Z24));
  const RenderResult many = renderSoftware(soup, white, samplePasses(view, std::nullopt, 66, DepthFormat::Z24));
  std::size_t partialOne = 0, partialMany = 0;
  for (std::size_t i = 0; i < one.rgb.size(); i += 3) {
    partialOne += one.rgb[i] != 0 && one.rgb[i] != 255;
    partialMany += many.rgb[i] != 0 && many.rgb[i] != 255;
  }
  CHECK(partialOne == 0);
  CHECK(partialMany > 40);
}

TEST_CASE("a z24 value becomes the same float by the reciprocal as by the division, for all 2^24 values", "[framebuffer][depth]") {
  std::uint32_t differ = 0;
  for (std::uint32_t z = 0; z <= kZ24Max; ++z)
    differ += z24ToFloat(z) != static_cast<float>(double(z) / double(kZ24Max));
  CHECK(differ == 0);
}

namespace {

// The n sample passes of `scene` at width x height, each drawn alone; use(renderer) after each.
template <typename Use>
void drawSamplePasses(const char* scene, int width, int height, int n, DepthFormat format, Use&& use) {
  const TriangleSoup soup = triangulate(generateScene(scene));
  const std::vector<std::uint32_t> colors = triangleColors(soup, ColorMode::Random);
  ViewParams view;
  view.width = width, view.height = height;
  SoftwareRenderer r;
  for (const RenderJob& job : samplePasses(view, std::nullopt, n, format)) {
    r.redraw(soup, colors, job);
    use(r);
  }
}

}  // namespace

TEST_CASE("the box filter reads a framebuffer's planes as it reads their RGB8 and float copies, in every kernel", "[framebuffer][samples][kernels]") {
  std::vector<const PassKernel*> fast;
  for (const PassKernel* k : {x86_64_v3PassKernel(), x86_64_v4PassKernel()})
    if (k) fast.push_back(k);
  if (fast.empty()) WARN("the x86-64 kernels' loops are not compared: this CPU or build has none");
  for (DepthFormat format : {DepthFormat::Z24, DepthFormat::F32}) {
    CAPTURE(toString(format));
    SampleAccumulator fromPlanes, fromCopies;
    std::vector<SampleAccumulator> fromKernel(fast.size());
    fromPlanes.reset(97, 61);
    fromCopies.reset(97, 61);
    for (SampleAccumulator& k : fromKernel) k.reset(97, 61);
    drawSamplePasses("random:2000:seed=3", 97, 61, 5, format, [&](const SoftwareRenderer& r) {
      fromPlanes.add(r.framebuffer());
      fromCopies.add(r.rgb(), r.framebuffer().depthAsFloat());
      for (std::size_t k = 0; k < fast.size(); ++k) fromKernel[k].add(r.framebuffer(), fast[k]->addPlanesToSums);
    });
    std::vector<std::uint8_t> rgbA, rgbB;
    std::vector<float> depthA, depthB;
    fromPlanes.resolve(rgbA, depthA);
    fromCopies.resolve(rgbB, depthB);
    CHECK(rgbA == rgbB);
    CHECK(depthA == depthB);
    for (std::size_t k = 0; k < fast.size(); ++k) {
      CAPTURE(fast[k]->name);
      std::vector<std::uint8_t> rgbC;
      std::vector<float> depthC;
      fromKernel[k].resolve(rgbC, depthC, fast[k]->resolveSums);
      CHECK(rgbC == rgbA);
      CHECK(depthC == depthA);
    }
  }
}

TEST_CASE("the box filter's float quotient is the integer one for every channel sum of 1 to 257 passes", "[framebuffer][samples]") {
  for (std::uint32_t n = 1; n <= std::uint32_t(kMaxAccumulatedPasses); ++n) {
    CAPTURE(n);
    const std::size_t pixels = 255 * std::size_t(n) + 1;  // one pixel per sum, the same in all three channels
    std::vector<std::uint64_t> sums(pixels);
    for (std::size_t s = 0; s < pixels; ++s) sums[s] = s | s << 16 | std::uint64_t(s) << 32;
    const std::vector<double> depth(pixels, 0.0);
    std::vector<std::uint8_t> rgb(3 * pixels);
    std::vector<float> meanDepth(pixels);
    resolveSums(sums.data(), depth.data(), pixels, n, rgb.data(), meanDepth.data());
    std::size_t wrong = 0;
    for (std::size_t s = 0; s < pixels; ++s)
      for (int c = 0; c < 3; ++c) wrong += rgb[3 * s + std::size_t(c)] != std::uint8_t((s + n / 2) / n);
    REQUIRE(wrong == 0);
  }
}

TEST_CASE("the box filter refuses a pass past the 257 its 16-bit sums hold", "[framebuffer][samples]") {
  SampleAccumulator acc;
  acc.reset(1, 1);
  for (int k = 0; k < kMaxAccumulatedPasses; ++k) acc.add({255, 255, 255}, {1.0f});
  std::vector<std::uint8_t> rgb;
  std::vector<float> depth;
  acc.resolve(rgb, depth);
  CHECK(rgb == std::vector<std::uint8_t>{255, 255, 255});
  CHECK_THROWS_AS(acc.add({255, 255, 255}, {1.0f}), std::length_error);
}

TEST_CASE("passes added together, their pixels shared out in uneven ranges, sum as passes added one by one, in every "
          "kernel",
          "[framebuffer][samples][kernels]") {
  // The x86-64 kernels add four pixels a step: the ranges start and end anywhere in a step.
  std::vector<std::pair<const char*, SampleAccumulator::AddPlanesFn>> adds = {{"portable", &addPlanesToSums}};
  for (const PassKernel* k : {x86_64_v3PassKernel(), x86_64_v4PassKernel()})
    if (k) adds.emplace_back(k->name, k->addPlanesToSums);
  for (const auto& [kernel, addPlanes] : adds) {
    for (DepthFormat format : {DepthFormat::Z24, DepthFormat::F32}) {
      CAPTURE(kernel, toString(format));
      const int width = 53, height = 37;
      std::vector<Framebuffer> drawn;
      drawSamplePasses("random:2000:seed=5", width, height, 7, format,
                       [&](const SoftwareRenderer& r) { drawn.push_back(r.framebuffer()); });
      // A reset accumulator holds the last redraw's sums until its first pass stores over them.
      SampleAccumulator oneByOne, together;
      oneByOne.reset(width, height);
      together.reset(width, height);
      for (const Framebuffer& fb : drawn) together.add(fb);  // stale sums, as after an earlier redraw
      together.reset(width, height);
      for (const Framebuffer& fb : drawn) oneByOne.add(fb);
      // Ranges of 1, 2, 3, ... pixels, the last one what is left.
      const SampleAccumulator::ForPixelRanges uneven = [](std::size_t from, std::size_t to,
                                                          const SampleAccumulator::PixelRangeBody& body) {
        for (std::size_t first = from, size = 1; first < to; first += size, ++size) body(first, std::min(to, first + size));
      };
      std::vector<const Framebuffer*> firstThree, rest;
      for (std::size_t k = 0; k < drawn.size(); ++k) (k < 3 ? firstThree : rest).push_back(&drawn[k]);
      together.add(firstThree, addPlanes, uneven);
      together.add(rest, addPlanes, uneven);
      CHECK(together.passes() == oneByOne.passes());
      std::vector<std::uint8_t> rgbA, rgbB;
      std::vector<float> depthA, depthB;
      oneByOne.resolve(rgbA, depthA);
      together.resolve(rgbB, depthB, &resolveSums, uneven);
      CHECK(rgbA == rgbB);
      CHECK(depthA == depthB);
    }
  }
}

TEST_CASE("the box filter with no passes added resolves to black at depth 0, even after a reset that kept old sums", "[framebuffer][samples]") {
  SampleAccumulator acc;
  acc.reset(2, 1);
  acc.add({200, 100, 50, 1, 2, 3}, {0.5f, 0.25f});
  acc.reset(2, 1);
  std::vector<std::uint8_t> rgb;
  std::vector<float> depth;
  acc.resolve(rgb, depth);
  CHECK(rgb == std::vector<std::uint8_t>(6, 0));
  CHECK(depth == std::vector<float>(2, 0.0f));
  acc.add({10, 20, 30, 40, 50, 60}, {0.75f, 1.0f});  // the first add after a reset starts from zero
  acc.resolve(rgb, depth);
  CHECK(rgb == std::vector<std::uint8_t>{10, 20, 30, 40, 50, 60});
  CHECK(depth == std::vector<float>{0.75f, 1.0f});
}
