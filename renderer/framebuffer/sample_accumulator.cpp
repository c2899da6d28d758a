// Stage: framebuffer. See sample_accumulator.h.
#include "renderer/framebuffer/sample_accumulator.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace zbuf {

void SampleAccumulator::reset(int width, int height) {
  const std::size_t n = std::size_t(width) * std::size_t(height);
  passes_ = 0;
  colorSum_.assign(n, 0);
  depthSum_.assign(n, 0.0);
}

void SampleAccumulator::checkRoom() const {
  if (passes_ >= kMaxAccumulatedPasses)
    throw std::length_error("SampleAccumulator: more than " + std::to_string(kMaxAccumulatedPasses) + " passes");
}

void SampleAccumulator::add(const std::vector<std::uint8_t>& rgb, const std::vector<float>& depth) {
  checkRoom();
  for (std::size_t i = 0; i < colorSum_.size(); ++i)
    colorSum_[i] += spreadChannels(std::uint32_t(rgb[3 * i]) << 16 | std::uint32_t(rgb[3 * i + 1]) << 8 | rgb[3 * i + 2]);
  for (std::size_t i = 0; i < depthSum_.size(); ++i) depthSum_[i] += depth[i];
  ++passes_;
}

void SampleAccumulator::add(const Framebuffer& fb, AddPlanesFn addPlanes) {
  checkRoom();
  addPlanes(fb, depthSum_.size(), colorSum_.data(), depthSum_.data());
  ++passes_;
}

void SampleAccumulator::resolve(std::vector<std::uint8_t>& rgb, std::vector<float>& depth,
                                ResolveSumsFn resolveLoop) const {
  rgb.resize(3 * colorSum_.size());
  depth.resize(depthSum_.size());
  resolveLoop(colorSum_.data(), depthSum_.data(), depthSum_.size(), std::uint32_t(std::max(passes_, 1)), rgb.data(),
              depth.data());
}

}  // namespace zbuf
