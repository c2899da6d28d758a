// Stage: render. See render_job.h.
#include "renderer/render/render_job.h"

#include "renderer/view/sample_offsets.h"

namespace zbuf {

std::shared_ptr<const TriangleSoup> passSoup(const RenderJob& job, const TriangleSoup& redrawSoup) {
  if (job.motion) return job.motion->at(job.time);
  return std::shared_ptr<const TriangleSoup>(std::shared_ptr<const TriangleSoup>(), &redrawSoup);  // not owned
}

RenderJob samplePass(const ViewParams& view, const std::optional<Camera>& camera, glm::dvec2 pixelShift,
                     glm::dvec2 lensPoint, const DepthOfField& dof, DepthFormat depthFormat, FrustumMode frustumMode) {
  const ViewMatrices m = dof.enabled()
                             ? makeViewMatrices(view, camera, pixelShift, LensShift{dof.aperture * lensPoint, dof.focus})
                             : makeViewMatrices(view, camera, pixelShift);
  return {view.width, view.height, m.eyeFromWorld, m.clipFromEye, depthFormat, frustumMode, nullptr, 0};
}

std::vector<RenderJob> samplePasses(const ViewParams& view, const std::optional<Camera>& camera, int samples,
                                    DepthFormat depthFormat, FrustumMode frustumMode, const DepthOfField& dof) {
  validate(dof);
  const std::vector<glm::dvec2> offsets = sampleOffsets(samples);
  const std::vector<glm::dvec2> lens = lensOffsets(samples);
  std::vector<RenderJob> passes;
  for (std::size_t k = 0; k < offsets.size(); ++k)
    passes.push_back(samplePass(view, camera, offsets[k], lens[k], dof, depthFormat, frustumMode));
  return passes;
}

}  // namespace zbuf
