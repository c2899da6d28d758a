// Stage: framebuffer. See framebuffer.h.
#include "renderer/framebuffer/framebuffer.h"

#include <algorithm>

namespace zbuf {

void Framebuffer::reset(int w, int h, DepthFormat format) {
  resize(w, h, format);
  clear();
}

void Framebuffer::resize(int w, int h, DepthFormat format) {
  if (w != width || h != height || format != depthFormat) dirty = RowRange::all(h);
  width = w;
  height = h;
  depthFormat = format;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  color.resize(n);
  if (format == DepthFormat::F32) {
    depthF32.resize(n);
    depthZ24.clear();
  } else {
    depthZ24.resize(n);
    depthF32.clear();
  }
}

void Framebuffer::startPass() {
  clearing_ = dirty;
  dirty = RowRange::all(height);
}

void Framebuffer::clearRows(int y0, int y1) {
  const RowRange rows{std::max(y0, clearing_.first), std::min(y1 - 1, clearing_.last)};
  if (rows.empty()) return;
  const auto [first, last] = rows.pixels(width);
  std::fill(color.begin() + std::ptrdiff_t(first), color.begin() + std::ptrdiff_t(last), 0u);
  if (depthFormat == DepthFormat::F32)
    std::fill(depthF32.begin() + std::ptrdiff_t(first), depthF32.begin() + std::ptrdiff_t(last), 1.0f);
  else
    std::fill(depthZ24.begin() + std::ptrdiff_t(first), depthZ24.begin() + std::ptrdiff_t(last), kZ24Max);
}

void Framebuffer::clear() {
  std::fill(color.begin(), color.end(), 0u);
  std::fill(depthF32.begin(), depthF32.end(), 1.0f);
  std::fill(depthZ24.begin(), depthZ24.end(), kZ24Max);
  dirty = RowRange{};
}

std::vector<float> Framebuffer::depthAsFloat() const {
  if (depthFormat == DepthFormat::F32) return depthF32;
  std::vector<float> out(depthZ24.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = z24ToFloat(depthZ24[i]);
  return out;
}

}  // namespace zbuf
