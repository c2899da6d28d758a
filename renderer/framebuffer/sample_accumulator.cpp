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

void SampleAccumulator::add(const Framebuffer& fb) {
  const std::size_t n = depthSum_.size();
  const std::uint32_t* color = fb.color.data();
  std::uint32_t* sum = colorSum_.data();
  for (std::size_t i = 0; i < n; ++i) {
    sum[3 * i + 0] += (color[i] >> 16) & 0xff;
    sum[3 * i + 1] += (color[i] >> 8) & 0xff;
    sum[3 * i + 2] += color[i] & 0xff;
  }
  if (fb.depthFormat == DepthFormat::F32) {
    for (std::size_t i = 0; i < n; ++i) depthSum_[i] += fb.depthF32[i];
  } else {
    for (std::size_t i = 0; i < n; ++i) depthSum_[i] += z24ToFloat(fb.depthZ24[i]);
  }
  ++passes_;
}

void SampleAccumulator::resolve(std::vector<std::uint8_t>& rgb, std::vector<float>& depth) const {
  const std::uint32_t n = std::uint32_t(std::max(passes_, 1));
  rgb.resize(colorSum_.size());
  // A channel's sum is at most 255 n: a table of the rounded quotients replaces a division
  // per channel (1.2 of W5's 1.5 ms of resolve went to the divisions).
  std::vector<std::uint8_t> quotient(255 * std::size_t(n) + 1);
  for (std::uint32_t sum = 0; sum < quotient.size(); ++sum) quotient[sum] = std::uint8_t((sum + n / 2) / n);
  for (std::size_t i = 0; i < colorSum_.size(); ++i) rgb[i] = quotient[colorSum_[i]];
  depth.resize(depthSum_.size());
  for (std::size_t i = 0; i < depthSum_.size(); ++i) depth[i] = float(depthSum_[i] / double(n));
}

}  // namespace zbuf
