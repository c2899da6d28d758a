// Stage: pipeline, steps 3 and 5 to 8 of contract section 4 for eight triangles at a time
// (the x86-64-v3 and v4 kernels; in mode clip the triangles inside every plane, the others
// handed back to the clipper in their place). In: the vertex stage's arrays (vertex_raster.h) for a
// run of triangles; out, as triangle_setup.h's scalar setupSnapped gives them, each
// triangle counted under its outcome (outside, edge-on, back-facing, rasterized) and the
// ones to draw handed on in order.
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

#include <cpuid.h>
#include <immintrin.h>

#include "renderer/pipeline/counts.h"
#include "renderer/pipeline/raster_batch.h"
#include "renderer/pipeline/kernel_abi.h"
#include "renderer/pipeline/triangle_setup.h"
#include "renderer/pipeline/vertex_raster.h"

namespace zbuf {

inline namespace ZBUF_KERNEL_ABI {

namespace setup_x8_detail {

inline __m256i loadInts(const std::int32_t* p) { return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)); }

// The k-th vertex's value of each of eight triangles whose vertices are 3 t .. 3 t + 23.
inline void corners(const std::int32_t* p, __m256i c[3]) {
  vertex_detail::deinterleave3(loadInts(p), loadInts(p + 8), loadInts(p + 16), c[0], c[1], c[2]);
}
inline void corners(const float* p, __m256 c[3]) {
  vertex_detail::deinterleave3(_mm256_loadu_ps(p), _mm256_loadu_ps(p + 8), _mm256_loadu_ps(p + 16), c[0], c[1], c[2]);
}

// Eight triangles' outcodes and snapped corners (corner k of triangle t + l in lane l of
// code[k], X[k], Y[k]), from the soup-order arrays or the shared records.
inline void snappedCorners(const SoupCorners& s, std::size_t t, __m256i code[3], __m256i X[3], __m256i Y[3]) {
  const std::size_t i = 3 * t - s.base;
  const __m128i codes16 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(&s.arrays.outcode[i]));
  const __m128i codes8 = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(&s.arrays.outcode[i + 16]));
  vertex_detail::deinterleave3(_mm256_cvtepu8_epi32(codes16), _mm256_cvtepu8_epi32(_mm_srli_si128(codes16, 8)),
                               _mm256_cvtepu8_epi32(codes8), code[0], code[1], code[2]);
  corners(&s.arrays.X[i], X);
  corners(&s.arrays.Y[i], Y);
}
inline void snappedCorners(const SharedCorners& s, std::size_t t, __m256i code[3], __m256i X[3], __m256i Y[3]) {
  const float* records = reinterpret_cast<const float*>(s.records.snapped.data());
  for (int k = 0; k < 3; ++k) {
    __m256 x, y, c;
    vertex_detail::loadRecords(records, s.corners + 3 * t, k, x, y, c);
    X[k] = _mm256_castps_si256(x), Y[k] = _mm256_castps_si256(y), code[k] = _mm256_castps_si256(c);
  }
}

// Their raster positions, the same way.
inline void rasterCorners(const SoupCorners& s, std::size_t t, __m256 x[3], __m256 y[3], __m256 z[3]) {
  const std::size_t i = 3 * t - s.base;
  corners(&s.arrays.x[i], x);
  corners(&s.arrays.y[i], y);
  corners(&s.arrays.z[i], z);
}
inline void rasterCorners(const SharedCorners& s, std::size_t t, __m256 x[3], __m256 y[3], __m256 z[3]) {
  const float* records = reinterpret_cast<const float*>(s.records.raster.data());
  for (int k = 0; k < 3; ++k) vertex_detail::loadRecords(records, s.corners + 3 * t, k, x[k], y[k], z[k]);
}

// Sign of twice the signed area, exactly: two 4-lane halves in double.
inline void areaSigns(__m256i dx1, __m256i dy2, __m256i dy1, __m256i dx2, int& negative, int& zero) {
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

// Whether the CPU has PREFETCHW (CPUID 0x80000001, ECX bit 8: every AMD CPU of this kernel's
// level, Intel's from Broadwell on). x86-64-v3 does not promise it, and without it gcc makes
// __builtin_prefetch(p, 1) a read prefetch.
inline const bool kHasPrefetchW = [] {
  unsigned a = 0, b = 0, c = 0, d = 0;
  return __get_cpuid(0x80000001u, &a, &b, &c, &d) != 0 && (c & bit_PRFCHW) != 0;
}();

// The line at `address`, fetched for writing. Why not a read prefetch: a bin's line was last
// read by the thread that drew its stripe, often on the other core; fetched for reading it
// came shared, and the store then asked that core for it a second time (measured on two
// threads: docs/performance-history.md). The address is an integer: four records ahead may lie past the bin's end (a prefetch never
// faults), and no pointer is formed there.
inline void prefetchForWrite(std::uintptr_t address) {
  if (kHasPrefetchW) asm volatile("prefetchw (%0)" : : "r"(address));
  else __builtin_prefetch(reinterpret_cast<const void*>(address), 1);
}

// A triangle that needs clipping, handed back in its place in the order (mode clip); none
// in mode discard, whose `clip` is nullptr.
template <typename Clip>
inline void clipLane(Clip& clip, std::size_t t) {
  if constexpr (!std::is_same_v<Clip, std::nullptr_t>) clip(t);
}

inline int laneBits(__m256i mask) { return _mm256_movemask_ps(_mm256_castsi256_ps(mask)); }
inline int count(int bits) { return __builtin_popcount(unsigned(bits)); }

// Eight triangles' snapped corners, pixel boxes and depth planes, out of the registers, and a
// lane's full setup (triangle_setup.h) from them.
struct LaneSetups {
  alignas(32) std::int32_t X[3][8], Y[3][8], box[4][8];
  alignas(32) float plane[3][8];

  void store(const __m256i Xv[3], const __m256i Yv[3], __m256i bx0, __m256i by0, __m256i bx1, __m256i by1, __m256 a0,
             __m256 dzdx, __m256 dzdy) {
    for (int k = 0; k < 3; ++k) {
      _mm256_store_si256(reinterpret_cast<__m256i*>(X[k]), Xv[k]);
      _mm256_store_si256(reinterpret_cast<__m256i*>(Y[k]), Yv[k]);
    }
    _mm256_store_si256(reinterpret_cast<__m256i*>(box[0]), bx0);
    _mm256_store_si256(reinterpret_cast<__m256i*>(box[1]), by0);
    _mm256_store_si256(reinterpret_cast<__m256i*>(box[2]), bx1);
    _mm256_store_si256(reinterpret_cast<__m256i*>(box[3]), by1);
    _mm256_store_ps(plane[0], a0);
    _mm256_store_ps(plane[1], dzdx);
    _mm256_store_ps(plane[2], dzdy);
  }
  void setupOf(int lane, TriangleSetup& setup) const {
    const std::int64_t Xs[3] = {X[0][lane], X[1][lane], X[2][lane]};
    const std::int64_t Ys[3] = {Y[0][lane], Y[1][lane], Y[2][lane]};
    edgeFunctions(Xs, Ys, setup.edge);
    setup.minX = box[0][lane], setup.minY = box[1][lane], setup.maxX = box[2][lane], setup.maxY = box[3][lane];
    setup.depth = {plane[0][lane], plane[1][lane], plane[2][lane]};
  }
};

// The records of raster_batch.h for the lanes in drawBits, in lane order, straight from the
// lanes: edge k runs from vertex k to vertex k + 1 (edgeFunctions' order), taken at the
// centre of the box's top-left pixel in int32. A small box keeps every product far inside
// int32; a large box's lanes may wrap, and those triangles are set up whole instead.
template <typename Clip>
inline void emitToBatch(const __m256i X[3], const __m256i Y[3], __m256i bx0, __m256i by0, __m256i bx1, __m256i by1,
                        __m256 a0, __m256 dzdx, __m256 dzdy, int drawBits, int clipBits, std::size_t t,
                        const BatchSink& sink, Clip& clip) {
  const __m256i zero = _mm256_setzero_si256(), ones = _mm256_set1_epi32(-1);
  const __m256i cornerX = _mm256_slli_epi32(bx0, kSubpixelBits), cornerY = _mm256_slli_epi32(by0, kSubpixelBits);
  const __m256i extentX = _mm256_sub_epi32(bx1, bx0), extentY = _mm256_sub_epi32(by1, by0);
  const __m256i limit = _mm256_set1_epi32(kSmallBox);
  const int smallBits = laneBits(_mm256_and_si256(_mm256_cmpgt_epi32(limit, extentX), _mm256_cmpgt_epi32(limit, extentY)));
  alignas(32) std::int32_t field[16][8];
  for (int k = 0; k < 3; ++k) {
    const int j = (k + 1) % 3;
    const __m256i a = _mm256_sub_epi32(Y[j], Y[k]), b = _mm256_sub_epi32(X[k], X[j]);
    // The fill rule (edgeFunctions): an edge the triangle does not own loses its zero.
    const __m256i owned =
        _mm256_or_si256(_mm256_cmpgt_epi32(a, zero), _mm256_and_si256(_mm256_cmpeq_epi32(a, zero), _mm256_cmpgt_epi32(zero, b)));
    const __m256i f = _mm256_add_epi32(_mm256_mullo_epi32(a, _mm256_sub_epi32(cornerX, X[k])),
                                       _mm256_mullo_epi32(b, _mm256_sub_epi32(cornerY, Y[k])));
    _mm256_store_si256(reinterpret_cast<__m256i*>(field[k]), _mm256_add_epi32(f, _mm256_andnot_si256(owned, ones)));
    _mm256_store_si256(reinterpret_cast<__m256i*>(field[3 + k]), _mm256_slli_epi32(a, kSubpixelBits));
    _mm256_store_si256(reinterpret_cast<__m256i*>(field[6 + k]), _mm256_slli_epi32(b, kSubpixelBits));
  }
  _mm256_store_ps(reinterpret_cast<float*>(field[9]), a0);
  _mm256_store_ps(reinterpret_cast<float*>(field[10]), dzdx);
  _mm256_store_ps(reinterpret_cast<float*>(field[11]), dzdy);
  _mm256_store_si256(reinterpret_cast<__m256i*>(field[12]), bx0);
  _mm256_store_si256(reinterpret_cast<__m256i*>(field[13]), by0);
  _mm256_store_si256(reinterpret_cast<__m256i*>(field[14]), _mm256_or_si256(extentX, _mm256_slli_epi32(extentY, 16)));
  _mm256_store_si256(reinterpret_cast<__m256i*>(field[15]),
                     _mm256_loadu_si256(reinterpret_cast<const __m256i*>(sink.colors + t)));
  LaneSetups large;  // spilled at the first large lane
  bool spilled = false;
  for (int bits = drawBits | clipBits; bits != 0; bits &= bits - 1) {
    const int lane = __builtin_ctz(unsigned(bits));
    if (clipBits & (1 << lane)) {
      clipLane(clip, t + std::size_t(lane));
    } else if (smallBits & (1 << lane)) {
      alignas(64) std::int32_t record[16];
      for (int f = 0; f < 16; ++f) record[f] = field[f][lane];
      const int minY = record[13], maxY = minY + int(std::uint32_t(record[14]) >> 16);
      sink.toBatches(minY, maxY, [&](RasterBatch& batch) ZBUF_ALWAYS_INLINE {
        RasterTriangle* at = &batch.triangles.emplace_back();
        std::memcpy(at, record, sizeof record);
        prefetchForWrite(reinterpret_cast<std::uintptr_t>(at) + 4 * sizeof record);
      });
    } else {
      if (!spilled) {
        large.store(X, Y, bx0, by0, bx1, by1, a0, dzdx, dzdy);
        spilled = true;
      }
      TriangleSetup setup;
      large.setupOf(lane, setup);
      sink.toBatches(setup.minY, setup.maxY,
                     [&](RasterBatch& batch) { batch.addLarge(setup, std::uint32_t(field[15][lane])); });
    }
  }
}

}  // namespace setup_x8_detail

// Triangles first, first + 8, ... while eight remain before `last`; their corners' values
// from `corners` (SoupCorners or SharedCorners, vertex_raster.h); discard (one byte per scene
// triangle, 1 = outside in some pass) may be null. Calls draw(setup, t) in triangle order.
// Returns the first triangle not done.
//
// Mode clip passes `clip`, and corners whose codes are clipVertices' (vertex_raster.h): a
// triangle outside one plane with all three corners is outside; one with a corner outside
// some plane is handed to clip(t), in its place in the order, uncounted (the clipper counts
// it); one inside every plane is set up here, unless a corner is kClipUnsnappable (outside).
template <typename Corners, typename Draw, typename Clip = std::nullptr_t>
std::size_t setupEightAtATime(const Corners& corners, const std::uint8_t* discard, std::size_t first, std::size_t last,
                              int width, int height, Counts& counts, Draw&& draw, Clip clip = nullptr) {
  constexpr bool kClips = !std::is_same_v<Clip, std::nullptr_t>;
  using namespace setup_x8_detail;
  const __m256i zero = _mm256_setzero_si256();
  const __m256i maxX = _mm256_set1_epi32(width - 1), maxY = _mm256_set1_epi32(height - 1);
  const __m256i roundUp = _mm256_set1_epi32(kSubpixelOne - 1);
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
      const __m256i planes = _mm256_set1_epi32(0x3f);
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
    counts.rasterized += unsigned(count(frontBits));  // an empty box counts as rasterized, as in count()
    if ((frontBits | clipBits) == 0) continue;
    // The pixel box, clamped to the canvas; an empty one draws nothing.
    const __m256i loX = _mm256_min_epi32(_mm256_min_epi32(X[0], X[1]), X[2]);
    const __m256i hiX = _mm256_max_epi32(_mm256_max_epi32(X[0], X[1]), X[2]);
    const __m256i loY = _mm256_min_epi32(_mm256_min_epi32(Y[0], Y[1]), Y[2]);
    const __m256i hiY = _mm256_max_epi32(_mm256_max_epi32(Y[0], Y[1]), Y[2]);
    const __m256i bx0 = _mm256_max_epi32(zero, _mm256_srai_epi32(_mm256_add_epi32(loX, roundUp), kSubpixelBits));
    const __m256i by0 = _mm256_max_epi32(zero, _mm256_srai_epi32(_mm256_add_epi32(loY, roundUp), kSubpixelBits));
    const __m256i bx1 = _mm256_min_epi32(maxX, _mm256_srai_epi32(hiX, kSubpixelBits));
    const __m256i by1 = _mm256_min_epi32(maxY, _mm256_srai_epi32(hiY, kSubpixelBits));
    const int emptyBits = laneBits(_mm256_or_si256(_mm256_cmpgt_epi32(bx0, bx1), _mm256_cmpgt_epi32(by0, by1)));
    const int drawBits = frontBits & ~emptyBits;
    if ((drawBits | clipBits) == 0) continue;
    // The depth plane, in depthPlane's order of float32 operations.
    __m256 x[3], y[3], z[3];
    rasterCorners(corners, t, x, y, z);
    const __m256 half = _mm256_set1_ps(0.5f);
    const __m256 x0c = _mm256_sub_ps(x[0], half), y0c = _mm256_sub_ps(y[0], half);
    const __m256 dx01 = _mm256_sub_ps(x[0], x[1]), dy01 = _mm256_sub_ps(y[0], y[1]);
    const __m256 dx20 = _mm256_sub_ps(x[2], x[0]), dy20 = _mm256_sub_ps(y[2], y[0]);
    const __m256 ooa =
        _mm256_div_ps(_mm256_set1_ps(1.0f), _mm256_sub_ps(_mm256_mul_ps(dx01, dy20), _mm256_mul_ps(dx20, dy01)));
    const __m256 dx01o = _mm256_mul_ps(dx01, ooa), dy01o = _mm256_mul_ps(dy01, ooa);
    const __m256 dx20o = _mm256_mul_ps(dx20, ooa), dy20o = _mm256_mul_ps(dy20, ooa);
    const __m256 dz01 = _mm256_sub_ps(z[0], z[1]), dz20 = _mm256_sub_ps(z[2], z[0]);
    const __m256 dzdx = _mm256_sub_ps(_mm256_mul_ps(dz01, dy20o), _mm256_mul_ps(dz20, dy01o));
    const __m256 dzdy = _mm256_sub_ps(_mm256_mul_ps(dz20, dx01o), _mm256_mul_ps(dz01, dx20o));
    const __m256 a0 = _mm256_sub_ps(z[0], _mm256_add_ps(_mm256_mul_ps(dzdx, x0c), _mm256_mul_ps(dzdy, y0c)));
    if constexpr (std::is_same_v<std::remove_cvref_t<Draw>, BatchSink>) {
      emitToBatch(X, Y, bx0, by0, bx1, by1, a0, dzdx, dzdy, drawBits, clipBits, t, draw, clip);
      continue;
    }
    LaneSetups lanes;
    lanes.store(X, Y, bx0, by0, bx1, by1, a0, dzdx, dzdy);
    TriangleSetup setup;
    for (int bits = drawBits | clipBits; bits != 0; bits &= bits - 1) {
      const int lane = __builtin_ctz(unsigned(bits));
      if (clipBits & (1 << lane)) {
        clipLane(clip, t + std::size_t(lane));
        continue;
      }
      lanes.setupOf(lane, setup);
      draw(setup, t + std::size_t(lane));
    }
  }
  return t;
}

}  // inline namespace ZBUF_KERNEL_ABI

}  // namespace zbuf

#endif
