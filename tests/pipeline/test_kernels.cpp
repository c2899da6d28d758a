// The pass kernel is compiled twice (render/pass_kernel.h): the x86-64-v3 build (AVX2 and FMA,
// eight pixels at a time) must give the portable build's bits exactly, in every depth format.
#include <catch2/catch.hpp>

#include "renderer/render/pass_kernel.h"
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
