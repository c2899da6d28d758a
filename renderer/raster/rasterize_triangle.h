// Stage: raster. Set-up triangles in (batches of raster_batch.h's records, drawn whole or
// stripe of rows by stripe); their covered pixels depth-tested (GL_LESS) and written into
// the framebuffer with each triangle's flat colour (contract 4.7 to 4.9).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#ifdef __AVX2__
#include <immintrin.h>
#endif

#include "renderer/framebuffer/framebuffer.h"
#include "renderer/pipeline/counts.h"
#include "renderer/pipeline/kernel_abi.h"
#include "renderer/pipeline/prefetch.h"
#include "renderer/pipeline/raster_batch.h"
#include "renderer/pipeline/triangle_setup.h"
#include "renderer/pipeline/viewport.h"

namespace zbuf {

// The loop walks the triangle's pixel box row by row, stepping the three edge functions by
// whole pixels; a pixel is covered when all three are non-negative (the fill rule is
// already in their constants). Inline, like triangle setup, for the pass kernel.

inline namespace ZBUF_KERNEL_ABI {

namespace raster_detail {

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

// Triangles whose box is under kSmallBox pixels on a side (nearly all of them in a big
// scene): the row loop steps three int32 edge functions from the record's corner values.
// (A branch-free 8-wide version that shaded every pixel of the box was slower: most of a
// small triangle's box is not covered.)
template <typename Depth>
void rasterizeSmall(const RasterTriangle& t, int width, std::uint32_t* colors, Depth depth, Counts& counts) {
  const int w = t.width(), h = t.height();
  std::uint32_t tested = 0, written = 0;
  std::int32_t f0 = t.edge[0], f1 = t.edge[1], f2 = t.edge[2];
  for (int py = t.minY; py < t.minY + h; ++py, f0 += t.stepY[0], f1 += t.stepY[1], f2 += t.stepY[2]) {
    const std::size_t row = std::size_t(py) * std::size_t(width) + std::size_t(t.minX);
    auto* stored = depth.plane + row;
    std::uint32_t* pixel = colors + row;
    const float fy = float(py);
    std::int32_t g0 = f0, g1 = f1, g2 = f2;
    for (int i = 0; i < w; ++i, g0 += t.stepX[0], g1 += t.stepX[1], g2 += t.stepX[2]) {
      if ((g0 | g1 | g2) < 0) continue;
      ++tested;
      const float z = std::clamp(std::fma(t.depth.dzdy, fy, std::fma(t.depth.dzdx, float(t.minX + i), t.depth.a0)),
                                 0.0f, 1.0f);
      const auto value = depth.fromWindow(z);
      if (value < stored[i]) {
        stored[i] = value;
        pixel[i] = t.color;
        ++written;
      }
    }
  }
  counts.fragmentsTested += tested;
  counts.fragmentsWritten += written;
}

#ifdef __AVX2__
inline std::uint64_t sumLanes(__m256i v) {
  alignas(32) std::uint32_t lanes[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(lanes), v);
  std::uint64_t sum = 0;
  for (std::uint32_t n : lanes) sum += n;
  return sum;
}

// Window depth to z24 in eight lanes: rounded in the current rounding mode (nearest even),
// as toZ24's nearbyint, by the conversion itself (a separate round cost an instruction per
// span of eight).
inline __m256i z24Lanes(__m256 z) { return _mm256_cvtps_epi32(_mm256_mul_ps(z, _mm256_set1_ps(float(kZ24Max)))); }

// Eight pixels (depth at `stored`, colour at `pixel`) whose covered lanes are `hit`, at window
// depths z: the GL_LESS test and the writes; the lanes that passed come back. `whole`: the
// eight may be read and written whole (lanes off the triangle keep their values); else
// masked moves touch only the covered lanes.
template <bool z24, typename Stored>
inline __m256i testAndWrite(__m256i hit, __m256 z, Stored* stored, std::uint32_t* pixel, bool whole, __m256i colorv) {
  __m256i pass;
  if constexpr (z24) {
    const __m256i value = z24Lanes(z);
    if (whole) {
      const __m256i old = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(stored));
      pass = _mm256_and_si256(hit, _mm256_cmpgt_epi32(old, value));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(stored), _mm256_blendv_epi8(old, value, pass));
    } else {
      const __m256i old = _mm256_maskload_epi32(reinterpret_cast<const int*>(stored), hit);
      pass = _mm256_and_si256(hit, _mm256_cmpgt_epi32(old, value));
      _mm256_maskstore_epi32(reinterpret_cast<int*>(stored), pass, value);
    }
  } else {
    if (whole) {
      const __m256 old = _mm256_loadu_ps(stored);
      pass = _mm256_and_si256(hit, _mm256_castps_si256(_mm256_cmp_ps(z, old, _CMP_LT_OQ)));
      _mm256_storeu_ps(stored, _mm256_blendv_ps(old, z, _mm256_castsi256_ps(pass)));
    } else {
      const __m256 old = _mm256_maskload_ps(stored, hit);
      pass = _mm256_and_si256(hit, _mm256_castps_si256(_mm256_cmp_ps(z, old, _CMP_LT_OQ)));
      _mm256_maskstore_ps(stored, pass, z);
    }
  }
  if (whole) {
    const __m256i old = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(pixel));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(pixel), _mm256_blendv_epi8(old, colorv, pass));
  } else {
    _mm256_maskstore_epi32(reinterpret_cast<int*>(pixel), pass, colorv);
  }
  return pass;
}

#ifdef __AVX512VL__
// The first n lanes (all eight from n = 8 on).
inline __mmask8 firstLanes(int n) { return n >= 8 ? __mmask8(0xff) : __mmask8((1u << n) - 1); }

// testAndWrite for the x86-64-v4 kernel: AVX-512's masked loads and stores touch only the
// covered lanes (and fault on no other), so no span needs the whole-span read and blend, and
// the colour plane is written without being read. Same arithmetic, same bits.
template <bool z24, typename Stored>
inline __mmask8 testAndWriteMasked(__mmask8 hit, __m256 z, Stored* stored, std::uint32_t* pixel, __m256i colorv) {
  __mmask8 pass;
  if constexpr (z24) {
    const __m256i value = z24Lanes(z);
    const __m256i old = _mm256_maskz_loadu_epi32(hit, stored);
    pass = _mm256_mask_cmpgt_epi32_mask(hit, old, value);
    _mm256_mask_storeu_epi32(stored, pass, value);
  } else {
    const __m256 old = _mm256_maskz_loadu_ps(hit, stored);
    pass = _mm256_mask_cmp_ps_mask(hit, z, old, _CMP_LT_OQ);
    _mm256_mask_storeu_ps(stored, pass, z);
  }
  _mm256_mask_storeu_epi32(pixel, pass, colorv);
  return pass;
}
#endif

// The same loop eight pixels at a time, for the x86-64-v3 kernel: coverage as a lane mask,
// then the depth plane, the z24 conversion and the GL_LESS test, and the writes on the lanes
// that pass. Every lane does exactly the scalar loop's arithmetic (fma, clamp, round to
// nearest even), so the bits are the same. The edge functions start at the box's corner and
// step by whole pixels in int32 (a box under 64 pixels keeps them far inside its range).
//
// As measured on W1 (docs/performance-history.md): in a box up to 16 pixels wide a span of
// eight pixels is shaded whether or not it covers any (skipping empty spans costs a branch
// that mispredicts; wider boxes: see the row loop), the counts are summed per lane, and eight
// pixels that lie left of `limitX` (the canvas's right edge) are read and written whole, the
// lanes off the triangle keeping their values; nearer that edge masked moves touch nothing
// beyond it, so that no span runs into the next row.
// Fragment counts kept per lane across a batch of triangles and summed once at its end
// (summing them per triangle cost a sixth of W1's raster time). A lane counts at most one
// fragment per pixel of a box under 64x64, so 1,024 triangles stay far inside int32.
struct LaneCounts {
  __m256i tested = _mm256_setzero_si256(), written = _mm256_setzero_si256();
  void addTo(Counts& counts) const {
    counts.fragmentsTested += sumLanes(tested);
    counts.fragmentsWritten += sumLanes(written);
  }
};

// gcc 12's AVX-512 intrinsics pass an undefined vector as the unused merge source, and inlined
// here its -W(maybe-)uninitialized reports each one, falsely: no lane of it is ever read.
#if defined(__AVX512F__) && defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif

#ifdef __AVX512VL__
// A small triangle's box wider than 16 pixels, on the x86-64-v4 kernel: sixteen pixels a step
// across the box's whole width (with AVX-512's masked moves an empty step costs little;
// finding each row's covered run first, as the v3 kernel does, measured slower here). Each
// lane does rasterizeSmallAvx2's arithmetic, so the bits are the same.
template <bool kClamp, typename Depth>
void rasterizeWideAvx512(const RasterTriangle& t, int width, std::uint32_t* colors, Depth depth, LaneCounts& lanes) {
  constexpr bool z24 = std::is_same_v<Depth, Z24Depth>;
  const int w = t.width();
  const __m512i iota = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  __m512i rowStart[3], step16[3], stepY[3];
  for (int k = 0; k < 3; ++k) {
    const __m512i sx = _mm512_set1_epi32(t.stepX[k]);
    rowStart[k] = _mm512_add_epi32(_mm512_set1_epi32(t.edge[k]), _mm512_mullo_epi32(iota, sx));
    step16[k] = _mm512_slli_epi32(sx, 4);
    stepY[k] = _mm512_set1_epi32(t.stepY[k]);
  }
  const __m512 dzdx = _mm512_set1_ps(t.depth.dzdx), dzdy = _mm512_set1_ps(t.depth.dzdy), a0 = _mm512_set1_ps(t.depth.a0);
  const __m512 zero = _mm512_setzero_ps(), one = _mm512_set1_ps(1.0f);
  const __m512 fx0 = _mm512_cvtepi32_ps(_mm512_add_epi32(_mm512_set1_epi32(t.minX), iota));
  const __m512i colorv = _mm512_set1_epi32(std::int32_t(t.color)), oneLane = _mm512_set1_epi32(1);
  __m512i tested = _mm512_setzero_si512(), written = _mm512_setzero_si512();
  std::size_t row = std::size_t(t.minY) * std::size_t(width) + std::size_t(t.minX);
  __m512 fy = _mm512_set1_ps(float(t.minY));  // whole numbers below 2^24: adding 1 is exact
  for (int y = 0, h = t.height(); y < h; ++y, row += std::size_t(width)) {
    __m512i g0 = rowStart[0], g1 = rowStart[1], g2 = rowStart[2];
    __m512 fx = fx0;
    for (int i = 0; i < w; i += 16) {
      __m512 z = _mm512_fmadd_ps(dzdy, fy, _mm512_fmadd_ps(dzdx, fx, a0));
      if constexpr (kClamp) z = _mm512_min_ps(_mm512_max_ps(z, zero), one);
      const __mmask16 inBox = w - i >= 16 ? __mmask16(0xffff) : __mmask16((1u << (w - i)) - 1);
      // Covered where g0 | g1 | g2 (one ternary-logic op) has no sign bit.
      const __mmask16 hit =
          _mm512_mask_cmpge_epi32_mask(inBox, _mm512_ternarylogic_epi32(g0, g1, g2, 0xfe), _mm512_setzero_si512());
      tested = _mm512_mask_add_epi32(tested, hit, tested, oneLane);
      auto* stored = depth.plane + row + std::size_t(i);
      std::uint32_t* pixel = colors + row + std::size_t(i);
      __mmask16 pass;
      if constexpr (z24) {
        const __m512i value = _mm512_cvtps_epi32(_mm512_mul_ps(z, _mm512_set1_ps(float(kZ24Max))));  // as z24Lanes
        const __m512i old = _mm512_maskz_loadu_epi32(hit, stored);
        pass = _mm512_mask_cmpgt_epi32_mask(hit, old, value);
        _mm512_mask_storeu_epi32(stored, pass, value);
      } else {
        const __m512 old = _mm512_maskz_loadu_ps(hit, stored);
        pass = _mm512_mask_cmp_ps_mask(hit, z, old, _CMP_LT_OQ);
        _mm512_mask_storeu_ps(stored, pass, z);
      }
      _mm512_mask_storeu_epi32(pixel, pass, colorv);
      written = _mm512_mask_add_epi32(written, pass, written, oneLane);
      g0 = _mm512_add_epi32(g0, step16[0]), g1 = _mm512_add_epi32(g1, step16[1]), g2 = _mm512_add_epi32(g2, step16[2]);
      fx = _mm512_add_ps(fx, _mm512_set1_ps(16.0f));
    }
    for (int k = 0; k < 3; ++k) rowStart[k] = _mm512_add_epi32(rowStart[k], stepY[k]);
    fy = _mm512_add_ps(fy, one);
  }
  // Sixteen lanes' counts folded into the eight the batch keeps (each still far inside int32).
  lanes.tested = _mm256_add_epi32(lanes.tested, _mm256_add_epi32(_mm512_castsi512_si256(tested),
                                                                 _mm512_extracti64x4_epi64(tested, 1)));
  lanes.written = _mm256_add_epi32(lanes.written, _mm256_add_epi32(_mm512_castsi512_si256(written),
                                                                   _mm512_extracti64x4_epi64(written, 1)));
}
#endif

template <typename Depth>
void rasterizeSmallAvx2(const RasterTriangle& t, int width, int limitX, std::uint32_t* colors, Depth depth,
                        LaneCounts& lanes) {
  constexpr bool z24 = std::is_same_v<Depth, Z24Depth>;
  const int w = t.width();
  // Where no pixel of the box can leave [0, 1] the depth clamp changes no bit and is left out
  // (kDepthInRange: most triangles): each loop below is compiled with it and without.
  const bool clamp = !t.depthInRange();
#ifdef __AVX512VL__
  if (w > 16) {
    if (clamp) return rasterizeWideAvx512<true>(t, width, colors, depth, lanes);
    return rasterizeWideAvx512<false>(t, width, colors, depth, lanes);
  }
#endif
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  __m256i rowStart[3], stepX8[3], stepY[3];
  for (int k = 0; k < 3; ++k) {
    const __m256i sx = _mm256_set1_epi32(t.stepX[k]);
    rowStart[k] = _mm256_add_epi32(_mm256_set1_epi32(t.edge[k]), _mm256_mullo_epi32(iota, sx));
    stepX8[k] = _mm256_slli_epi32(sx, 3);
    stepY[k] = _mm256_set1_epi32(t.stepY[k]);
  }
  const __m256 dzdx = _mm256_set1_ps(t.depth.dzdx), dzdy = _mm256_set1_ps(t.depth.dzdy), a0 = _mm256_set1_ps(t.depth.a0);
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
  const __m256i colorv = _mm256_set1_epi32(std::int32_t(t.color));
  const __m256 fx0 = _mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(t.minX), iota));
  // Spans [minX + 8i, +8) left of limitX (AVX-512's masked moves need no such bound).
  [[maybe_unused]] const int wholeSpans = std::max(0, limitX - t.minX) / 8;
  // Counted per lane (a covered lane's mask is -1).
  __m256i testedLanes = lanes.tested, writtenLanes = lanes.written;

  // Pixels minX + 8 span + (0 .. 7) of the row starting at `row`, edge functions g0, g1, g2.
  auto depthAt = [&](__m256 fx, __m256 fy, auto clampTag) ZBUF_ALWAYS_INLINE {
    const __m256 z = _mm256_fmadd_ps(dzdy, fy, _mm256_fmadd_ps(dzdx, fx, a0));
    if constexpr (decltype(clampTag)::value) return _mm256_min_ps(_mm256_max_ps(z, zero), one);
    return z;
  };
  auto shadeSpan = [&](__m256i g0, __m256i g1, __m256i g2, std::size_t row, int span, __m256 fx, __m256 fy,
                       auto clampTag) ZBUF_ALWAYS_INLINE {
    const int i = 8 * span;
    const __m256 z = depthAt(fx, fy, clampTag);
#ifdef __AVX512VL__
    // Covered where g0 | g1 | g2 (one ternary-logic op) has no sign bit.
    const __mmask8 hit =
        _mm256_mask_cmpge_epi32_mask(firstLanes(w - i), _mm256_ternarylogic_epi32(g0, g1, g2, 0xfe), _mm256_setzero_si256());
    const __m256i oneLane = _mm256_set1_epi32(1);
    testedLanes = _mm256_mask_add_epi32(testedLanes, hit, testedLanes, oneLane);
    const __mmask8 pass = testAndWriteMasked<z24>(hit, z, depth.plane + row + std::size_t(i), colors + row + std::size_t(i), colorv);
    writtenLanes = _mm256_mask_add_epi32(writtenLanes, pass, writtenLanes, oneLane);
#else
    const __m256i inside = _mm256_cmpgt_epi32(_mm256_set1_epi32(w - i), iota);
    // The sign bit of g0 | g1 | g2 is set where some edge function is negative.
    const __m256i outside = _mm256_srai_epi32(_mm256_or_si256(_mm256_or_si256(g0, g1), g2), 31);
    const __m256i hit = _mm256_andnot_si256(outside, inside);
    testedLanes = _mm256_sub_epi32(testedLanes, hit);
    const __m256i pass = testAndWrite<z24>(hit, z, depth.plane + row + std::size_t(i), colors + row + std::size_t(i),
                                           span < wholeSpans, colorv);
    writtenLanes = _mm256_sub_epi32(writtenLanes, pass);
#endif
  };

#ifndef __AVX512VL__
  // Eight pixels from minX + start on the row starting at `row`, `bits` (bit k: pixel
  // start + k) those covered: the same arithmetic per pixel as shadeSpan.
  const __m256i laneBit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  const int wholeUpTo = limitX - t.minX - 8;  // spans starting at or left of it are whole
  auto shadeRun = [&](unsigned bits, std::size_t row, int start, __m256 fy, auto clampTag) ZBUF_ALWAYS_INLINE {
    const __m256 fx = _mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(t.minX + start), iota));
    const __m256 z = depthAt(fx, fy, clampTag);
    const __m256i hit = _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(int(bits)), laneBit), laneBit);
    testedLanes = _mm256_sub_epi32(testedLanes, hit);
    const __m256i pass = testAndWrite<z24>(hit, z, depth.plane + row + std::size_t(start), colors + row + std::size_t(start),
                                           start <= wholeUpTo, colorv);
    writtenLanes = _mm256_sub_epi32(writtenLanes, pass);
  };
#endif

  // The row loop, compiled once for one span per row, once for two and once for any number,
  // so that the choice costs one branch per triangle, not one per row.
  auto rows = [&](auto spansPerRow, auto clampTag) ZBUF_ALWAYS_INLINE {
    constexpr int kSpans = decltype(spansPerRow)::value;
    [[maybe_unused]] const int spans = (w + 7) / 8;
    std::size_t row = std::size_t(t.minY) * std::size_t(width) + std::size_t(t.minX);
    __m256 fy = _mm256_set1_ps(float(t.minY));  // whole numbers below 2^24: adding 1 is exact
    for (int y = 0, h = t.height(); y < h; ++y, row += std::size_t(width)) {
      if constexpr (kSpans == 1) {
        shadeSpan(rowStart[0], rowStart[1], rowStart[2], row, 0, fx0, fy, clampTag);
      } else if constexpr (kSpans == 2) {
        shadeSpan(rowStart[0], rowStart[1], rowStart[2], row, 0, fx0, fy, clampTag);
        shadeSpan(_mm256_add_epi32(rowStart[0], stepX8[0]), _mm256_add_epi32(rowStart[1], stepX8[1]),
                  _mm256_add_epi32(rowStart[2], stepX8[2]), row, 1, _mm256_add_ps(fx0, _mm256_set1_ps(8.0f)), fy,
                  clampTag);
      } else {
#ifdef __AVX512VL__
        // Not reached: boxes this wide are drawn sixteen pixels a step (rasterizeWideAvx512).
#else
        // The row's coverage first, from the edge functions alone (three ors and a sign mask
        // per eight pixels, cheap beside the depth test and the writes); then only the spans
        // from its first covered pixel to its last are shaded (a triangle's row is one run),
        // where the box's whole width took about twice as many. (Doing so for boxes 9 to 16
        // wide too measured slower: there a row's two spans cost less than finding its run.)
        const std::uint64_t inBox = w >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << w) - 1;
        std::uint64_t outside = 0;
        __m256i g0 = rowStart[0], g1 = rowStart[1], g2 = rowStart[2];
        for (int span = 0; span < spans; ++span) {
          const __m256 signs = _mm256_castsi256_ps(_mm256_or_si256(_mm256_or_si256(g0, g1), g2));
          outside |= std::uint64_t(unsigned(_mm256_movemask_ps(signs))) << (8 * span);
          g0 = _mm256_add_epi32(g0, stepX8[0]), g1 = _mm256_add_epi32(g1, stepX8[1]), g2 = _mm256_add_epi32(g2, stepX8[2]);
        }
        if (const std::uint64_t covered = ~outside & inBox) {
          const int first = __builtin_ctzll(covered), last = 63 - __builtin_clzll(covered);
          for (int start = first; start <= last; start += 8) shadeRun(unsigned(covered >> start) & 0xffu, row, start, fy, clampTag);
        }
#endif
      }
      rowStart[0] = _mm256_add_epi32(rowStart[0], stepY[0]);
      rowStart[1] = _mm256_add_epi32(rowStart[1], stepY[1]);
      rowStart[2] = _mm256_add_epi32(rowStart[2], stepY[2]);
      fy = _mm256_add_ps(fy, one);
    }
  };
  const auto withClamp = [&](auto spansPerRow) ZBUF_ALWAYS_INLINE {
    if (clamp) rows(spansPerRow, std::true_type{});
    else rows(spansPerRow, std::false_type{});
  };
  if (w <= 8) withClamp(std::integral_constant<int, 1>{});
  else if (w <= 16) withClamp(std::integral_constant<int, 2>{});
  else withClamp(std::integral_constant<int, 0>{});
  lanes.tested = testedLanes;
  lanes.written = writtenLanes;
}

#if defined(__AVX512F__) && defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

// Triangles whose box is 64 pixels or more on a side: each row's covered run found exactly
// from the three edge functions (F(x) = F0 + A x >= 0 holds from ceil(-F0 / A) on when A > 0,
// up to floor(F0 / -A) when A < 0, everywhere or nowhere when A = 0: integer arithmetic, so
// the same pixels as the per-pixel test), then shaded eight at a time. A huge triangle's row
// costs three divisions and its covered pixels, not its whole box.
inline std::int64_t floorDiv(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

template <typename Depth>
void rasterizeLargeAvx2(const TriangleSetup& t, std::uint32_t color, int width, int limitX, std::uint32_t* colors,
                        Depth depth, Counts& counts) {
  constexpr bool z24 = std::is_same_v<Depth, Z24Depth>;
  const std::int64_t x0 = std::int64_t(t.minX) * kSubpixelOne;
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256 dzdx = _mm256_set1_ps(t.depth.dzdx), dzdy = _mm256_set1_ps(t.depth.dzdy), a0 = _mm256_set1_ps(t.depth.a0);
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
  const __m256i colorv = _mm256_set1_epi32(std::int32_t(color));
  const std::int64_t boxWidth = t.maxX - t.minX;
  std::uint64_t tested = 0;
  __m256i writtenLanes = _mm256_setzero_si256();
  for (int py = t.minY; py <= t.maxY; ++py) {
    const std::int64_t y = std::int64_t(py) * kSubpixelOne;
    std::int64_t lo = 0, hi = boxWidth;  // pixel offsets from minX
    for (const EdgeFunction& e : t.edge) {
      const std::int64_t f0 = e.a * x0 + e.b * y + e.c, step = e.a * kSubpixelOne;
      if (step == 0) {
        if (f0 < 0) hi = -1;
      } else if (step > 0) {
        lo = std::max(lo, -floorDiv(f0, step));  // ceil(-f0 / step)
      } else {
        hi = std::min(hi, floorDiv(f0, -step));
      }
    }
    if (lo > hi) continue;
    tested += std::uint64_t(hi - lo + 1);
    const int first = t.minX + int(lo), last = t.minX + int(hi);
    const std::size_t row = std::size_t(py) * std::size_t(width);
    const __m256 fy = _mm256_set1_ps(float(py));
    for (int x = first; x <= last; x += 8) {
      const __m256 fx = _mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(x), iota));
      __m256 z = _mm256_fmadd_ps(dzdy, fy, _mm256_fmadd_ps(dzdx, fx, a0));
      z = _mm256_min_ps(_mm256_max_ps(z, zero), one);
#ifdef __AVX512VL__
      const __mmask8 pass = testAndWriteMasked<z24>(firstLanes(last - x + 1), z, depth.plane + row + std::size_t(x), colors + row + std::size_t(x), colorv);
      writtenLanes = _mm256_mask_add_epi32(writtenLanes, pass, writtenLanes, _mm256_set1_epi32(1));
      (void)limitX;
#else
      const __m256i hit = _mm256_cmpgt_epi32(_mm256_set1_epi32(last - x + 1), iota);
      const __m256i pass =
          testAndWrite<z24>(hit, z, depth.plane + row + std::size_t(x), colors + row + std::size_t(x), x + 8 <= limitX, colorv);
      writtenLanes = _mm256_sub_epi32(writtenLanes, pass);
#endif
    }
  }
  counts.fragmentsTested += tested;
  counts.fragmentsWritten += sumLanes(writtenLanes);
}
#endif

// Any box, 64-bit edge functions; colorAt(px, py) gives the colour of a pixel that passes the
// depth test (flat: the triangle's; smooth shading: rasterize_smooth.h).
template <typename Depth, typename ColorAt>
void rasterizeRows(const TriangleSetup& t, int width, std::uint32_t* colors, Depth depth, Counts& counts,
                   const ColorAt& colorAt) {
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
          colors[row + px] = colorAt(px, py);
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

// One full setup (a large triangle, or its part in a stripe): small ones through their record.
template <typename Depth>
void rasterize(const TriangleSetup& t, std::uint32_t color, int width, int limitX, std::uint32_t* colors, Depth depth,
               Counts& counts) {
#ifdef __AVX2__
  if (isSmall(t)) {
    LaneCounts lanes;
    rasterizeSmallAvx2(smallTriangle(t, color), width, limitX, colors, depth, lanes);
    lanes.addTo(counts);
  } else {
    rasterizeLargeAvx2(t, color, width, limitX, colors, depth, counts);
  }
#else
  (void)limitX;
  if (isSmall(t)) return rasterizeSmall(smallTriangle(t, color), width, colors, depth, counts);
  rasterizeRows(t, width, colors, depth, counts, [color](int, int) { return color; });
#endif
}

// A batch in order. limitX: pixels at and right of it are not this call's (the canvas width:
// spans that reach it use masked moves). Adds the rows of the triangles' boxes to `drawn`.
template <typename Depth>
void rasterizeBatch(const RasterBatch& batch, int width, int limitX, std::uint32_t* colorPlane, Depth depth,
                    Counts& counts, RowRange& drawn) {
  RowRange rows = drawn;  // in registers through the loop
#ifdef __AVX2__
  LaneCounts lanes;
  for (const RasterTriangle& t : batch.triangles) {
    if (!t.large()) {
      rows.add(t.minY, t.minY + t.height() - 1);
      rasterizeSmallAvx2(t, width, limitX, colorPlane, depth, lanes);
    } else {
      const TriangleSetup& s = batch.large[std::size_t(t.minX)];
      rows.add(s.minY, s.maxY);
      rasterizeLargeAvx2(s, t.color, width, limitX, colorPlane, depth, counts);
    }
  }
  lanes.addTo(counts);
#else
  for (const RasterTriangle& t : batch.triangles) {
    if (!t.large()) {
      rows.add(t.minY, t.minY + t.height() - 1);
      rasterizeSmall(t, width, colorPlane, depth, counts);
    } else {
      const TriangleSetup& s = batch.large[std::size_t(t.minX)];
      rows.add(s.minY, s.maxY);
      rasterize(s, t.color, width, limitX, colorPlane, depth, counts);
    }
  }
#endif
  drawn = rows;
}

// How far ahead of the record it draws the stripe loop fetches: a stripe reads a bin of each
// run in turn, a few hundred records that the setup wrote (on either core), and the hardware's
// prefetchers, which stop at each 4 KiB page (64 records), left W4's raster waiting on the
// first load of each record: a third of the loop's samples were on it (perf annotate). 16
// records (1 KiB) ahead: 4 and 8 measured nearly as well, 32 no better (docs/performance.md).
constexpr std::size_t kRecordsAhead = 16;

// One stripe of rows, [y0, y1], drawn by one thread: batches[0 .. runs) at `stride` apart hold
// its triangles (BatchSink) in draw order, and maybe others (unbinned, they hold all); each
// triangle's part in the stripe, clipped to it. Adds the rows of those parts' boxes to `drawn`.
// Stripes span whole rows, so the spans stay as wide as with one thread.
template <typename Depth>
void rasterizeStripe(const RasterBatch* batches, std::size_t runs, std::size_t stride, int y0, int y1, int width,
                     std::uint32_t* colorPlane, Depth depth, Counts& counts, RowRange& drawn) {
  RowRange rows = drawn;
#ifdef __AVX2__
  LaneCounts lanes;
  int sinceSum = 0;  // lane counts are summed every 1,024 triangles, far inside int32
  auto drawSmall = [&](const RasterTriangle& t) {
    rasterizeSmallAvx2(t, width, width, colorPlane, depth, lanes);
    if (++sinceSum == 1024) {
      lanes.addTo(counts);
      lanes = LaneCounts{};
      sinceSum = 0;
    }
  };
#else
  auto drawSmall = [&](const RasterTriangle& t) { rasterizeSmall(t, width, colorPlane, depth, counts); };
#endif
  for (std::size_t run = 0; run < runs; ++run) {
    const RasterBatch& batch = batches[run * stride];
    for (const RasterTriangle& r : batch.triangles) {
      prefetchForRead(reinterpret_cast<std::uintptr_t>(&r) + kRecordsAhead * sizeof(RasterTriangle));
      if (!r.large()) {
        const int minY = r.minY, maxY = r.minY + r.height() - 1;
        if (maxY < y0 || minY > y1) continue;
        rows.add(std::max(minY, y0), std::min(maxY, y1));
        drawSmall(minY >= y0 && maxY <= y1 ? r
                                           : clippedTo(r, r.minX, std::max(minY, y0), r.minX + r.width() - 1, std::min(maxY, y1)));
        continue;
      }
      TriangleSetup s = batch.large[std::size_t(r.minX)];
      s.minY = std::max(s.minY, y0), s.maxY = std::min(s.maxY, y1);
      if (s.minY > s.maxY) continue;
      rows.add(s.minY, s.maxY);
      if (isSmall(s)) drawSmall(smallTriangle(s, r.color));
      else rasterize(s, r.color, width, width, colorPlane, depth, counts);
    }
  }
#ifdef __AVX2__
  lanes.addTo(counts);
#endif
  drawn = rows;
}

}  // namespace raster_detail

inline void rasterizeBatch(const RasterBatch& batch, Framebuffer& fb, int limitX, Counts& counts, RowRange& drawn) {
  if (fb.depthFormat == DepthFormat::F32)
    raster_detail::rasterizeBatch(batch, fb.width, limitX, fb.color.data(), raster_detail::F32Depth{fb.depthF32.data()},
                                  counts, drawn);
  else
    raster_detail::rasterizeBatch(batch, fb.width, limitX, fb.color.data(), raster_detail::Z24Depth{fb.depthZ24.data()},
                                  counts, drawn);
}

inline void rasterizeStripe(const RasterBatch* batches, std::size_t runs, std::size_t stride, int y0, int y1,
                            Framebuffer& fb, Counts& counts, RowRange& drawn) {
  if (fb.depthFormat == DepthFormat::F32)
    raster_detail::rasterizeStripe(batches, runs, stride, y0, y1, fb.width, fb.color.data(),
                                   raster_detail::F32Depth{fb.depthF32.data()}, counts, drawn);
  else
    raster_detail::rasterizeStripe(batches, runs, stride, y0, y1, fb.width, fb.color.data(),
                                   raster_detail::Z24Depth{fb.depthZ24.data()}, counts, drawn);
}

}  // inline namespace ZBUF_KERNEL_ABI

}  // namespace zbuf
