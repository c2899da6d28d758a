// Stage: pipeline, triangle setup. See triangle_setup.h.
#include "renderer/pipeline/triangle_setup.h"

#include <algorithm>

#include "renderer/pipeline/viewport.h"

namespace zbuf {
namespace {

std::int64_t floorDiv(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
std::int64_t ceilDiv(std::int64_t a, std::int64_t b) { return -floorDiv(-a, b); }

// llvmpipe's plane (lp_state_setup.c), in its order of float32 operations, anchored at the
// centre of raster pixel (0, 0) and built from the unsnapped positions.
DepthPlane depthPlane(const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2) {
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

}  // namespace

SetupOutcome setupTriangle(const glm::vec3 p[3], int width, int height, TriangleSetup& out) {
  std::int64_t X[3], Y[3];
  for (int i = 0; i < 3; ++i) {
    X[i] = snapToSubpixel(p[i].x);
    Y[i] = snapToSubpixel(p[i].y);
  }
  // Twice the signed area in raster space (y down): negative for a triangle that is
  // counter-clockwise in GL window coordinates (y up), that is, for a front face.
  const std::int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (Y[1] - Y[0]) * (X[2] - X[0]);
  if (area == 0) return SetupOutcome::Degenerate2d;
  if (area > 0) return SetupOutcome::Backfacing;

  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    // Inward-facing: F > 0 inside a front face.
    const std::int64_t a = Y[j] - Y[i], b = X[i] - X[j];
    // The fill rule (contract 4.7): a triangle owns its left edges (interior towards +x)
    // and its horizontal bottom edges in GL terms (interior towards -y in raster space).
    const bool owned = a > 0 || (a == 0 && b < 0);
    out.edge[i] = {a, b, -a * X[i] - b * Y[i] - (owned ? 0 : 1)};
  }

  // Pixel centres sit at multiples of 256 in sub-pixel coordinates.
  const std::int64_t lo_x = std::min({X[0], X[1], X[2]}), hi_x = std::max({X[0], X[1], X[2]});
  const std::int64_t lo_y = std::min({Y[0], Y[1], Y[2]}), hi_y = std::max({Y[0], Y[1], Y[2]});
  out.minX = static_cast<int>(std::max<std::int64_t>(0, ceilDiv(lo_x, kSubpixelOne)));
  out.minY = static_cast<int>(std::max<std::int64_t>(0, ceilDiv(lo_y, kSubpixelOne)));
  out.maxX = static_cast<int>(std::min<std::int64_t>(width - 1, floorDiv(hi_x, kSubpixelOne)));
  out.maxY = static_cast<int>(std::min<std::int64_t>(height - 1, floorDiv(hi_y, kSubpixelOne)));
  out.depth = depthPlane(p[0], p[1], p[2]);
  if (out.minX > out.maxX || out.minY > out.maxY) return SetupOutcome::Empty;
  return SetupOutcome::Rasterize;
}

}  // namespace zbuf
