// The pass kernel is compiled twice (render/pass_kernel.h): the x86-64-v3 build (AVX2 and FMA,
// eight pixels at a time) must give the portable build's bits exactly, in every depth format.
#include <catch2/catch.hpp>

#include "renderer/render/pass_kernel.h"
#include "renderer/render/software_renderer.h"
#include "renderer/scene/generators.h"
#include "renderer/scene/triangle_colors.h"
#include "renderer/scene/triangulate.h"
#include "renderer/view/view.h"

using namespace zbuf;

TEST_CASE("the x86-64-v3 kernel and the portable kernel give identical framebuffers", "[raster][kernels]") {
  const PassKernel* fast = x86_64_v3PassKernel();
  if (!fast) {
    WARN("this CPU has no x86-64-v3 (AVX2, FMA): only the portable kernel exists here");
    return;
  }
  const char* specs[] = {"random:20000:seed=4", "random:3000:seed=5:size=0.6", "sphere:80x40", "grid:30x20"};
  for (const char* spec : specs) {
    for (DepthFormat format : {DepthFormat::Z24, DepthFormat::F32}) {
      CAPTURE(spec, toString(format));
      const TriangleSoup soup = triangulate(generateScene(spec));
      const std::vector<std::uint32_t> colors = triangleColors(soup, ColorMode::Random);
      ViewParams view;
      view.width = 333, view.height = 217, view.rx = 20, view.ry = 40;
      const ViewMatrices m = makeViewMatrices(view, std::nullopt);
      const RenderJob job{view.width, view.height, m.eyeFromWorld, m.clipFromEye, format};
      Framebuffer a, b;
      PassScratch sa, sb;
      const Counts ca = portablePassKernel().run(soup, colors, job, nullptr, a, sa);
      const Counts cb = fast->run(soup, colors, job, nullptr, b, sb);
      CHECK(ca == cb);
      CHECK(a.color == b.color);
      CHECK(a.depthZ24 == b.depthZ24);
      CHECK(a.depthF32 == b.depthF32);
      CHECK(cb.fragmentsWritten > 1000);
    }
  }
}

TEST_CASE("the picture and the counts are identical for 1, 2, 4 and 8 threads, and across runs", "[raster][threads]") {
  for (const char* spec : {"random:30000:seed=8", "sphere:120x60", "random:2000:seed=9:size=0.8"}) {
    CAPTURE(spec);
    const TriangleSoup soup = triangulate(generateScene(spec));
    const std::vector<std::uint32_t> colors = triangleColors(soup, ColorMode::Random);
    ViewParams view;
    view.width = 517, view.height = 301, view.ry = 33;
    const std::vector<RenderJob> passes = samplePasses(view, std::nullopt, 2, DepthFormat::Z24);
    SoftwareRenderer one(1);
    one.redraw(soup, colors, passes);
    const RenderResult reference = one.result();
    for (int threads : {2, 4, 8}) {
      CAPTURE(threads);
      SoftwareRenderer many(threads);
      REQUIRE(many.threads() == threads);
      for (int run = 0; run < 3; ++run) {
        many.redraw(soup, colors, passes);
        const RenderResult r = many.result();
        CHECK(r.rgb == reference.rgb);
        CHECK(r.depth == reference.depth);
        CHECK(r.counts == reference.counts);
        CHECK(r.passCounts == reference.passCounts);
      }
    }
  }
}
