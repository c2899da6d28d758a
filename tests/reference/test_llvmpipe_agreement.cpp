// The software renderer against OSMesa llvmpipe, the strict oracle (contract section 7):
// same scene, same matrices, compared per pixel in colour and in z24. The bar is zero
// differences: same snapping, same fill rule, same depth plane, same z24 rounding.
// (The full conformance harness, with softpipe and the pixel classes, is zbuf conform.)
#include <catch2/catch.hpp>

#include <string>

#include "reference/osmesa_reference.h"
#include "renderer/render/software_renderer.h"
#include "renderer/scene/generators.h"
#include "renderer/scene/triangle_colors.h"
#include "renderer/scene/triangulate.h"
#include "renderer/view/view.h"

using namespace zbuf;

namespace {

struct Difference {
  std::size_t colour = 0, depth = 0, covered = 0;
};

Difference compareWithLlvmpipe(const std::string& spec, ViewParams view) {
  const TriangleSoup soup = triangulate(generateScene(spec));
  const std::vector<std::uint32_t> colors = triangleColors(soup, ColorMode::Random);
  const ViewMatrices m = makeViewMatrices(view, std::nullopt);
  const RenderJob job{view.width, view.height, m.eyeFromWorld, m.clipFromEye, DepthFormat::Z24};
  const RenderResult ours = renderSoftware(soup, colors, job);
  const RenderResult gl = renderReference(soup, colors, job, ReferenceDriver::Llvmpipe);
  Difference d;
  for (std::size_t i = 0; i < ours.depthZ24.size(); ++i) {
    d.colour += ours.rgb[3 * i] != gl.rgb[3 * i] || ours.rgb[3 * i + 1] != gl.rgb[3 * i + 1] ||
                ours.rgb[3 * i + 2] != gl.rgb[3 * i + 2];
    d.depth += ours.depthZ24[i] != gl.depthZ24[i];
    d.covered += ours.depthZ24[i] != kZ24Max;
  }
  return d;
}

}  // namespace

TEST_CASE("random triangle soups match llvmpipe exactly in colour and z24", "[reference][llvmpipe]") {
  struct Case {
    const char* spec;
    int w, h;
    double rx, ry;
  };
  const Case cases[] = {{"random:10000:seed=1", 300, 300, 0, 0},
                        {"random:3000:seed=2:size=0.4", 640, 480, 20, -35},
                        {"random:20000:seed=3:size=0.02", 1024, 768, 5, 10},
                        {"random:500:seed=4", 101, 67, 0, 90}};
  for (const Case& c : cases) {
    CAPTURE(c.spec, c.w, c.h);
    ViewParams view;
    view.width = c.w, view.height = c.h, view.rx = c.rx, view.ry = c.ry;
    const Difference d = compareWithLlvmpipe(c.spec, view);
    CHECK(d.covered > 0);
    CHECK(d.colour == 0);
    CHECK(d.depth == 0);
  }
}

TEST_CASE("closed meshes match llvmpipe exactly, shared edges included", "[reference][llvmpipe]") {
  for (const char* spec : {"sphere:64x32", "grid:40x30", "sphere:7x5"}) {
    CAPTURE(spec);
    ViewParams view;
    view.width = 333, view.height = 250, view.rx = 30, view.ry = 20, view.d2 = 6, view.fov = 30;
    const Difference d = compareWithLlvmpipe(spec, view);
    CHECK(d.covered > 1000);
    CHECK(d.colour == 0);
    CHECK(d.depth == 0);
  }
}
