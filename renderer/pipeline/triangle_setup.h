// Stage: pipeline, steps 5 to 8 of contract section 4. Three raster-space vertices in; out,
// either the reason the triangle is dropped (edge-on, back-facing) or the integer edge
// functions with the fill rule folded in, the pixel bounding box, and the depth plane.
#pragma once

#include <algorithm>
#include <cstdint>

#include <glm/vec3.hpp>

#include "renderer/pipeline/counts.h"
#include "renderer/pipeline/kernel_abi.h"
#include "renderer/pipeline/viewport.h"

namespace zbuf {

// F(X, Y) = a X + b Y + c on sub-pixel coordinates; a pixel centre is covered by the edge
// when F >= 0. c carries the fill rule: -1 on edges the triangle does not own, so that a
// centre exactly on such an edge (F = 0 before the bias) is left to the neighbour.
struct EdgeFunction {
  std::int64_t a, b, c;
};

// z(px, py) = a0 + dzdx px + dzdy py at the centre of raster pixel (px, py), in float32.
struct DepthPlane {
  float a0, dzdx, dzdy;
};

struct TriangleSetup {
  EdgeFunction edge[3];
  DepthPlane depth;
  int minX, minY, maxX, maxY;  // raster pixels, inclusive, clamped to the canvas
};

enum class SetupOutcome { Rasterize, Degenerate2d, Backfacing, Empty };

// Front faces are counter-clockwise in GL window coordinates (glFrontFace(GL_CCW)); back
// faces are culled. Empty: a front face whose box holds no pixel centre of the canvas.
// Defined here, inline, so that the pass kernel (render/pass_kernel.cpp) compiles it once
// per CPU level.

inline namespace ZBUF_KERNEL_ABI {

// A triangle's count under its outcome: an empty box counts as rasterized.
inline void countOutcome(SetupOutcome outcome, Counts& counts) {
  switch (outcome) {
    case SetupOutcome::Degenerate2d: ++counts.degenerate2d; break;
    case SetupOutcome::Backfacing: ++counts.backfacing; break;
    case SetupOutcome::Empty:
    case SetupOutcome::Rasterize: ++counts.rasterized; break;
  }
}

namespace setup_detail {

// llvmpipe's plane (lp_state_setup.c), in its order of float32 operations, anchored at the
// centre of raster pixel (0, 0) and built from the unsnapped positions.
inline DepthPlane depthPlane(const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2) {
  const float x0c = v0.x - 0.5f, y0c = v0.y - 0.5f;
  const float dx01 = v0.x - v1.x, dy01 = v0.y - v1.y;
  const float dx20 = v2.x - v0.x, dy20 = v2.y - v0.y;
  const float ooa = 1.0f / (dx01 * dy20 - dx20 * dy01);
  const float dx01o = dx01 * ooa, dy01o = dy01 * ooa, dx20o = dx20 * ooa, dy20o = dy20 * ooa;
  const float dz01 = v0.z - v1.z, dz20 = v2.z - v0.z;
  const float dzdx = dz01 * dy20o - dz20 * dy01o;
  const float dzdy = dz20 * dx01o - dz01 * dx20o;
  const float a0 = v0.z - (dzdx * x0c + dzdy * y0c);
  return {a0, dzdx, dzdy};
}

}  // namespace setup_detail

// A front face's three edge functions from its snapped vertices.
inline void edgeFunctions(const std::int64_t X[3], const std::int64_t Y[3], EdgeFunction edge[3]) {
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    // Inward-facing: F > 0 inside a front face.
    const std::int64_t a = Y[j] - Y[i], b = X[i] - X[j];
    // The fill rule (contract 4.7): a triangle owns its left edges (interior towards +x)
    // and its horizontal bottom edges in GL terms (interior towards -y in raster space).
    const bool owned = a > 0 || (a == 0 && b < 0);
    edge[i] = {a, b, -a * X[i] - b * Y[i] - (owned ? 0 : 1)};
  }
}

// From snapped sub-pixel positions X, Y (snapToSubpixel) and the unsnapped raster positions
// p, which the depth plane is built from.
inline SetupOutcome setupSnapped(const std::int32_t X32[3], const std::int32_t Y32[3], const glm::vec3 p[3], int width,
                                 int height, TriangleSetup& out) {
  const std::int64_t X[3] = {X32[0], X32[1], X32[2]}, Y[3] = {Y32[0], Y32[1], Y32[2]};
  // Twice the signed area in raster space (y down): negative for a triangle that is
  // counter-clockwise in GL window coordinates (y up), that is, for a front face.
  const std::int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (Y[1] - Y[0]) * (X[2] - X[0]);
  if (area == 0) return SetupOutcome::Degenerate2d;
  if (area > 0) return SetupOutcome::Backfacing;

  // Pixel centres sit at multiples of 256 in sub-pixel coordinates; an arithmetic shift
  // floors.
  static_assert(kSubpixelOne == 256);
  const std::int64_t lo_x = std::min({X[0], X[1], X[2]}), hi_x = std::max({X[0], X[1], X[2]});
  const std::int64_t lo_y = std::min({Y[0], Y[1], Y[2]}), hi_y = std::max({Y[0], Y[1], Y[2]});
  out.minX = static_cast<int>(std::max<std::int64_t>(0, (lo_x + kSubpixelOne - 1) >> kSubpixelBits));
  out.minY = static_cast<int>(std::max<std::int64_t>(0, (lo_y + kSubpixelOne - 1) >> kSubpixelBits));
  out.maxX = static_cast<int>(std::min<std::int64_t>(width - 1, hi_x >> kSubpixelBits));
  out.maxY = static_cast<int>(std::min<std::int64_t>(height - 1, hi_y >> kSubpixelBits));
  if (out.minX > out.maxX || out.minY > out.maxY) return SetupOutcome::Empty;

  edgeFunctions(X, Y, out.edge);
  out.depth = setup_detail::depthPlane(p[0], p[1], p[2]);
  return SetupOutcome::Rasterize;
}

inline SetupOutcome setupTriangle(const glm::vec3 p[3], int width, int height, TriangleSetup& out) {
  std::int32_t X[3], Y[3];
  for (int i = 0; i < 3; ++i) {
    X[i] = snapToSubpixel(p[i].x);
    Y[i] = snapToSubpixel(p[i].y);
  }
  return setupSnapped(X, Y, p, width, height, out);
}

}  // inline namespace ZBUF_KERNEL_ABI

}  // namespace zbuf
