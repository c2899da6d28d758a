// Stage: pipeline, step 3 of contract section 4 in mode clip: what Mesa's draw module
// (draw_pipe_clip.c) does for llvmpipe. In: a triangle's three clip-space vertices and their
// raster positions (rule 4.4's arithmetic); out: whether it passes unchanged, is outside, or
// the clipped convex polygon (up to 9 vertices) with each vertex's raster position, to be
// emitted as the fan (P[i-1], P[i], P0).
//
// As in SwiftShader's clipper, the outcodes are computed once per vertex, whole triangles
// are accepted or rejected first, and only the planes some vertex is outside of are
// clipped, into fixed-capacity storage.
//
// Why no fixed-point overflow can follow: every vertex of a clipped polygon has dp >= 0 for
// every plane it was clipped against, up to one float rounding of the interpolation, so
// -w <= x, y <= w and its NDC lie in [-1, 1] (give or take a few ulps); its raster position
// is then within a pixel of the canvas, far inside the 8.8 sub-pixel range of a 16384-pixel
// canvas. A vertex of a triangle that needed no clipping is inside every plane already. The
// one way to a non-finite position is w = 0 on all planes at once (the eye point itself),
// which the caller drops.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <utility>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/pipeline/counts.h"
#include "renderer/pipeline/kernel_abi.h"
#include "renderer/pipeline/triangle_setup.h"
#include "renderer/pipeline/viewport.h"

namespace zbuf {

// Sutherland-Hodgman against 6 planes adds at most one vertex per plane.
constexpr int kMaxClippedVertices = 3 + 6;

struct ClippedPolygon {
  int count = 0;
  glm::vec4 pClip[kMaxClippedVertices + 1];  // one more for the walk's wrap-around
  glm::vec3 pRaster[kMaxClippedVertices + 1];
};

enum class ClipOutcome { Inside, Outside, Clipped };

inline namespace ZBUF_KERNEL_ABI {

namespace clip_detail {

// The plane distance of Mesa's dot4 with its plane vectors, in float32, left to right:
// ((x p0 + y p1) + z p2) + w p3. Planes: 0 w - x, 1 w + x, 2 w - y, 3 w + y, 4 w + z (near),
// 5 w - z (far).
inline float planeDistance(const glm::vec4& c, int plane) {
  static constexpr float kPlanes[6][4] = {{-1, 0, 0, 1}, {1, 0, 0, 1}, {0, -1, 0, 1},
                                          {0, 1, 0, 1},  {0, 0, 1, 1}, {0, 0, -1, 1}};
  const float* p = kPlanes[plane];
  return ((c.x * p[0] + c.y * p[1]) + c.z * p[2]) + c.w * p[3];
}

// base + t (other - base), per component in float32 (Mesa's LINTERP), then the new window
// position as draw_pipe_clip.c's interp() forms it: oow = 1/w, then (x oow) scale + offset
// with separate roundings (it is C, built without fused multiply-adds), unlike the vertex
// stage's fused viewport (rule 4.4).
inline void interpolate(const RasterFromNdc& v, float t, const glm::vec4& base, const glm::vec4& other,
                        glm::vec4& pClip, glm::vec3& pRaster) {
  pClip = {base.x + t * (other.x - base.x), base.y + t * (other.y - base.y), base.z + t * (other.z - base.z),
           base.w + t * (other.w - base.w)};
  const float oow = 1.0f / pClip.w;
  const float x = pClip.x * oow, y = pClip.y * oow, z = pClip.z * oow;
  const float sx = x * v.scaleX, sy = y * v.scaleY, sz = z * v.scaleZ;
  pRaster = {sx + v.offsetX, sy + v.offsetY, sz + v.offsetZ};
}

}  // namespace clip_detail

// clipMask's bits: one per plane.
constexpr std::uint8_t kClipPlaneBits = 0x3f;

// Bit k set: the vertex is outside plane k (its distance is negative). A vertex on a plane is
// inside, unlike mode discard's strict rule.
inline std::uint8_t clipMask(const glm::vec4& c) {
  std::uint8_t mask = 0;
  for (int k = 0; k < 6; ++k)
    if (clip_detail::planeDistance(c, k) < 0.0f) mask |= std::uint8_t(1u << k);
  return mask;
}

// A clipped triangle's count, from the setup outcomes of its fan's pieces in order (those that
// could not be snapped left out): rasterized if any piece is a front face (drawn, or with no
// pixel centre in its box), else as its first piece, else, with none left, outside.
inline void countClipped(const SetupOutcome* outcomes, int n, Counts& counts) {
  for (int i = 0; i < n; ++i)
    if (outcomes[i] == SetupOutcome::Rasterize || outcomes[i] == SetupOutcome::Empty) {
      ++counts.rasterized;
      return;
    }
  if (n > 0) countOutcome(outcomes[0], counts);
  else ++counts.outside;
}

// Each piece of the fan of `poly` (P[i-1], P[i], P0), in order, to piece(a, b, c), leaving out
// those with a corner that cannot be snapped (contract 4.3; such pieces still count as pieces).
template <typename Piece>
inline void forEachSnappablePiece(const ClippedPolygon& poly, Piece&& piece) {
  bool snaps[kMaxClippedVertices];
  for (int i = 0; i < poly.count; ++i) snaps[i] = snappable(poly.pRaster[i]);
  for (int i = 2; i < poly.count; ++i)
    if (snaps[i - 1] && snaps[i] && snaps[0]) piece(poly.pRaster[i - 1], poly.pRaster[i], poly.pRaster[0]);
}

// Clips the triangle when some vertex is outside a plane. A non-finite distance on a plane
// being clipped drops the whole triangle (Outside), as Mesa discards NaN and infinity.
inline ClipOutcome clipTriangle(const glm::vec4 pClip[3], const glm::vec3 pRaster[3], const std::uint8_t masks[3],
                                const RasterFromNdc& viewport, ClippedPolygon& out) {
  std::uint8_t pending = masks[0] | masks[1] | masks[2];
  if (pending == 0) return ClipOutcome::Inside;
  if ((masks[0] & masks[1] & masks[2]) != 0) return ClipOutcome::Outside;
  // The polygon moves between `out` and `spare` once per plane; it starts in the one from which
  // the last plane's walk ends in `out`, so that it is never copied whole (284 bytes).
  ClippedPolygon spare;
  ClippedPolygon* in = std::popcount(unsigned(pending)) % 2 == 0 ? &out : &spare;
  ClippedPolygon* next = in == &out ? &spare : &out;
  in->count = 3;
  for (int i = 0; i < 3; ++i) in->pClip[i] = pClip[i], in->pRaster[i] = pRaster[i];
  while (pending && in->count >= 3) {
    const int plane = std::countr_zero(unsigned(pending));  // the planes in order, 0 to 5
    pending = std::uint8_t(pending & (pending - 1));
    const int n = in->count;
    in->pClip[n] = in->pClip[0];  // the walk ends where it began
    in->pRaster[n] = in->pRaster[0];
    float dpPrev = clip_detail::planeDistance(in->pClip[0], plane);
    if (!std::isfinite(dpPrev)) return ClipOutcome::Outside;
    // Branch-free: each step writes the previous vertex and the crossing and keeps them by
    // moving m or not. Why: whether a vertex is inside, and which end is nearer the plane, is
    // as good as random from triangle to triangle, and a branch on each mispredicted wherever
    // the predictor had not learnt the scene (after another program's frame, or the GUI's).
    // A write that is not kept lands where the next kept one goes, so m bounds every write
    // as it bounds the polygon.
    int m = 0;
    for (int i = 1; i <= n; ++i) {
      const float dp = clip_detail::planeDistance(in->pClip[i], plane);
      if (!std::isfinite(dp)) return ClipOutcome::Outside;
      const bool prevInside = dpPrev >= 0.0f, curInside = !(dp < 0.0f);
      next->pClip[m] = in->pClip[i - 1];
      next->pRaster[m] = in->pRaster[i - 1];
      m += int(prevInside);
      // The crossing, interpolated from the end nearer the plane, so that t stays small:
      // leaving, from cur where -dp < dpPrev; entering, from prev where -dpPrev < dp.
      // (& and | on the comparisons, not && and ?:, which gcc compiles to branches.)
      const bool fromCur = (prevInside & (-dp < dpPrev)) | (!prevInside & !(-dpPrev < dp));
      const int base = i - int(!fromCur), other = i - int(fromCur);
      const std::uint32_t keepCur = -std::uint32_t(fromCur);  // all ones or none: a select of the bits
      const float t = std::bit_cast<float>((std::bit_cast<std::uint32_t>(dp) & keepCur) |
                                           (std::bit_cast<std::uint32_t>(-dpPrev) & ~keepCur)) /
                      (dp - dpPrev);
      clip_detail::interpolate(viewport, t, in->pClip[base], in->pClip[other], next->pClip[m], next->pRaster[m]);
      m += int(prevInside != curInside);
      dpPrev = dp;
    }
    next->count = m;
    std::swap(in, next);
  }
  out.count = in->count;  // a walk left with under 3 vertices may have ended in `spare`
  return ClipOutcome::Clipped;
}

}  // inline namespace ZBUF_KERNEL_ABI

}  // namespace zbuf
