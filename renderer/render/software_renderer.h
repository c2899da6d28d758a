// Stage: render. The software renderer: a triangle soup, its colours and a render job in;
// the framebuffer and the counts out. One redraw is the whole job of contract section 4:
// clear, transform every vertex, frustum rule, divide and viewport, snap, cull, rasterize
// with the depth test, and the conversion to RGB8.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec4.hpp>

#include "renderer/framebuffer/framebuffer.h"
#include "renderer/render/render_job.h"
#include "renderer/scene/triangle_soup.h"

namespace zbuf {

class SoftwareRenderer {
 public:
  // colors holds one 0xRRGGBB per soup triangle (scene/triangle_colors.h). Storage is kept
  // between redraws, so a redraw of the same size allocates nothing.
  const Counts& redraw(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                       const RenderJob& job);

  const Framebuffer& framebuffer() const { return fb_; }
  const std::vector<std::uint8_t>& rgb() const { return rgb_; }
  const Counts& counts() const { return counts_; }

  // The last redraw as a RenderResult (copies the planes).
  RenderResult result() const;

 private:
  Framebuffer fb_;
  std::vector<glm::vec4> pClip_;
  std::vector<std::uint8_t> rgb_;
  Counts counts_;
};

// One render, for callers that draw once.
RenderResult renderSoftware(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                            const RenderJob& job);

}  // namespace zbuf
