// Stage: pipeline, steps 5 to 8 of contract section 4. Three raster-space vertices in; out,
// either the reason the triangle is dropped (edge-on, back-facing) or the integer edge
// functions with the fill rule folded in, the pixel bounding box, and the depth plane.
#pragma once

#include <cstdint>

#include <glm/vec3.hpp>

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
SetupOutcome setupTriangle(const glm::vec3 pRaster[3], int width, int height,
                           TriangleSetup& out);

}  // namespace zbuf
