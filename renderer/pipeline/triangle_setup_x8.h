// Stage: pipeline, steps 3 and 5 to 8 of contract section 4 for eight triangles at a time
// (the x86-64-v3 and v4 kernels; in mode clip the triangles inside every plane, and the
// pieces the clipper cuts the others into). In: the vertex stage's arrays (vertex_raster.h)
// for a run of triangles; out, as triangle_setup.h's scalar setupSnapped gives them, each
// triangle counted under its outcome (outside, edge-on, back-facing, rasterized) and the
// ones to draw (or their pieces) handed on in order.
//
// Why: the scalar loop's branches on outside / back-facing / empty follow the scene's
// random order and mispredict; here the eight outcomes are lane masks, and only the
// triangles to draw leave the vector registers. Every lane does the scalar arithmetic: the
// area exactly (int32 differences, products in double, exact below 2^53), the box by the
// same shifts, the depth plane in llvmpipe's float32 order (depthPlane, triangle_setup.h),
// so the setups are the same bits (tests/pipeline/test_kernels.cpp compares the kernels).
#pragma once

#ifdef __AVX2__

#include <cstddef>
#include <cstdint>
#include <cstddef>
#include <cstring>
#include <type_traits>

#include <immintrin.h>

#include "renderer/pipeline/clip_triangle.h"
#include "renderer/pipeline/counts.h"
#include "renderer/pipeline/raster_batch.h"
#include "renderer/pipeline/kernel_abi.h"
#include "renderer/pipeline/prefetch.h"
#include "renderer/pipeline/triangle_setup.h"
#include "renderer/pipeline/vertex_raster.h"

namespace zbuf {

inline namespace ZBUF_KERNEL_ABI {

// Mode clip: the pieces that the clipped triangles of one group of eight fan into
// (clip_triangle.h), appended by the clipper callback in order, the ones that cannot be
// snapped left out; set up eight at a time by the same lanes as whole triangles.
struct FanPieces {
  static constexpr int kCapacity = 8 * (kMaxClippedVertices - 2);
  static_assert(kCapacity % 8 == 0);
  int count = 0;
  alignas(32) float x[3][kCapacity], y[3][kCapacity], z[3][kCapacity];
  alignas(32) std::uint32_t color[kCapacity];

  void add(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    const glm::vec3* corner[3] = {&a, &b, &c};
    for (int k = 0; k < 3; ++k) x[k][count] = corner[k]->x, y[k][count] = corner[k]->y, z[k][count] = corner[k]->z;
    ++count;
  }
  // Zeros in the lanes after the last piece, up to a whole eight, so that no lane reads
  // memory never written.
  void pad() {
    for (int p = count; p % 8 != 0; ++p) {
      for (int k = 0; k < 3; ++k) x[k][p] = y[k][p] = z[k][p] = 0.0f;
      color[p] = 0;
    }
  }
};

namespace setup_x8_detail {

// Why ZBUF_ALWAYS_INLINE on the corner loads, the area signs, boxes, planes and lanes: the
// setup loop is one function of many parts, and where gcc 12's budget left a part out of line
// its vectors went through memory (an out-of-line snappedCorners cost W1's setup a sixth; the
// shared records' loads out of line, W2's a tenth).

inline __m256i loadInts(const std::int32_t* p) { return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)); }

// The k-th vertex's value of each of eight triangles whose vertices are 3 t .. 3 t + 23.
ZBUF_ALWAYS_INLINE inline void corners(const std::int32_t* p, __m256i c[3]) {
  vertex_detail::deinterleave3(loadInts(p), loadInts(p + 8), loadInts(p + 16), c[0], c[1], c[2]);
}
ZBUF_ALWAYS_INLINE inline void corners(const float* p, __m256 c[3]) {
  vertex_detail::deinterleave3(_mm256_loadu_ps(p), _mm256_loadu_ps(p + 8), _mm256_loadu_ps(p + 16), c[0], c[1], c[2]);
}

// Eight triangles' outcodes and snapped corners (corner k of triangle t + l in lane l of
// code[k], X[k], Y[k]), from the soup-order arrays or the shared records.
ZBUF_ALWAYS_INLINE
inline void snappedCorners(const SoupCorners& s, std::size_t t, __m256i code[3], __m256i X[3], __m256i Y[3]) {
  const std::size_t i = 3 * t - s.base;
  const __m128i codes16 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(&s.arrays.outcode[i]));
  const __m128i codes8 = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(&s.arrays.outcode[i + 16]));
  vertex_detail::deinterleave3(_mm256_cvtepu8_epi32(codes16), _mm256_cvtepu8_epi32(_mm_srli_si128(codes16, 8)),
                               _mm256_cvtepu8_epi32(codes8), code[0], code[1], code[2]);
  corners(&s.arrays.X[i], X);
  corners(&s.arrays.Y[i], Y);
}
ZBUF_ALWAYS_INLINE
inline void snappedCorners(const SharedCorners& s, std::size_t t, __m256i code[3], __m256i X[3], __m256i Y[3]) {
  const float* records = reinterpret_cast<const float*>(s.records.snapped.data());
  for (int k = 0; k < 3; ++k) {
    __m256 x, y, c;
    vertex_detail::loadRecords(records, s.corners + 3 * t, k, x, y, c);
    X[k] = _mm256_castps_si256(x), Y[k] = _mm256_castps_si256(y), code[k] = _mm256_castps_si256(c);
  }
}

// Their raster positions, the same way.
ZBUF_ALWAYS_INLINE
inline void rasterCorners(const SoupCorners& s, std::size_t t, __m256 x[3], __m256 y[3], __m256 z[3]) {
  const std::size_t i = 3 * t - s.base;
  corners(&s.arrays.x[i], x);
  corners(&s.arrays.y[i], y);
  corners(&s.arrays.z[i], z);
}
ZBUF_ALWAYS_INLINE
inline void rasterCorners(const SharedCorners& s, std::size_t t, __m256 x[3], __m256 y[3], __m256 z[3]) {
  const float* records = reinterpret_cast<const float*>(s.records.raster.data());
  for (int k = 0; k < 3; ++k) vertex_detail::loadRecords(records, s.corners + 3 * t, k, x[k], y[k], z[k]);
}

// Sign of twice the signed area, exactly: two 4-lane halves in double.
ZBUF_ALWAYS_INLINE inline void areaSigns(__m256i dx1, __m256i dy2, __m256i dy1, __m256i dx2, int& negative, int& zero) {
  negative = 0, zero = 0;
  for (int half = 0; half < 2; ++half) {
    auto part = [&](__m256i v) {
      return _mm256_cvtepi32_pd(half ? _mm256_extracti128_si256(v, 1) : _mm256_castsi256_si128(v));
    };
    const __m256d area = _mm256_sub_pd(_mm256_mul_pd(part(dx1), part(dy2)), _mm256_mul_pd(part(dy1), part(dx2)));
    negative |= _mm256_movemask_pd(_mm256_cmp_pd(area, _mm256_setzero_pd(), _CMP_LT_OQ)) << (4 * half);
    zero |= _mm256_movemask_pd(_mm256_cmp_pd(area, _mm256_setzero_pd(), _CMP_EQ_OQ)) << (4 * half);
  }
}

inline int laneBits(__m256i mask) { return _mm256_movemask_ps(_mm256_castsi256_ps(mask)); }
inline int count(int bits) { return __builtin_popcount(unsigned(bits)); }

// Eight triangles' pixel boxes, clamped to the canvas (maxX, maxY: its last column and row in
// every lane, made once by the caller); emptyBits: the lanes whose box holds no pixel centre.
struct EightBoxes {
  __m256i x0, y0, x1, y1;
  int emptyBits;
};

ZBUF_ALWAYS_INLINE inline EightBoxes pixelBoxes(const __m256i X[3], const __m256i Y[3], __m256i maxX, __m256i maxY) {
  const __m256i zero = _mm256_setzero_si256(), roundUp = _mm256_set1_epi32(kSubpixelOne - 1);
  const __m256i loX = _mm256_min_epi32(_mm256_min_epi32(X[0], X[1]), X[2]);
  const __m256i hiX = _mm256_max_epi32(_mm256_max_epi32(X[0], X[1]), X[2]);
  const __m256i loY = _mm256_min_epi32(_mm256_min_epi32(Y[0], Y[1]), Y[2]);
  const __m256i hiY = _mm256_max_epi32(_mm256_max_epi32(Y[0], Y[1]), Y[2]);
  EightBoxes b;
  b.x0 = _mm256_max_epi32(zero, _mm256_srai_epi32(_mm256_add_epi32(loX, roundUp), kSubpixelBits));
  b.y0 = _mm256_max_epi32(zero, _mm256_srai_epi32(_mm256_add_epi32(loY, roundUp), kSubpixelBits));
  b.x1 = _mm256_min_epi32(maxX, _mm256_srai_epi32(hiX, kSubpixelBits));
  b.y1 = _mm256_min_epi32(maxY, _mm256_srai_epi32(hiY, kSubpixelBits));
  b.emptyBits = laneBits(_mm256_or_si256(_mm256_cmpgt_epi32(b.x0, b.x1), _mm256_cmpgt_epi32(b.y0, b.y1)));
  return b;
}

// Eight triangles' depth planes, in depthPlane's order of float32 operations.
struct EightPlanes {
  __m256 a0, dzdx, dzdy;
};

ZBUF_ALWAYS_INLINE inline EightPlanes depthPlanes(const __m256 x[3], const __m256 y[3], const __m256 z[3]) {
  const __m256 half = _mm256_set1_ps(0.5f);
  const __m256 x0c = _mm256_sub_ps(x[0], half), y0c = _mm256_sub_ps(y[0], half);
  const __m256 dx01 = _mm256_sub_ps(x[0], x[1]), dy01 = _mm256_sub_ps(y[0], y[1]);
  const __m256 dx20 = _mm256_sub_ps(x[2], x[0]), dy20 = _mm256_sub_ps(y[2], y[0]);
  const __m256 ooa =
      _mm256_div_ps(_mm256_set1_ps(1.0f), _mm256_sub_ps(_mm256_mul_ps(dx01, dy20), _mm256_mul_ps(dx20, dy01)));
  const __m256 dx01o = _mm256_mul_ps(dx01, ooa), dy01o = _mm256_mul_ps(dy01, ooa);
  const __m256 dx20o = _mm256_mul_ps(dx20, ooa), dy20o = _mm256_mul_ps(dy20, ooa);
  const __m256 dz01 = _mm256_sub_ps(z[0], z[1]), dz20 = _mm256_sub_ps(z[2], z[0]);
  EightPlanes p;
  p.dzdx = _mm256_sub_ps(_mm256_mul_ps(dz01, dy20o), _mm256_mul_ps(dz20, dy01o));
  p.dzdy = _mm256_sub_ps(_mm256_mul_ps(dz20, dx01o), _mm256_mul_ps(dz01, dx20o));
  p.a0 = _mm256_sub_ps(z[0], _mm256_add_ps(_mm256_mul_ps(p.dzdx, x0c), _mm256_mul_ps(p.dzdy, y0c)));
  return p;
}

// Eight triangles' snapped corners, pixel boxes and depth planes, out of the registers, and a
// lane's full setup (triangle_setup.h) from them.
struct LaneSetups {
  alignas(32) std::int32_t X[3][8], Y[3][8], box[4][8];
  alignas(32) float plane[3][8];

  void store(const __m256i Xv[3], const __m256i Yv[3], const EightBoxes& b, const EightPlanes& p) {
    for (int k = 0; k < 3; ++k) {
      _mm256_store_si256(reinterpret_cast<__m256i*>(X[k]), Xv[k]);
      _mm256_store_si256(reinterpret_cast<__m256i*>(Y[k]), Yv[k]);
    }
    _mm256_store_si256(reinterpret_cast<__m256i*>(box[0]), b.x0);
    _mm256_store_si256(reinterpret_cast<__m256i*>(box[1]), b.y0);
    _mm256_store_si256(reinterpret_cast<__m256i*>(box[2]), b.x1);
    _mm256_store_si256(reinterpret_cast<__m256i*>(box[3]), b.y1);
    _mm256_store_ps(plane[0], p.a0);
    _mm256_store_ps(plane[1], p.dzdx);
    _mm256_store_ps(plane[2], p.dzdy);
  }
  void setupOf(int lane, TriangleSetup& setup) const {
    const std::int64_t Xs[3] = {X[0][lane], X[1][lane], X[2][lane]};
    const std::int64_t Ys[3] = {Y[0][lane], Y[1][lane], Y[2][lane]};
    edgeFunctions(Xs, Ys, setup.edge);
    setup.minX = box[0][lane], setup.minY = box[1][lane], setup.maxX = box[2][lane], setup.maxY = box[3][lane];
    setup.depth = {plane[0][lane], plane[1][lane], plane[2][lane]};
  }
};

// Eight set-up lanes as raster_batch.h's records, record field f of lane l in field[f][l]:
// edge k runs from vertex k to vertex k + 1 (edgeFunctions' order), taken at the centre of
// the box's top-left pixel in int32. A small box keeps every product far inside int32; a
// large box's lanes may wrap, and those triangles are drawn whole from LaneSetups instead.
struct LaneRecords {
  alignas(32) std::int32_t field[16][8];
  int smallBits;

  ZBUF_ALWAYS_INLINE void fill(const __m256i X[3], const __m256i Y[3], const EightBoxes& box, const EightPlanes& plane,
                               __m256i colors) {
    const __m256i zero = _mm256_setzero_si256(), ones = _mm256_set1_epi32(-1);
    const __m256i cornerX = _mm256_slli_epi32(box.x0, kSubpixelBits);
    const __m256i cornerY = _mm256_slli_epi32(box.y0, kSubpixelBits);
    const __m256i extentX = _mm256_sub_epi32(box.x1, box.x0), extentY = _mm256_sub_epi32(box.y1, box.y0);
    const __m256i limit = _mm256_set1_epi32(kSmallBox);
    smallBits = laneBits(_mm256_and_si256(_mm256_cmpgt_epi32(limit, extentX), _mm256_cmpgt_epi32(limit, extentY)));
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 1) % 3;
      const __m256i a = _mm256_sub_epi32(Y[j], Y[k]), b = _mm256_sub_epi32(X[k], X[j]);
      // The fill rule (edgeFunctions): an edge the triangle does not own loses its zero.
      const __m256i owned = _mm256_or_si256(_mm256_cmpgt_epi32(a, zero),
                                            _mm256_and_si256(_mm256_cmpeq_epi32(a, zero), _mm256_cmpgt_epi32(zero, b)));
      const __m256i f = _mm256_add_epi32(_mm256_mullo_epi32(a, _mm256_sub_epi32(cornerX, X[k])),
                                         _mm256_mullo_epi32(b, _mm256_sub_epi32(cornerY, Y[k])));
      _mm256_store_si256(reinterpret_cast<__m256i*>(field[k]), _mm256_add_epi32(f, _mm256_andnot_si256(owned, ones)));
      _mm256_store_si256(reinterpret_cast<__m256i*>(field[3 + k]), _mm256_slli_epi32(a, kSubpixelBits));
      _mm256_store_si256(reinterpret_cast<__m256i*>(field[6 + k]), _mm256_slli_epi32(b, kSubpixelBits));
    }
    _mm256_store_ps(reinterpret_cast<float*>(field[9]), plane.a0);
    _mm256_store_ps(reinterpret_cast<float*>(field[10]), plane.dzdx);
    _mm256_store_ps(reinterpret_cast<float*>(field[11]), plane.dzdy);
    _mm256_store_si256(reinterpret_cast<__m256i*>(field[12]), box.x0);
    _mm256_store_si256(reinterpret_cast<__m256i*>(field[13]), box.y0);
    const __m256i extent = _mm256_or_si256(extentX, _mm256_slli_epi32(extentY, 16));
    _mm256_store_si256(reinterpret_cast<__m256i*>(field[14]),
                       _mm256_or_si256(extent, _mm256_and_si256(depthInRange(box, plane), _mm256_set1_epi32(kDepthInRange))));
    _mm256_store_si256(reinterpret_cast<__m256i*>(field[15]), colors);
  }

  // depthStaysInRange (raster_batch.h) in eight lanes, the same operations; all ones where true.
  // Only a lane whose box is small and not empty reads it.
  ZBUF_ALWAYS_INLINE static __m256i depthInRange(const EightBoxes& box, const EightPlanes& p) {
    const __m256 x0 = _mm256_cvtepi32_ps(box.x0), x1 = _mm256_cvtepi32_ps(box.x1);
    const __m256 y0 = _mm256_cvtepi32_ps(box.y0), y1 = _mm256_cvtepi32_ps(box.y1);
    const __m256 t0 = _mm256_fmadd_ps(p.dzdx, x0, p.a0), t1 = _mm256_fmadd_ps(p.dzdx, x1, p.a0);
    const __m256 z00 = _mm256_fmadd_ps(p.dzdy, y0, t0), z10 = _mm256_fmadd_ps(p.dzdy, y0, t1);
    const __m256 z01 = _mm256_fmadd_ps(p.dzdy, y1, t0), z11 = _mm256_fmadd_ps(p.dzdy, y1, t1);
    // minps and maxps may drop a NaN; then the margin is NaN or infinite too, and false.
    const __m256 lo = _mm256_min_ps(_mm256_min_ps(z00, z10), _mm256_min_ps(z01, z11));
    const __m256 hi = _mm256_max_ps(_mm256_max_ps(z00, z10), _mm256_max_ps(z01, z11));
    const __m256 sign = _mm256_set1_ps(-0.0f);
    const __m256 margin = _mm256_mul_ps(
        _mm256_set1_ps(0x1p-20f),
        _mm256_fmadd_ps(_mm256_andnot_ps(sign, p.dzdy), y1, _mm256_fmadd_ps(_mm256_andnot_ps(sign, p.dzdx), x1, _mm256_andnot_ps(sign, p.a0))));
    const __m256 inRange = _mm256_and_ps(_mm256_cmp_ps(lo, margin, _CMP_GT_OQ),
                                         _mm256_cmp_ps(_mm256_add_ps(hi, margin), _mm256_set1_ps(1.0f), _CMP_LT_OQ));
    return _mm256_castps_si256(inRange);
  }
};

// Eight set-up lanes, for `draw`: a BatchSink takes the records (and the large lanes'
// setups), any other the setups.
template <bool kRecords>
struct DrawLanes {
  LaneSetups setups;
  LaneRecords records;

  // Before drawLane, for the lanes in drawBits; `colors` is read by a BatchSink only.
  ZBUF_ALWAYS_INLINE void fill(const __m256i X[3], const __m256i Y[3], const EightBoxes& box, const EightPlanes& plane,
                               int drawBits, const std::uint32_t* colors) {
    if constexpr (kRecords) {
      records.fill(X, Y, box, plane, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(colors)));
      if ((drawBits & ~records.smallBits) == 0) return;
    }
    setups.store(X, Y, box, plane);
  }

  // Lane `lane`, scene triangle t, to `draw`.
  template <typename Draw>
  ZBUF_ALWAYS_INLINE void drawLane(Draw& draw, int lane, std::size_t t) const {
    if constexpr (kRecords) {
      const BatchSink& sink = draw;
      if (records.smallBits & (1 << lane)) {
        alignas(64) std::int32_t record[16];
        for (int f = 0; f < 16; ++f) record[f] = records.field[f][lane];
        const int minY = record[13], maxY = minY + int(std::uint32_t(record[14]) >> 16);
        sink.toBatches(minY, maxY, [&](RasterBatch& batch) ZBUF_ALWAYS_INLINE {
          RasterTriangle* at = &batch.triangles.append();
          std::memcpy(at, record, sizeof record);
          prefetchForWrite(reinterpret_cast<std::uintptr_t>(at) + 4 * sizeof record);
        });
        return;
      }
      TriangleSetup setup;
      setups.setupOf(lane, setup);
      const std::uint32_t color = std::uint32_t(records.field[15][lane]);
      sink.toBatches(setup.minY, setup.maxY, [&](RasterBatch& batch) { batch.addLarge(setup, color); });
    } else {
      TriangleSetup setup;
      setups.setupOf(lane, setup);
      draw(setup, t);
    }
  }
};

// Eight pieces' setups and outcomes (lanes beyond the last piece in none).
template <bool kRecords>
struct PieceSetups {
  DrawLanes<kRecords> lanes;
  int frontBits = 0, drawBits = 0, flatBits = 0;

  SetupOutcome outcome(int lane) const {
    if (frontBits & (1 << lane)) return drawBits & (1 << lane) ? SetupOutcome::Rasterize : SetupOutcome::Empty;
    return flatBits & (1 << lane) ? SetupOutcome::Degenerate2d : SetupOutcome::Backfacing;
  }
};

// Pieces 8 g .. 8 g + 7 (those there are) snapped (snapToSubpixel), culled, boxed and given
// their planes as whole triangles are.
template <bool kRecords>
inline void setUpPieces(const FanPieces& pieces, int g, __m256i maxX, __m256i maxY, PieceSetups<kRecords>& out) {
  const int first = 8 * g, valid = (1 << std::min(8, pieces.count - first)) - 1;
  __m256 x[3], y[3], z[3];
  __m256i X[3], Y[3];
  for (int k = 0; k < 3; ++k) {
    x[k] = _mm256_load_ps(&pieces.x[k][first]), y[k] = _mm256_load_ps(&pieces.y[k][first]);
    z[k] = _mm256_load_ps(&pieces.z[k][first]);
    X[k] = vertex_detail::snapToSubpixel8(x[k]), Y[k] = vertex_detail::snapToSubpixel8(y[k]);
  }
  int negative = 0, flat = 0;
  areaSigns(_mm256_sub_epi32(X[1], X[0]), _mm256_sub_epi32(Y[2], Y[0]), _mm256_sub_epi32(Y[1], Y[0]),
            _mm256_sub_epi32(X[2], X[0]), negative, flat);
  out.frontBits = valid & negative;
  out.flatBits = valid & flat;
  out.drawBits = 0;
  if (out.frontBits == 0) return;
  const EightBoxes box = pixelBoxes(X, Y, maxX, maxY);
  out.drawBits = out.frontBits & ~box.emptyBits;
  if (out.drawBits == 0) return;
  out.lanes.fill(X, Y, box, depthPlanes(x, y, z), out.drawBits, &pieces.color[first]);
}

}  // namespace setup_x8_detail

// Triangles first, first + 8, ... while eight remain before `last`; their corners' values
// from `corners` (SoupCorners or SharedCorners, vertex_raster.h); discard (one byte per scene
// triangle, 1 = outside in some pass) may be null. Calls draw(setup, t) in triangle order.
// Returns the first triangle not done.
//
// Mode clip passes `clip`, and corners whose codes are clipVertices' (vertex_raster.h): a
// triangle outside one plane with all three corners is outside; one inside every plane is set
// up here, unless a corner is kClipUnsnappable (outside); one with a corner outside some plane
// goes to clip(t, pieces), which appends the pieces of its fan that can be snapped to `pieces`
// and counts the triangle as clipped, and as outside if it appended none. Its pieces are then
// set up here, eight at a time, drawn in its place in the order, and the triangle counted by
// their outcomes (countClipped).
template <typename Corners, typename Draw, typename Clip = std::nullptr_t>
std::size_t setupEightAtATime(const Corners& corners, const std::uint8_t* discard, std::size_t first, std::size_t last,
                              int width, int height, Counts& counts, Draw&& draw, Clip clip = nullptr) {
  constexpr bool kClips = !std::is_same_v<Clip, std::nullptr_t>;
  using namespace setup_x8_detail;
  // A BatchSink takes raster_batch.h's records from the lanes, any other `draw` setups.
  constexpr bool kRecords = std::is_same_v<std::remove_cvref_t<Draw>, BatchSink>;
  using Lanes = DrawLanes<kRecords>;
  const std::uint32_t* colors = nullptr;
  if constexpr (kRecords) colors = static_cast<const BatchSink&>(draw).colors;
  const __m256i zero = _mm256_setzero_si256();
  const __m256i maxX = _mm256_set1_epi32(width - 1), maxY = _mm256_set1_epi32(height - 1);
  // Mode clip's pieces of one group, and where each lane's are: [begin[lane], end[lane]).
  struct Pieces {
    FanPieces fan;
    PieceSetups<kRecords> setups[FanPieces::kCapacity / 8];
    int begin[8], end[8];
  };
  std::conditional_t<kClips, Pieces, char> pieces;
  Lanes lanes;
  std::size_t t = first;
  for (; t + 8 <= last; t += 8) {
    // Frustum rule: the three outcodes of each triangle.
    __m256i code[3], X[3], Y[3];
    snappedCorners(corners, t, code, X, Y);
    __m256i outside = _mm256_or_si256(_mm256_or_si256(code[0], code[1]), code[2]);
    if (discard)
      outside = _mm256_or_si256(outside, _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(discard + t))));
    int outBits = 0xff & ~laneBits(_mm256_cmpeq_epi32(outside, zero)), clipBits = 0;
    if constexpr (kClips) {
      const __m256i planes = _mm256_set1_epi32(kClipPlaneBits);
      const __m256i allOut = _mm256_and_si256(_mm256_and_si256(_mm256_and_si256(code[0], code[1]), code[2]), planes);
      clipBits = 0xff & ~laneBits(_mm256_cmpeq_epi32(_mm256_and_si256(outside, planes), zero)) &
                 laneBits(_mm256_cmpeq_epi32(allOut, zero));
      outBits &= ~clipBits;
    }
    // Cull: twice the signed area from the snapped positions (negative: a front face).
    int negative = 0, flat = 0;
    areaSigns(_mm256_sub_epi32(X[1], X[0]), _mm256_sub_epi32(Y[2], Y[0]), _mm256_sub_epi32(Y[1], Y[0]),
              _mm256_sub_epi32(X[2], X[0]), negative, flat);
    const int inBits = 0xff & ~outBits & ~clipBits;
    const int frontBits = inBits & negative;
    counts.outside += unsigned(count(outBits));
    counts.degenerate2d += unsigned(count(inBits & flat));
    counts.backfacing += unsigned(count(inBits & ~negative & ~flat));
    counts.rasterized += unsigned(count(frontBits));  // an empty box counts as rasterized (countOutcome)
    if constexpr (kClips) {
      if (clipBits) {
        // The clipped lanes' pieces, set up before any lane is drawn, so that they go in order.
        pieces.fan.count = 0;
        for (int bits = clipBits; bits != 0; bits &= bits - 1) {
          const int lane = __builtin_ctz(unsigned(bits));
          const int begin = pieces.begin[lane] = pieces.fan.count;
          clip(t + std::size_t(lane), pieces.fan);
          pieces.end[lane] = pieces.fan.count;
          if constexpr (kRecords)
            for (int p = begin; p < pieces.fan.count; ++p) pieces.fan.color[p] = colors[t + std::size_t(lane)];
        }
        pieces.fan.pad();
        for (int g = 0; 8 * g < pieces.fan.count; ++g) setUpPieces(pieces.fan, g, maxX, maxY, pieces.setups[g]);
        for (int bits = clipBits; bits != 0; bits &= bits - 1) {
          const int lane = __builtin_ctz(unsigned(bits));
          SetupOutcome outcomes[FanPieces::kCapacity];
          const int n = pieces.end[lane] - pieces.begin[lane];
          for (int i = 0; i < n; ++i) {
            const int p = pieces.begin[lane] + i;
            outcomes[i] = pieces.setups[p / 8].outcome(p % 8);
          }
          if (n > 0) countClipped(outcomes, n, counts);  // with none, clip() counted it outside
        }
      }
    }
    if ((frontBits | clipBits) == 0) continue;
    const EightBoxes box = pixelBoxes(X, Y, maxX, maxY);
    const int drawBits = frontBits & ~box.emptyBits;
    if (drawBits) {
      __m256 x[3], y[3], z[3];
      rasterCorners(corners, t, x, y, z);
      lanes.fill(X, Y, box, depthPlanes(x, y, z), drawBits, kRecords ? colors + t : nullptr);
    }
    for (int bits = drawBits | clipBits; bits != 0; bits &= bits - 1) {
      const int lane = __builtin_ctz(unsigned(bits));
      if constexpr (kClips) {
        if (clipBits & (1 << lane)) {
          for (int p = pieces.begin[lane]; p < pieces.end[lane]; ++p) {
            const PieceSetups<kRecords>& s = pieces.setups[p / 8];
            if (s.drawBits & (1 << (p % 8))) s.lanes.drawLane(draw, p % 8, t + std::size_t(lane));
          }
          continue;
        }
      }
      lanes.drawLane(draw, lane, t + std::size_t(lane));
    }
  }
  return t;
}

}  // inline namespace ZBUF_KERNEL_ABI

}  // namespace zbuf

#endif
