// Stage: framebuffer. See sample_accumulator.h.
#include "renderer/framebuffer/sample_accumulator.h"

#include <algorithm>

namespace zbuf {

void SampleAccumulator::reset(int width, int height) {
  const std::size_t n = std::size_t(width) * std::size_t(height);
  passes_ = 0;
  colorSum_.assign(3 * n, 0);
  depthSum_.assign(n, 0.0);
}

void SampleAccumulator::add(const std::vector<std::uint8_t>& rgb, const std::vector<float>& depth) {
  for (std::size_t i = 0; i < colorSum_.size(); ++i) colorSum_[i] += rgb[i];
  for (std::size_t i = 0; i < depthSum_.size(); ++i) depthSum_[i] += depth[i];
  ++passes_;
}

void SampleAccumulator::resolve(std::vector<std::uint8_t>& rgb, std::vector<float>& depth) const {
  const std::uint32_t n = std::uint32_t(std::max(passes_, 1));
  rgb.resize(colorSum_.size());
  for (std::size_t i = 0; i < colorSum_.size(); ++i) rgb[i] = std::uint8_t((colorSum_[i] + n / 2) / n);
  depth.resize(depthSum_.size());
  for (std::size_t i = 0; i < depthSum_.size(); ++i) depth[i] = float(depthSum_[i] / double(n));
}

}  // namespace zbuf
