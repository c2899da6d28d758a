// Stage: framebuffer. See sample_accumulator.h.
#include "renderer/framebuffer/sample_accumulator.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace zbuf {

void SampleAccumulator::reset(int width, int height) {
  const std::size_t n = std::size_t(width) * std::size_t(height);
  passes_ = 0;
  colorSum_.resize(n);  // no clearing: the first pass stores its values (addPlanesToSums)
  depthSum_.resize(n);
}

void SampleAccumulator::clearSums() {
  std::fill(colorSum_.begin(), colorSum_.end(), 0);
  std::fill(depthSum_.begin(), depthSum_.end(), 0.0);
}

void SampleAccumulator::checkRoom(std::size_t more) const {
  if (std::size_t(passes_) + more > std::size_t(kMaxAccumulatedPasses))
    throw std::length_error("SampleAccumulator: more than " + std::to_string(kMaxAccumulatedPasses) + " passes");
}

void SampleAccumulator::add(const std::vector<std::uint8_t>& rgb, const std::vector<float>& depth) {
  checkRoom(1);
  if (passes_ == 0) clearSums();
  for (std::size_t i = 0; i < colorSum_.size(); ++i)
    colorSum_[i] += spreadChannels(std::uint32_t(rgb[3 * i]) << 16 | std::uint32_t(rgb[3 * i + 1]) << 8 | rgb[3 * i + 2]);
  for (std::size_t i = 0; i < depthSum_.size(); ++i) depthSum_[i] += depth[i];
  ++passes_;
}

void SampleAccumulator::add(const Framebuffer& fb, AddPlanesFn addPlanes) {
  const Framebuffer* one = &fb;
  add(std::span<const Framebuffer* const>(&one, 1), addPlanes, &serially);
}

void SampleAccumulator::add(std::span<const Framebuffer* const> passes, AddPlanesFn addPlanes,
                            const ForPixelRanges& forRanges) {
  checkRoom(passes.size());
  // A range's sums stay in cache while every pass is added to them.
  forRanges(depthSum_.size(), [&](std::size_t first, std::size_t last) {
    for (std::size_t k = 0; k < passes.size(); ++k)
      addPlanes(*passes[k], first, last, colorSum_.data(), depthSum_.data(), passes_ == 0 && k == 0);
  });
  passes_ += int(passes.size());
}

void SampleAccumulator::resolve(std::vector<std::uint8_t>& rgb, std::vector<float>& depth, ResolveSumsFn resolveLoop,
                                const ForPixelRanges& forRanges) const {
  rgb.resize(3 * colorSum_.size());
  depth.resize(depthSum_.size());
  if (passes_ == 0) {  // nothing added: black, depth 0
    std::fill(rgb.begin(), rgb.end(), 0);
    std::fill(depth.begin(), depth.end(), 0.0f);
    return;
  }
  const std::uint32_t n = std::uint32_t(passes_);
  forRanges(depthSum_.size(), [&](std::size_t first, std::size_t last) {
    resolveLoop(colorSum_.data() + first, depthSum_.data() + first, last - first, n, rgb.data() + 3 * first,
                depth.data() + first);
  });
}

}  // namespace zbuf
