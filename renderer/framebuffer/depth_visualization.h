// Stage: framebuffer. Window depth in; an RGB8 picture of it out, for people to look at.
// The mapping (docs/depth-visualization.md): over the pixels that something was drawn on
// (depth < 1), zmin..zmax is stretched to grey 255 (nearest) .. 48 (farthest), linear in
// window z, so structure shows whatever the depth range of the scene; a flat range is all
// 255. The background (depth 1.0, never written) is a dark blue, (0, 0, 64), so it cannot be
// mistaken for the far end of the scene.
#pragma once

#include <cstdint>
#include <vector>

namespace zbuf {

struct DepthRange {
  float zmin = 1, zmax = 1;
  std::size_t covered = 0;
};

DepthRange coveredDepthRange(const std::vector<float>& depth);

std::vector<std::uint8_t> visualizeDepth(const std::vector<float>& depth);

}  // namespace zbuf
