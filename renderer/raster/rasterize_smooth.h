// Stage: raster. Smooth shading (Gouraud, as OpenGL's GL_SMOOTH): a set-up triangle, its
// clip-space vertices and their colours in; its covered pixels depth-tested exactly as the
// flat rasterizer tests them (the same edge functions and depth plane, so coverage, depth and
// the counts are the flat render's), each written with the vertex colours interpolated
// perspective-correct at the pixel's centre.
//
// The weights are homogeneous barycentrics (Olano and Greer, "Triangle scan conversion using 2D
// homogeneous coordinates", 1997): vertex i's weight at a pixel is the plane through the other
// two clip-space vertices and the eye, evaluated there, and the three are divided by their sum.
// That is OpenGL's perspective-correct interpolation (attribute / w and 1 / w linear in the
// window) written without the divide by w, so it holds for the pieces that clipping makes and
// for vertices behind the eye alike: a piece is interpolated with its whole triangle's weights,
// which give the values OpenGL's clipper computes at the new vertices.
#pragma once

#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/pipeline/counts.h"
#include "renderer/pipeline/kernel_abi.h"
#include "renderer/pipeline/triangle_setup.h"
#include "renderer/pipeline/viewport.h"
#include "renderer/raster/rasterize_triangle.h"

namespace zbuf {

inline namespace ZBUF_KERNEL_ABI {

// Vertex i's weight at raster pixel (px, py) is a[i] px + b[i] py + c[i], up to a factor common
// to the three. In double: the planes are differences of products of clip coordinates.
struct SmoothColors {
  double a[3], b[3], c[3];
  double rgb[3][3];        // [vertex][channel], 0 to 255
  std::uint32_t provoking;  // vertex 2's colour, where the weights are undefined
};

inline SmoothColors smoothColors(const glm::vec4 pClip[3], const std::uint32_t rgb[3], int width, int height) {
  SmoothColors s;
  const glm::dvec3 col[3] = {{pClip[0].x, pClip[0].y, pClip[0].w},
                             {pClip[1].x, pClip[1].y, pClip[1].w},
                             {pClip[2].x, pClip[2].y, pClip[2].w}};
  const double hw = 0.5 * width, hh = 0.5 * height;
  // Scaled so the largest coefficient is about 1: the common factor is free.
  glm::dvec3 r[3];
  double largest = 0;
  for (int i = 0; i < 3; ++i) {
    r[i] = glm::cross(col[(i + 1) % 3], col[(i + 2) % 3]);
    largest = std::max({largest, std::abs(r[i].x), std::abs(r[i].y), std::abs(r[i].z)});
  }
  const double scale = largest > 0 && std::isfinite(largest) ? 1.0 / largest : 0.0;
  for (int i = 0; i < 3; ++i) {
    // NDC at the centre of pixel (px, py): u = (px + 0.5) / hw - 1, v = 1 - (py + 0.5) / hh
    // (RasterFromNdc: raster y grows downwards).
    const glm::dvec3 q = r[i] * scale;
    s.a[i] = q.x / hw;
    s.b[i] = -q.y / hh;
    s.c[i] = q.x * (0.5 / hw - 1.0) + q.y * (1.0 - 0.5 / hh) + q.z;
    for (int ch = 0; ch < 3; ++ch) s.rgb[i][ch] = double((rgb[i] >> (16 - 8 * ch)) & 0xFF);
  }
  s.provoking = rgb[2] & 0xFFFFFF;
  return s;
}

// The colour at a pixel centre, each channel rounded to nearest (ties to even) as a unorm8
// colour buffer stores it.
inline std::uint32_t smoothColorAt(const SmoothColors& s, int px, int py) {
  const double x = px, y = py;
  const double l0 = s.a[0] * x + s.b[0] * y + s.c[0], l1 = s.a[1] * x + s.b[1] * y + s.c[1],
               l2 = s.a[2] * x + s.b[2] * y + s.c[2];
  const double sum = l0 + l1 + l2;
  if (!(sum != 0) || !std::isfinite(sum)) return s.provoking;
  const double w0 = l0 / sum, w1 = l1 / sum, w2 = l2 / sum;
  std::uint32_t out = 0;
  for (int ch = 0; ch < 3; ++ch) {
    const double v = w0 * s.rgb[0][ch] + w1 * s.rgb[1][ch] + w2 * s.rgb[2][ch];
    const double clamped = std::isfinite(v) ? std::min(255.0, std::max(0.0, v)) : 0.0;
    out |= std::uint32_t(std::nearbyint(clamped)) << (16 - 8 * ch);
  }
  return out;
}

// The flat rasterizer's row loop (rasterize_triangle.h rasterizeRows), the colour computed for
// the pixels that pass the depth test.
inline void rasterizeSmoothTriangle(const TriangleSetup& setup, const SmoothColors& shade, Framebuffer& fb,
                                    Counts& counts) {
  const auto colorAt = [&shade](int px, int py) { return smoothColorAt(shade, px, py); };
  if (fb.depthFormat == DepthFormat::F32)
    raster_detail::rasterizeRows(setup, fb.width, fb.color.data(), raster_detail::F32Depth{fb.depthF32.data()}, counts,
                                 colorAt);
  else
    raster_detail::rasterizeRows(setup, fb.width, fb.color.data(), raster_detail::Z24Depth{fb.depthZ24.data()}, counts,
                                 colorAt);
}

}  // inline namespace ZBUF_KERNEL_ABI

}  // namespace zbuf
