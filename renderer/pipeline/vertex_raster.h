// Stage: pipeline, steps 2 to 5 of contract section 4 done once per vertex. World-space
// float32 vertices in; out, per vertex, its outcode (in mode clip its clip planes' bits), its
// raster position (the divide and the viewport) and its snapped sub-pixel position: in
// structure-of-arrays form for the soup's own order, or as records for its shared form
// (TriangleSoup::sharedCorners), one per distinct position, which a closed mesh has a sixth as
// many of as corners.
//
// Why a stage of its own: a soup vertex belongs to one triangle, but the per-triangle loop
// that did this work paid three divides and six roundings per triangle one at a time; here
// the x86-64-v3 kernel does eight vertices per instruction. Every lane does exactly the
// scalar operations of vertex_transform.h, frustum_rule.h and viewport.h (the same order, the
// same fused multiply-adds, round to nearest even), so the bits are the same; a test compares
// the two kernels vertex for vertex.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#ifdef __AVX2__
#include <immintrin.h>
#endif

#include "renderer/pipeline/clip_triangle.h"
#include "renderer/pipeline/frustum_rule.h"
#include "renderer/pipeline/kernel_abi.h"
#include "renderer/pipeline/prefetch.h"
#include "renderer/pipeline/vertex_transform.h"
#include "renderer/pipeline/viewport.h"

namespace zbuf {

// Storage that starts on a cache line. Why: the kernels store eight or sixteen lanes at a
// time from the array's start, and with malloc's 16-byte alignment every such store could
// straddle two lines, or not, by where the array happened to land.
template <typename T>
struct CacheLineAllocator {
  using value_type = T;
  CacheLineAllocator() = default;
  template <typename U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(64))); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t(64)); }
  template <typename U>
  bool operator==(const CacheLineAllocator<U>&) const { return true; }
};
template <typename T>
using CacheLineVector = std::vector<T, CacheLineAllocator<T>>;

// What the triangle loop reads of vertex v: x[v], y[v], z[v] (raster), X[v], Y[v] (snapped;
// 0 where the outcode is not 0, since only a vertex inside the frustum is snapped).
struct VertexRasterArrays {
  CacheLineVector<float> x, y, z;
  CacheLineVector<std::int32_t> X, Y;
  CacheLineVector<std::uint8_t> outcode;

  void resize(std::size_t n) {
    x.resize(n), y.resize(n), z.resize(n);
    X.resize(n), Y.resize(n);
    outcode.resize(n);
  }
};

// The same values for the shared form of a soup (TriangleSoup::sharedCorners), one record
// pair per distinct position. Records, not arrays: a triangle's corners are scattered there,
// and eight corners' 16-byte records are eight loads and a 4 x 4 transpose in each 128-bit
// half (triangle_setup_x8.h), where eight separate arrays would be a gather each.
struct alignas(16) SnappedVertex {
  std::int32_t X, Y;
  std::uint32_t outcode, unused;
};
struct alignas(16) RasterVertex {
  float x, y, z, unused;
};
struct VertexRecords {
  std::vector<SnappedVertex> snapped;
  std::vector<RasterVertex> raster;

  void resize(std::size_t n) { snapped.resize(n), raster.resize(n); }
};

// One corner's values, as the scalar triangle loop reads them.
struct CornerValues {
  float x, y, z;
  std::int32_t X, Y;
  std::uint32_t outcode;
};

// Mode clip's code bit for a vertex inside every plane whose raster position cannot be
// snapped (the eye point, w = 0): a triangle with one is dropped unless it needs clipping.
inline constexpr std::uint8_t kClipUnsnappable = 1 << 6;

// Where the triangle loop finds corner k of triangle t. The soup's own order: vertex 3 t + k
// is arrays[3 t + k - base] (the arrays hold a batch of triangles).
struct SoupCorners {
  const VertexRasterArrays& arrays;
  std::size_t base;

  CornerValues operator()(std::size_t corner) const {
    const std::size_t i = corner - base;
    return {arrays.x[i], arrays.y[i], arrays.z[i], arrays.X[i], arrays.Y[i], arrays.outcode[i]};
  }
};
// The shared form: corner c is records[corners[c]].
struct SharedCorners {
  const VertexRecords& records;
  const std::uint32_t* corners;

  CornerValues operator()(std::size_t corner) const {
    const SnappedVertex& s = records.snapped[corners[corner]];
    const RasterVertex& r = records.raster[corners[corner]];
    return {r.x, r.y, r.z, s.X, s.Y, s.outcode};
  }
};

inline namespace ZBUF_KERNEL_ABI {

namespace vertex_detail {

// Mode clip's values of one vertex, lane by lane eightClipped's: clipMask's plane bits, or
// kClipUnsnappable for a vertex inside every plane whose raster position does not snap.
inline CornerValues oneClipped(const glm::mat4& clipFromWorld, const RasterFromNdc& rasterFromNdc,
                               const glm::vec3& pWorld) {
  const glm::vec4 pClip = transformToClip(clipFromWorld, pWorld);
  std::uint32_t code = clipMask(pClip);
  const glm::vec3 pRaster = rasterFromClip(rasterFromNdc, pClip);
  if (code == 0 && !snappable(pRaster)) code = kClipUnsnappable;
  return {pRaster.x, pRaster.y, pRaster.z, code ? 0 : snapToSubpixel(pRaster.x), code ? 0 : snapToSubpixel(pRaster.y),
          code};
}

inline CornerValues one(const glm::mat4& clipFromWorld, const RasterFromNdc& rasterFromNdc, const glm::vec3& pWorld) {
  const glm::vec4 pClip = transformToClip(clipFromWorld, pWorld);
  const std::uint8_t code = outcode(pClip);
  const glm::vec3 pRaster = rasterFromClip(rasterFromNdc, pClip);
  return {pRaster.x, pRaster.y, pRaster.z, code ? 0 : snapToSubpixel(pRaster.x), code ? 0 : snapToSubpixel(pRaster.y),
          code};
}

inline void store(const CornerValues& c, std::size_t v, VertexRasterArrays& out) {
  out.x[v] = c.x, out.y[v] = c.y, out.z[v] = c.z;
  out.X[v] = c.X, out.Y[v] = c.Y;
  out.outcode[v] = std::uint8_t(c.outcode);
}

inline void store(const CornerValues& c, std::size_t v, VertexRecords& out) {
  out.snapped[v] = {c.X, c.Y, c.outcode, 0};
  out.raster[v] = {c.x, c.y, c.z, 0};
}

#ifdef __AVX2__
// 24 consecutive values a0 .. a7 b0 .. b7 c0 .. c7 read as eight triples (x0 y0 z0 x1 ...):
// the eight firsts, seconds and thirds, each picked from the three vectors by a blend and put
// in order by one permute. Bits are moved, never computed, so it serves ints as well.
inline void deinterleave3(__m256 a, __m256 b, __m256 c, __m256& x, __m256& y, __m256& z) {
  x = _mm256_permutevar8x32_ps(_mm256_blend_ps(_mm256_blend_ps(a, b, 0b10010010), c, 0b00100100),
                               _mm256_setr_epi32(0, 3, 6, 1, 4, 7, 2, 5));
  y = _mm256_permutevar8x32_ps(_mm256_blend_ps(_mm256_blend_ps(a, b, 0b00100100), c, 0b01001001),
                               _mm256_setr_epi32(1, 4, 7, 2, 5, 0, 3, 6));
  z = _mm256_permutevar8x32_ps(_mm256_blend_ps(_mm256_blend_ps(a, b, 0b01001001), c, 0b10010010),
                               _mm256_setr_epi32(2, 5, 0, 3, 6, 1, 4, 7));
}

inline void deinterleave3(__m256i a, __m256i b, __m256i c, __m256i& x, __m256i& y, __m256i& z) {
  __m256 fx, fy, fz;
  deinterleave3(_mm256_castsi256_ps(a), _mm256_castsi256_ps(b), _mm256_castsi256_ps(c), fx, fy, fz);
  x = _mm256_castps_si256(fx), y = _mm256_castps_si256(fy), z = _mm256_castps_si256(fz);
}

// Eight vertices from 24 consecutive floats (x0 y0 z0 x1 ...).
inline void loadXyz(const float* p, __m256& x, __m256& y, __m256& z) {
  deinterleave3(_mm256_loadu_ps(p), _mm256_loadu_ps(p + 8), _mm256_loadu_ps(p + 16), x, y, z);
}

// transformToClip's order: c = col0 x, c = col1 y + c, c = col2 z + c, c = col3 + c.
inline __m256 row(const glm::mat4& m, int r, __m256 x, __m256 y, __m256 z) {
  __m256 c = _mm256_mul_ps(_mm256_set1_ps(m[0][r]), x);
  c = _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(m[1][r]), y), c);
  c = _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(m[2][r]), z), c);
  return _mm256_add_ps(_mm256_set1_ps(m[3][r]), c);
}

inline __m256i bit(__m256 mask, int value) {
  return _mm256_and_si256(_mm256_castps_si256(mask), _mm256_set1_epi32(value));
}

// outcode() for eight clip-space vertices, one 32-bit code per lane.
inline __m256i outcodes(__m256 cx, __m256 cy, __m256 cz, __m256 cw) {
  // NaN fails every ordered comparison, so "not inside" is the negated test.
  const __m256 negW = _mm256_xor_ps(cw, _mm256_set1_ps(-0.0f));
  const __m256 behind = _mm256_cmp_ps(cw, _mm256_setzero_ps(), _CMP_NGT_UQ);
  __m256i code = _mm256_or_si256(bit(_mm256_cmp_ps(cx, negW, _CMP_NGT_UQ), kOutLeft),
                                 bit(_mm256_cmp_ps(cx, cw, _CMP_NLT_UQ), kOutRight));
  code = _mm256_or_si256(code, bit(_mm256_cmp_ps(cy, negW, _CMP_NGT_UQ), kOutBottom));
  code = _mm256_or_si256(code, bit(_mm256_cmp_ps(cy, cw, _CMP_NLT_UQ), kOutTop));
  code = _mm256_or_si256(code, bit(_mm256_cmp_ps(cz, negW, _CMP_NGT_UQ), kOutNear));
  code = _mm256_or_si256(code, bit(_mm256_cmp_ps(cz, cw, _CMP_NLT_UQ), kOutFar));
  return _mm256_blendv_epi8(code, _mm256_set1_epi32(kOutBehind), _mm256_castps_si256(behind));
}

// Eight 32-bit codes to eight bytes at `out`.
inline void storeCodes(__m256i code, std::uint8_t* out) {
  const __m128i packed16 = _mm_packus_epi32(_mm256_castsi256_si128(code), _mm256_extracti128_si256(code, 1));
  _mm_storel_epi64(reinterpret_cast<__m128i*>(out), _mm_packus_epi16(packed16, packed16));
}

// Eight vertices' values, lane by lane one()'s.
struct EightCorners {
  __m256 x, y, z;
  __m256i X, Y, outcode;
};

// snapToSubpixel() for eight raster coordinates.
inline __m256i snapToSubpixel8(__m256 raster) {
  constexpr int kNearest = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;
  const __m256 scaled = _mm256_mul_ps(_mm256_sub_ps(raster, _mm256_set1_ps(0.5f)), _mm256_set1_ps(float(kSubpixelOne)));
  return _mm256_cvtps_epi32(_mm256_round_ps(scaled, kNearest));
}

// rasterFromClip() and snapToSubpixel() for eight clip-space vertices; X, Y 0 where code is not 0.
inline EightCorners rasterAndSnap(const RasterFromNdc& v, __m256 cx, __m256 cy, __m256 cz, __m256 cw, __m256i code) {
  const __m256 invW = _mm256_div_ps(_mm256_set1_ps(1.0f), cw);
  const __m256 rx = _mm256_fmadd_ps(_mm256_mul_ps(cx, invW), _mm256_set1_ps(v.scaleX), _mm256_set1_ps(v.offsetX));
  const __m256 ry = _mm256_fmadd_ps(_mm256_mul_ps(cy, invW), _mm256_set1_ps(v.scaleY), _mm256_set1_ps(v.offsetY));
  const __m256 rz = _mm256_fmadd_ps(_mm256_mul_ps(cz, invW), _mm256_set1_ps(v.scaleZ), _mm256_set1_ps(v.offsetZ));
  const __m256i inside = _mm256_cmpeq_epi32(code, _mm256_setzero_si256());
  return {rx, ry, rz, _mm256_and_si256(snapToSubpixel8(rx), inside), _mm256_and_si256(snapToSubpixel8(ry), inside),
          code};
}

inline EightCorners eight(const glm::mat4& clipFromWorld, const RasterFromNdc& v, const float* pWorld) {
  __m256 px, py, pz;
  loadXyz(pWorld, px, py, pz);
  const __m256 cx = row(clipFromWorld, 0, px, py, pz), cy = row(clipFromWorld, 1, px, py, pz);
  const __m256 cz = row(clipFromWorld, 2, px, py, pz), cw = row(clipFromWorld, 3, px, py, pz);
  return rasterAndSnap(v, cx, cy, cz, cw, outcodes(cx, cy, cz, cw));
}

inline void store(const EightCorners& c, std::size_t first, VertexRasterArrays& out) {
  _mm256_storeu_ps(&out.x[first], c.x);
  _mm256_storeu_ps(&out.y[first], c.y);
  _mm256_storeu_ps(&out.z[first], c.z);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(&out.X[first]), c.X);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(&out.Y[first]), c.Y);
  storeCodes(c.outcode, &out.outcode[first]);
}

// Four vectors of eight lanes as eight 16-byte records (a, b, c, d) at out[0 .. 7]: a 4 x 4
// transpose in each 128-bit half, whose records are 0 .. 3 and 4 .. 7.
inline void storeRecords(__m256 a, __m256 b, __m256 c, __m256 d, float* out) {
  const __m256 ab0 = _mm256_unpacklo_ps(a, b), ab1 = _mm256_unpackhi_ps(a, b);
  const __m256 cd0 = _mm256_unpacklo_ps(c, d), cd1 = _mm256_unpackhi_ps(c, d);
  const __m256 r04 = _mm256_shuffle_ps(ab0, cd0, 0x44), r15 = _mm256_shuffle_ps(ab0, cd0, 0xEE);
  const __m256 r26 = _mm256_shuffle_ps(ab1, cd1, 0x44), r37 = _mm256_shuffle_ps(ab1, cd1, 0xEE);
  _mm256_storeu_ps(out, _mm256_permute2f128_ps(r04, r15, 0x20));
  _mm256_storeu_ps(out + 8, _mm256_permute2f128_ps(r26, r37, 0x20));
  _mm256_storeu_ps(out + 16, _mm256_permute2f128_ps(r04, r15, 0x31));
  _mm256_storeu_ps(out + 24, _mm256_permute2f128_ps(r26, r37, 0x31));
}

// Mode clip, eight vertices from world space (24 floats), taken to clip space with
// transformToClip's arithmetic (as eight() does, so that the clipper's own transform of a
// corner gets the same bits): the code is clipMask's six plane bits (its distances in
// planeDistance's order of products and sums, so the same bits), or kClipUnsnappable; the
// raster position is rasterFromClip's, snapped where the code is 0, as clipAndDraw forms them.
inline EightCorners eightClipped(const glm::mat4& clipFromWorld, const RasterFromNdc& v, const float* pWorld) {
  __m256 px, py, pz;
  loadXyz(pWorld, px, py, pz);
  const __m256 cx = row(clipFromWorld, 0, px, py, pz), cy = row(clipFromWorld, 1, px, py, pz);
  const __m256 cz = row(clipFromWorld, 2, px, py, pz), cw = row(clipFromWorld, 3, px, py, pz);
  static constexpr float kPlanes[6][4] = {{-1, 0, 0, 1}, {1, 0, 0, 1}, {0, -1, 0, 1},
                                          {0, 1, 0, 1},  {0, 0, 1, 1}, {0, 0, -1, 1}};
  __m256i mask = _mm256_setzero_si256();
  for (int k = 0; k < 6; ++k) {
    const float* p = kPlanes[k];
    const __m256 xy = _mm256_add_ps(_mm256_mul_ps(cx, _mm256_set1_ps(p[0])), _mm256_mul_ps(cy, _mm256_set1_ps(p[1])));
    const __m256 xyz = _mm256_add_ps(xy, _mm256_mul_ps(cz, _mm256_set1_ps(p[2])));
    const __m256 dist = _mm256_add_ps(xyz, _mm256_mul_ps(cw, _mm256_set1_ps(p[3])));
    mask = _mm256_or_si256(mask, bit(_mm256_cmp_ps(dist, _mm256_setzero_ps(), _CMP_LT_OQ), 1 << k));
  }
  EightCorners e = rasterAndSnap(v, cx, cy, cz, cw, mask);
  // snappable(): |x|, |y| within the limit and z finite, each false for NaN.
  const __m256 sign = _mm256_set1_ps(-0.0f), limit = _mm256_set1_ps(kMaxSnappableRaster);
  const __m256 snappableXy = _mm256_and_ps(_mm256_cmp_ps(_mm256_andnot_ps(sign, e.x), limit, _CMP_LE_OQ),
                                           _mm256_cmp_ps(_mm256_andnot_ps(sign, e.y), limit, _CMP_LE_OQ));
  const __m256 finiteZ =
      _mm256_cmp_ps(_mm256_andnot_ps(sign, e.z), _mm256_set1_ps(std::numeric_limits<float>::infinity()), _CMP_LT_OQ);
  const __m256i unsnappable = _mm256_andnot_si256(_mm256_castps_si256(_mm256_and_ps(snappableXy, finiteZ)),
                                                  _mm256_cmpeq_epi32(mask, _mm256_setzero_si256()));
  e.outcode = _mm256_or_si256(mask, _mm256_and_si256(unsnappable, _mm256_set1_epi32(kClipUnsnappable)));
  const __m256i snapped = _mm256_cmpeq_epi32(e.outcode, _mm256_setzero_si256());
  e.X = _mm256_and_si256(e.X, snapped), e.Y = _mm256_and_si256(e.Y, snapped);
  return e;
}

inline void store(const EightCorners& c, std::size_t first, VertexRecords& out) {
  static_assert(sizeof(SnappedVertex) == 16 && sizeof(RasterVertex) == 16);
  const __m256 zero = _mm256_setzero_ps();
  storeRecords(_mm256_castsi256_ps(c.X), _mm256_castsi256_ps(c.Y), _mm256_castsi256_ps(c.outcode), zero,
               reinterpret_cast<float*>(&out.snapped[first]));
  storeRecords(c.x, c.y, c.z, zero, reinterpret_cast<float*>(&out.raster[first]));
}

// The inverse, for eight triangles' corner k: the first three values of each record in that
// triangle's lane, from the records at the eight indices corners[3 l + k] (l the lane).
// Always inlined, and its lambda too: out of line, the setup's loads of eight triangles'
// corners went through memory (triangle_setup_x8.h).
ZBUF_ALWAYS_INLINE
inline void loadRecords(const float* records, const std::uint32_t* corners, int k, __m256& a, __m256& b, __m256& c) {
  const auto pair = [&](int lo) ZBUF_ALWAYS_INLINE {
    return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_load_ps(records + 4 * std::size_t(corners[3 * lo + k]))),
                                _mm_load_ps(records + 4 * std::size_t(corners[3 * (lo + 4) + k])), 1);
  };
  const __m256 r04 = pair(0), r15 = pair(1), r26 = pair(2), r37 = pair(3);
  const __m256 t0 = _mm256_unpacklo_ps(r04, r15), t1 = _mm256_unpackhi_ps(r04, r15);
  const __m256 t2 = _mm256_unpacklo_ps(r26, r37), t3 = _mm256_unpackhi_ps(r26, r37);
  a = _mm256_shuffle_ps(t0, t2, 0x44), b = _mm256_shuffle_ps(t0, t2, 0xEE);
  c = _mm256_shuffle_ps(t1, t3, 0x44);
}
#endif

}  // namespace vertex_detail

// The positions 1 KiB ahead of the eight being transformed, fetched now (two lines, since an
// eight is 96 bytes): a batch's positions are read once, front to back (prefetch.h).
inline void prefetchPositionsAhead(const glm::vec3* eight) {
  const std::uintptr_t ahead = reinterpret_cast<std::uintptr_t>(eight) + 1024;
  prefetchForRead(ahead);
  prefetchForRead(ahead + 64);
}

// Vertices [first, last) of `positions`; `out` (VertexRasterArrays or VertexRecords) holds at
// least `last` of each.
template <typename Out>
void rasterizeVertices(const glm::mat4& clipFromWorld, const RasterFromNdc& rasterFromNdc, const glm::vec3* positions,
                       std::size_t first, std::size_t last, Out& out) {
  std::size_t v = first;
#ifdef __AVX2__
  static_assert(sizeof(glm::vec3) == 3 * sizeof(float));
  for (; v + 8 <= last; v += 8) {
    prefetchPositionsAhead(positions + v);
    vertex_detail::store(vertex_detail::eight(clipFromWorld, rasterFromNdc, reinterpret_cast<const float*>(positions + v)),
                         v, out);
  }
#endif
  for (; v < last; ++v) vertex_detail::store(vertex_detail::one(clipFromWorld, rasterFromNdc, positions[v]), v, out);
}

// Mode clip: eightClipped's values of vertices [first, last) of `positions` into `out`, for
// each whole eight from `first`. The rest get none: only the eight-at-a-time setup reads them,
// and the corners of its whole eights of triangles are whole eights of corners (the scalar
// clipper and the portable kernel work from the positions alone).
inline void clipVertices([[maybe_unused]] const glm::mat4& clipFromWorld,
                         [[maybe_unused]] const RasterFromNdc& rasterFromNdc,
                         [[maybe_unused]] const glm::vec3* positions, [[maybe_unused]] std::size_t first,
                         [[maybe_unused]] std::size_t last, [[maybe_unused]] VertexRasterArrays& out) {
#ifdef __AVX2__
  for (std::size_t v = first; v + 8 <= last; v += 8) {
    prefetchPositionsAhead(positions + v);
    vertex_detail::store(vertex_detail::eightClipped(clipFromWorld, rasterFromNdc,
                                                     reinterpret_cast<const float*>(positions + v)),
                         v, out);
  }
#endif
}

// Mode clip, a soup's shared form: the values of vertices [first, last) of `positions` (the
// distinct ones) into `out`, every one of them, since any triangle may name any of them.
inline void clipVertexRecords(const glm::mat4& clipFromWorld, const RasterFromNdc& rasterFromNdc,
                              const glm::vec3* positions, std::size_t first, std::size_t last, VertexRecords& out) {
  std::size_t v = first;
#ifdef __AVX2__
  for (; v + 8 <= last; v += 8) {
    prefetchPositionsAhead(positions + v);
    vertex_detail::store(vertex_detail::eightClipped(clipFromWorld, rasterFromNdc,
                                                     reinterpret_cast<const float*>(positions + v)),
                         v, out);
  }
#endif
  for (; v < last; ++v) vertex_detail::store(vertex_detail::oneClipped(clipFromWorld, rasterFromNdc, positions[v]), v, out);
}

// The outcodes alone, of vertices [first, last), into codes[first ..]: for the frustum rule
// across sample passes (frustum_rule.h).
inline void outcodeVertices(const glm::mat4& clipFromWorld, const glm::vec3* positions, std::size_t first,
                            std::size_t last, std::uint8_t* codes) {
  std::size_t v = first;
#ifdef __AVX2__
  for (; v + 8 <= last; v += 8) {
    __m256 px, py, pz;
    vertex_detail::loadXyz(reinterpret_cast<const float*>(positions + v), px, py, pz);
    vertex_detail::storeCodes(vertex_detail::outcodes(vertex_detail::row(clipFromWorld, 0, px, py, pz),
                                                      vertex_detail::row(clipFromWorld, 1, px, py, pz),
                                                      vertex_detail::row(clipFromWorld, 2, px, py, pz),
                                                      vertex_detail::row(clipFromWorld, 3, px, py, pz)),
                              codes + v);
  }
#endif
  for (; v < last; ++v) codes[v] = outcode(transformToClip(clipFromWorld, positions[v]));
}

}  // inline namespace ZBUF_KERNEL_ABI

}  // namespace zbuf
