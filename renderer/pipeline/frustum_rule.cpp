// Stage: pipeline, the frustum rule across sample passes. See frustum_rule.h.
#include "renderer/pipeline/frustum_rule.h"

#include "renderer/pipeline/vertex_transform.h"

namespace zbuf {

std::vector<std::uint8_t> outsideInAnyPass(const TriangleSoup& soup, std::span<const RenderJob> passes) {
  std::vector<std::uint8_t> outside(soup.size(), 0);
  for (const RenderJob& job : passes) {
    if (job.frustumMode == FrustumMode::Clip) continue;  // each pass clips on its own
    const glm::mat4 clipFromWorld = clipFromWorldFloat(job.clipFromEye, job.eyeFromWorld);
    const std::shared_ptr<const TriangleSoup> drawn = passSoup(job, soup);  // where the triangles are in this pass
    for (std::size_t t = 0; t < soup.size(); ++t) {
      if (outside[t]) continue;
      std::uint8_t code = 0;
      for (int v = 0; v < 3; ++v) code |= outcode(transformToClip(clipFromWorld, drawn->positions[3 * t + v]));
      outside[t] = code != 0;
    }
  }
  return outside;
}

}  // namespace zbuf
