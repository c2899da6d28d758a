// Stage: framebuffer. See depth_visualization.h.
#include "renderer/framebuffer/depth_visualization.h"

#include <algorithm>
#include <cmath>

namespace zbuf {

DepthRange coveredDepthRange(const std::vector<float>& depth) {
  DepthRange r{1.0f, 0.0f, 0};
  for (float z : depth)
    if (z < 1.0f) {
      r.zmin = std::min(r.zmin, z);
      r.zmax = std::max(r.zmax, z);
      ++r.covered;
    }
  if (r.covered == 0) r.zmin = r.zmax = 1.0f;
  return r;
}

std::vector<std::uint8_t> visualizeDepth(const std::vector<float>& depth) {
  const DepthRange range = coveredDepthRange(depth);
  const double span = double(range.zmax) - double(range.zmin);
  std::vector<std::uint8_t> rgb(depth.size() * 3);
  for (std::size_t i = 0; i < depth.size(); ++i) {
    std::uint8_t* p = &rgb[3 * i];
    if (!(depth[i] < 1.0f)) {
      p[0] = 0, p[1] = 0, p[2] = 64;
      continue;
    }
    const double t = span > 0 ? (double(depth[i]) - range.zmin) / span : 0.0;
    const auto grey = static_cast<std::uint8_t>(std::lround(255.0 - 207.0 * t));
    p[0] = p[1] = p[2] = grey;
  }
  return rgb;
}

}  // namespace zbuf
