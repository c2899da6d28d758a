// Stage: raster. See rasterize_triangle.h. The loop walks the triangle's pixel box row by
// row, stepping the three edge functions by whole pixels; a pixel is covered when all
// three are non-negative (the fill rule is already in their constants).
#include "renderer/raster/rasterize_triangle.h"

#include <algorithm>
#include <cmath>

#include "renderer/pipeline/viewport.h"

namespace zbuf {
namespace {

// llvmpipe's fragment stage evaluates the plane with two fused multiply-adds.
inline float depthAt(const DepthPlane& p, int px, int py) {
  const float z = std::fma(p.dzdy, float(py), std::fma(p.dzdx, float(px), p.a0));
  return std::clamp(z, 0.0f, 1.0f);
}

struct F32Depth {
  float* plane;
  float fromWindow(float z) const { return z; }
};
struct Z24Depth {
  std::uint32_t* plane;
  std::uint32_t fromWindow(float z) const { return toZ24(z); }
};

template <typename Depth>
void rasterize(const TriangleSetup& t, std::uint32_t color, int width, std::uint32_t* colors,
               Depth depth, Counts& counts) {
  const EdgeFunction& e0 = t.edge[0];
  const EdgeFunction& e1 = t.edge[1];
  const EdgeFunction& e2 = t.edge[2];
  const std::int64_t x0 = std::int64_t(t.minX) * kSubpixelOne;
  std::uint64_t tested = 0, written = 0;
  for (int py = t.minY; py <= t.maxY; ++py) {
    const std::int64_t y = std::int64_t(py) * kSubpixelOne;
    std::int64_t f0 = e0.a * x0 + e0.b * y + e0.c;
    std::int64_t f1 = e1.a * x0 + e1.b * y + e1.c;
    std::int64_t f2 = e2.a * x0 + e2.b * y + e2.c;
    const std::size_t row = std::size_t(py) * std::size_t(width);
    for (int px = t.minX; px <= t.maxX; ++px) {
      if ((f0 | f1 | f2) >= 0) {
        ++tested;
        const auto z = depth.fromWindow(depthAt(t.depth, px, py));
        auto& stored = depth.plane[row + px];
        if (z < stored) {
          stored = z;
          colors[row + px] = color;
          ++written;
        }
      }
      f0 += e0.a * kSubpixelOne;
      f1 += e1.a * kSubpixelOne;
      f2 += e2.a * kSubpixelOne;
    }
  }
  counts.fragmentsTested += tested;
  counts.fragmentsWritten += written;
}

}  // namespace

void rasterizeTriangle(const TriangleSetup& setup, std::uint32_t color, Framebuffer& fb,
                       Counts& counts) {
  if (fb.depthFormat == DepthFormat::F32)
    rasterize(setup, color, fb.width, fb.color.data(), F32Depth{fb.depthF32.data()}, counts);
  else
    rasterize(setup, color, fb.width, fb.color.data(), Z24Depth{fb.depthZ24.data()}, counts);
}

}  // namespace zbuf
