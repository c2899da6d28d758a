// Stage: framebuffer. The box filter of supersampling (contract section 6): the passes'
// RGB8 images and window depths in, one at a time; out, per channel floor((sum + N/2) / N)
// (halves round up) and the per-pixel mean depth. The partial average after k passes is
// what progressive refinement shows. Shared by the software renderer and the reference,
// so both average the same way.
#pragma once

#include <cstdint>
#include <vector>

#include "renderer/framebuffer/framebuffer.h"

namespace zbuf {

class SampleAccumulator {
 public:
  void reset(int width, int height);
  // rgb: 3 bytes per pixel; depth: window z per pixel; both in the same pixel order.
  void add(const std::vector<std::uint8_t>& rgb, const std::vector<float>& depth);
  // The same straight from a framebuffer's planes (packed colour, f32 or z24 depth), with
  // the depth as Framebuffer::depthAsFloat gives it: no RGB8 or float copy per pass.
  void add(const Framebuffer& fb);
  int passes() const { return passes_; }
  // The average of the passes added so far.
  void resolve(std::vector<std::uint8_t>& rgb, std::vector<float>& depth) const;

 private:
  int passes_ = 0;
  std::vector<std::uint32_t> colorSum_;
  std::vector<double> depthSum_;
};

}  // namespace zbuf
