// Test support: triangles placed directly in GL window coordinates (contract section 3,
// y up, pixel centres at i + 0.5). The job uses identity matrices, so world = clip = NDC
// with w = 1, and a window position x maps to NDC 2x/W - 1 exactly for the multiples of
// 1/256 pixel the tests use.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "renderer/render/software_renderer.h"
#include "renderer/scene/triangle_colors.h"
#include "renderer/scene/triangle_soup.h"

namespace zbuf::test {

struct WindowScene {
  int width, height;
  TriangleSoup soup;

  WindowScene(int w, int h) : width(w), height(h) {}

  // z is window depth in [0, 1].
  void add(glm::vec2 a, glm::vec2 b, glm::vec2 c, float za = 0.5f, float zb = 0.5f, float zc = 0.5f) {
    soup.add(ndc(a, za), ndc(b, zb), ndc(c, zc), 0);
  }
  glm::vec3 ndc(glm::vec2 p, float z) const {
    return {2.0f * p.x / float(width) - 1.0f, 2.0f * p.y / float(height) - 1.0f, 2.0f * z - 1.0f};
  }
  RenderJob job(DepthFormat format = DepthFormat::Z24) const {
    RenderJob j;
    j.width = width;
    j.height = height;
    j.depthFormat = format;
    return j;
  }
  RenderResult render(ColorMode mode = ColorMode::Id, DepthFormat format = DepthFormat::Z24) const {
    return renderSoftware(soup, triangleColors(soup, mode), job(format));
  }
  // How many triangles write each pixel, each triangle rendered alone: index j * W + i,
  // j = 0 the bottom row.
  std::vector<int> writesPerPixel() const {
    std::vector<int> writes(std::size_t(width) * height, 0);
    for (std::size_t t = 0; t < soup.size(); ++t) {
      TriangleSoup one;
      one.add(soup.positions[3 * t], soup.positions[3 * t + 1], soup.positions[3 * t + 2], 0);
      const RenderResult r = renderSoftware(one, std::vector<std::uint32_t>{0xFFFFFF}, job());
      for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i)
          if (r.colorAt(i, j) != 0) ++writes[std::size_t(j) * width + i];
    }
    return writes;
  }
};

}  // namespace zbuf::test
