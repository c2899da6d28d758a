// Stage: render. See render_job.h.
#include "renderer/render/render_job.h"

#include "renderer/view/sample_offsets.h"

namespace zbuf {

std::optional<FrustumMode> parseFrustumMode(std::string_view name) {
  if (name == "discard") return FrustumMode::Discard;
  if (name == "clip") return FrustumMode::Clip;
  return std::nullopt;
}

std::string_view toString(FrustumMode mode) { return mode == FrustumMode::Clip ? "clip" : "discard"; }

std::vector<RenderJob> samplePasses(const ViewParams& view, const std::optional<Camera>& camera, int samples,
                                    DepthFormat depthFormat, FrustumMode frustumMode) {
  std::vector<RenderJob> passes;
  for (const glm::dvec2& offset : sampleOffsets(samples)) {
    const ViewMatrices m = makeViewMatrices(view, camera, offset);
    passes.push_back({view.width, view.height, m.eyeFromWorld, m.clipFromEye, depthFormat, frustumMode});
  }
  return passes;
}

}  // namespace zbuf
