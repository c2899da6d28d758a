// Stage: render. See software_renderer.h.
#include "renderer/render/software_renderer.h"

#include "renderer/pipeline/frustum_rule.h"
#include "renderer/pipeline/triangle_setup.h"
#include "renderer/pipeline/vertex_transform.h"
#include "renderer/pipeline/viewport.h"
#include "renderer/raster/rasterize_triangle.h"

namespace zbuf {

const Counts& SoftwareRenderer::redraw(const TriangleSoup& soup,
                                       std::span<const std::uint32_t> colors,
                                       const RenderJob& job) {
  fb_.reset(job.width, job.height, job.depthFormat);
  counts_ = Counts{};
  counts_.input = soup.input;
  counts_.degenerate3d = soup.degenerate3d;

  const glm::mat4 clipFromWorld = clipFromWorldFloat(job.clipFromEye, job.eyeFromWorld);
  pClip_.resize(soup.positions.size());
  transformToClip(clipFromWorld, soup.positions, pClip_);

  const RasterFromNdc rasterFromNdc = RasterFromNdc::forCanvas(job.width, job.height);
  TriangleSetup setup;
  for (std::size_t t = 0; t < soup.size(); ++t) {
    const glm::vec4* c = &pClip_[3 * t];
    if ((outcode(c[0]) | outcode(c[1]) | outcode(c[2])) != 0) {
      ++counts_.outside;
      continue;
    }
    const glm::vec3 pRaster[3] = {rasterFromClip(rasterFromNdc, c[0]),
                                  rasterFromClip(rasterFromNdc, c[1]),
                                  rasterFromClip(rasterFromNdc, c[2])};
    switch (setupTriangle(pRaster, job.width, job.height, setup)) {
      case SetupOutcome::Degenerate2d: ++counts_.degenerate2d; break;
      case SetupOutcome::Backfacing: ++counts_.backfacing; break;
      case SetupOutcome::Empty: ++counts_.rasterized; break;
      case SetupOutcome::Rasterize:
        ++counts_.rasterized;
        rasterizeTriangle(setup, colors[t], fb_, counts_);
        break;
    }
  }
  fb_.toRgb8(rgb_);
  return counts_;
}

RenderResult SoftwareRenderer::result() const {
  RenderResult r;
  r.width = fb_.width;
  r.height = fb_.height;
  r.depthFormat = fb_.depthFormat;
  r.rgb = rgb_;
  r.depth = fb_.depthAsFloat();
  r.depthZ24 = fb_.depthZ24;
  r.counts = counts_;
  r.renderer = "zbuf";
  return r;
}

RenderResult renderSoftware(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                            const RenderJob& job) {
  SoftwareRenderer renderer;
  renderer.redraw(soup, colors, job);
  return renderer.result();
}

}  // namespace zbuf
