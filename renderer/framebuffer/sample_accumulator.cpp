// Stage: framebuffer. See sample_accumulator.h.
#include "renderer/framebuffer/sample_accumulator.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace zbuf {

void SampleAccumulator::reset(int width, int height) {
  const std::size_t n = std::size_t(width) * std::size_t(height);
  passes_ = 0;
  width_ = width, height_ = height;
  summed_ = RowRange{};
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

void SampleAccumulator::sumRows(const RowRange& rows) {
  if (rows.empty()) return;
  if (passes_ == 0) {  // the first pass stores its values in them
    summed_.add(rows);
    return;
  }
  const double background = double(passes_) * kClearDepth;
  const auto fill = [&](int y0, int y1) {  // rows [y0, y1)
    if (y0 >= y1) return;
    const auto [first, last] = RowRange{y0, y1 - 1}.pixels(width_);
    std::fill(colorSum_.begin() + std::ptrdiff_t(first), colorSum_.begin() + std::ptrdiff_t(last), 0);
    std::fill(depthSum_.begin() + std::ptrdiff_t(first), depthSum_.begin() + std::ptrdiff_t(last), background);
  };
  if (summed_.empty()) {
    fill(rows.first, rows.last + 1);
  } else {
    fill(rows.first, summed_.first);
    fill(summed_.last + 1, rows.last + 1);
  }
  summed_.add(rows);
}

void SampleAccumulator::add(const std::vector<std::uint8_t>& rgb, const std::vector<float>& depth) {
  checkRoom(1);
  if (passes_ == 0) clearSums();
  sumRows(RowRange::all(height_));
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
  RowRange drawn;
  for (const Framebuffer* fb : passes) drawn.add(fb->dirty);
  sumRows(drawn);
  if (!summed_.empty()) {
    // A range's sums stay in cache while every pass is added to them.
    const auto [first, last] = summed_.pixels(width_);
    forRanges(first, last, [&](std::size_t a, std::size_t b) {
      for (std::size_t k = 0; k < passes.size(); ++k)
        addPlanes(*passes[k], a, b, colorSum_.data(), depthSum_.data(), passes_ == 0 && k == 0);
    });
  }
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
  const auto [first, last] = summed_.pixels(width_);
  forRanges(first, last, [&](std::size_t a, std::size_t b) {
    resolveLoop(colorSum_.data() + a, depthSum_.data() + a, b - a, n, rgb.data() + 3 * a, depth.data() + a);
  });
  // The rows no pass drew: what resolveLoop makes of n cleared pixels' sums (colour 0 averages
  // to 0), without reading them.
  const float background = float(double(passes_) * kClearDepth / double(n));
  std::fill(rgb.begin(), rgb.begin() + std::ptrdiff_t(3 * first), 0);
  std::fill(rgb.begin() + std::ptrdiff_t(3 * last), rgb.end(), 0);
  std::fill(depth.begin(), depth.begin() + std::ptrdiff_t(first), background);
  std::fill(depth.begin() + std::ptrdiff_t(last), depth.end(), background);
}

}  // namespace zbuf
