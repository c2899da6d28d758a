// Stage: render. See render_job.h.
#include "renderer/render/render_job.h"

#include "renderer/view/sample_offsets.h"

namespace zbuf {

std::vector<RenderJob> samplePasses(const ViewParams& view, const std::optional<Camera>& camera, int samples,
                                    DepthFormat depthFormat) {
  std::vector<RenderJob> passes;
  for (const glm::dvec2& offset : sampleOffsets(samples)) {
    const ViewMatrices m = makeViewMatrices(view, camera, offset);
    passes.push_back({view.width, view.height, m.eyeFromWorld, m.clipFromEye, depthFormat});
  }
  return passes;
}

}  // namespace zbuf
