// Stage: render. The pass kernel's body, compiled once per CPU level into the namespace
// ZBUF_KERNEL_NAMESPACE (see pass_kernel.h and renderer/CMakeLists.txt).
#include "renderer/framebuffer/framebuffer.h"
#include "renderer/pipeline/frustum_rule.h"
#include "renderer/pipeline/triangle_setup.h"
#include "renderer/pipeline/vertex_transform.h"
#include "renderer/pipeline/viewport.h"
#include "renderer/raster/rasterize_triangle.h"
#include "renderer/render/pass_kernel.h"

namespace zbuf::ZBUF_KERNEL_NAMESPACE {

Counts renderPass(const TriangleSoup& soup, std::span<const std::uint32_t> colors, const RenderJob& job,
                  const std::vector<std::uint8_t>* discard, Framebuffer& fb, PassScratch& scratch) {
  fb.reset(job.width, job.height, job.depthFormat);
  Counts counts;
  counts.input = soup.input;
  counts.degenerate3d = soup.degenerate3d;

  const glm::mat4 clipFromWorld = clipFromWorldFloat(job.clipFromEye, job.eyeFromWorld);
  scratch.pClip.resize(soup.positions.size());
  for (std::size_t v = 0; v < soup.positions.size(); ++v)
    scratch.pClip[v] = transformToClip(clipFromWorld, soup.positions[v]);

  const RasterFromNdc rasterFromNdc = RasterFromNdc::forCanvas(job.width, job.height);
  TriangleSetup setup;
  for (std::size_t t = 0; t < soup.size(); ++t) {
    const glm::vec4* c = &scratch.pClip[3 * t];
    if ((discard && (*discard)[t]) || (outcode(c[0]) | outcode(c[1]) | outcode(c[2])) != 0) {
      ++counts.outside;
      continue;
    }
    const glm::vec3 pRaster[3] = {rasterFromClip(rasterFromNdc, c[0]), rasterFromClip(rasterFromNdc, c[1]),
                                  rasterFromClip(rasterFromNdc, c[2])};
    switch (setupTriangle(pRaster, job.width, job.height, setup)) {
      case SetupOutcome::Degenerate2d: ++counts.degenerate2d; break;
      case SetupOutcome::Backfacing: ++counts.backfacing; break;
      case SetupOutcome::Empty: ++counts.rasterized; break;
      case SetupOutcome::Rasterize:
        ++counts.rasterized;
        rasterizeTriangle(setup, colors[t], fb, counts);
        break;
    }
  }
  return counts;
}

}  // namespace zbuf::ZBUF_KERNEL_NAMESPACE
