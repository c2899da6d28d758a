// Stage: pipeline, the hand-over to the raster. Set-up triangles (triangle_setup.h) and
// their flat colours in; out, a batch in draw order as the raster's loops read it: a small
// triangle as one cache line whose edge functions need no 64-bit arithmetic, a large one kept
// whole beside it.
//
// Why: most triangles of a big scene cover a few pixels, and for them the raster's own
// per-triangle work (three 64-bit edge functions turned into int32 row starts) and the
// setup's (64-bit edge constants, a 104-byte record) cost as much as their pixels; the
// eight-at-a-time setup (triangle_setup_x8.h) fills these records straight from its lanes.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "renderer/pipeline/kernel_abi.h"
#include "renderer/pipeline/triangle_setup.h"

namespace zbuf {

// Boxes under this many pixels on a side take the small-triangle loop: edge functions
// relative to the box's corner stay below 2^30 in magnitude (a box under 64 pixels holds a
// triangle whose sub-pixel extent is under 2^14), so int32 steps them exactly.
constexpr int kSmallBox = 64;

// extent's value for a triangle kept whole in RasterBatch::large, at index minX.
constexpr std::uint32_t kLargeTriangle = 0xffffffffu;

// A bit of a small triangle's extent: no pixel of its box can have a depth outside [0, 1],
// so the raster may leave out its clamp (depthStaysInRange).
constexpr std::uint32_t kDepthInRange = 1u << 15;

// One small triangle: F_k(minX + i, minY + j) = edge[k] + i stepX[k] + j stepY[k], covered
// where all three are >= 0 (the fill rule is in edge[]), depth as DepthPlane.
struct alignas(64) RasterTriangle {
  std::int32_t edge[3];
  std::int32_t stepX[3];
  std::int32_t stepY[3];
  DepthPlane depth;
  std::int32_t minX, minY;
  std::uint32_t extent;  // (maxX - minX) | (maxY - minY) << 16, maybe | kDepthInRange; or kLargeTriangle
  std::uint32_t color;

  bool large() const { return extent == kLargeTriangle; }
  int width() const { return int(extent & 0x7fff) + 1; }
  int height() const { return int(extent >> 16) + 1; }
  bool depthInRange() const { return (extent & kDepthInRange) != 0; }
};
static_assert(sizeof(RasterTriangle) == 64);

// A batch's records, appended in draw order and read front to back. Why not a std::vector:
// its emplace_back, which gcc left out of line in the eight-at-a-time setup, value-initialised
// each record (64 bytes) before the setup overwrote it, in a call of its own: 5% of W2's one
// thread. Here appending is a compare and an increment; the slots stay allocated (and hold
// stale records past size()) across clear().
class RasterRecords {
 public:
  ZBUF_ALWAYS_INLINE RasterTriangle& append() {
    if (size_ == slots_.size()) [[unlikely]] grow();
    return slots_[size_++];
  }
  void push_back(const RasterTriangle& t) { append() = t; }
  void clear() { size_ = 0; }
  std::size_t size() const { return size_; }
  const RasterTriangle* begin() const { return slots_.data(); }
  const RasterTriangle* end() const { return slots_.data() + size_; }

 private:
  // raster_batch.cpp: compiled once, for the baseline CPU, since every kernel calls it (an
  // inline copy could be the AVX-512 kernel's, kept for all of them by the linker).
  void grow();
  std::vector<RasterTriangle> slots_;
  std::size_t size_ = 0;
};

struct alignas(64) RasterBatch {  // a line of its own: threads fill neighbouring bins
  RasterRecords triangles;           // in draw order
  std::vector<TriangleSetup> large;  // the large ones, in draw order

  void clear() {
    triangles.clear();
    large.clear();
  }
  void addLarge(const TriangleSetup& t, std::uint32_t color) {
    RasterTriangle& r = triangles.append();
    r = RasterTriangle{};
    r.minX = std::int32_t(large.size());
    r.extent = kLargeTriangle;
    r.color = color;
    large.push_back(t);
  }
};

// The multi-thread raster's bins: stripe k is rows [first(k), end(k)), drawn whole by one
// thread; ofRow[y] is row y's stripe (a table: a division per triangle cost a fifth of W1's
// raster).
struct RowStripes {
  int count = 1;
  std::vector<std::int32_t> ofRow;
  std::vector<int> starts{0, 0};  // count + 1 rows: stripe k starts at starts[k]; the last is the height

  // Stripes of rowsPerStripe rows (the last one maybe fewer).
  void plan(int height, int rowsPerStripe) {
    const int rows = std::max(1, rowsPerStripe);
    count = std::max(1, (height + rows - 1) / rows);
    starts.resize(std::size_t(count) + 1);
    for (int k = 0; k <= count; ++k) starts[std::size_t(k)] = std::min(height, k * rows);
    fillRows();
  }
  // Stripes that start at the given rows: 0 first, increasing, the height last.
  void plan(const std::vector<int>& at) {
    starts = at;
    count = int(starts.size()) - 1;
    fillRows();
  }
  int first(std::size_t k) const { return starts[k]; }
  int end(std::size_t k) const { return starts[k + 1]; }

 private:
  void fillRows() {
    ofRow.resize(std::size_t(starts.back()));
    for (int k = 0; k < count; ++k)
      std::fill(ofRow.begin() + starts[std::size_t(k)], ofRow.begin() + starts[std::size_t(k) + 1], std::int32_t(k));
  }
};

inline namespace ZBUF_KERNEL_ABI {

inline bool isSmall(const TriangleSetup& t) { return t.maxX - t.minX < kSmallBox && t.maxY - t.minY < kSmallBox; }

// Whether every pixel of the box [minX, maxX] x [minY, maxY] (not negative) gets a depth from
// the raster's two fmas strictly inside (0, 1), so that its clamp to [0, 1] would change no
// bit (not even 0's sign): the clamp is two of the eight-pixel step's twenty-odd instructions,
// and most triangles lie well inside the depth range.
// Why this holds: the plane P = a0 + dzdx x + dzdy y is linear, so over the box it lies
// between its corners' values; the two fmas are each within half an ulp, together within
// 2.02 * 2^-24 * S of P, where S = |a0| + |dzdx| maxX + |dzdy| maxY, and the corners here are
// evaluated the same way. A margin of 2^-20 S is four times what the two errors together need.
// A NaN or infinite coefficient makes S so, and the answer false.
inline bool depthStaysInRange(const DepthPlane& p, int minX, int minY, int maxX, int maxY) {
  const auto at = [&p](int x, int y) { return std::fma(p.dzdy, float(y), std::fma(p.dzdx, float(x), p.a0)); };
  const float z00 = at(minX, minY), z10 = at(maxX, minY), z01 = at(minX, maxY), z11 = at(maxX, maxY);
  const float lo = std::min(std::min(z00, z10), std::min(z01, z11));
  const float hi = std::max(std::max(z00, z10), std::max(z01, z11));
  const float margin =
      0x1p-20f * std::fma(std::fabs(p.dzdy), float(maxY), std::fma(std::fabs(p.dzdx), float(maxX), std::fabs(p.a0)));
  return lo > margin && hi + margin < 1.0f;
}

// A small record's extent; the portable kernel's raster keeps its clamp, and without FMA
// hardware std::fma is a library call, so there the bit is left clear.
inline std::uint32_t smallExtent([[maybe_unused]] const DepthPlane& p, int minX, int minY, int maxX, int maxY) {
  const std::uint32_t extent = std::uint32_t(maxX - minX) | std::uint32_t(maxY - minY) << 16;
#ifdef __FMA__
  if (depthStaysInRange(p, minX, minY, maxX, maxY)) return extent | kDepthInRange;
#endif
  return extent;
}

// A small triangle's record from its full setup (its box already clipped to a stripe, if any).
inline RasterTriangle smallTriangle(const TriangleSetup& t, std::uint32_t color) {
  RasterTriangle r;
  const std::int64_t x0 = std::int64_t(t.minX) * kSubpixelOne, y0 = std::int64_t(t.minY) * kSubpixelOne;
  for (int k = 0; k < 3; ++k) {
    const EdgeFunction& e = t.edge[k];
    r.edge[k] = std::int32_t(e.a * x0 + e.b * y0 + e.c);
    r.stepX[k] = std::int32_t(e.a * kSubpixelOne);
    r.stepY[k] = std::int32_t(e.b * kSubpixelOne);
  }
  r.depth = t.depth;
  r.minX = t.minX, r.minY = t.minY;
  r.extent = smallExtent(t.depth, t.minX, t.minY, t.maxX, t.maxY);
  r.color = color;
  return r;
}

// A small triangle's part in the box [x0, x1] x [y0, y1], which its own box meets (a band
// of rows, for the multi-thread path): the corner moves to the box's, and the edge functions
// with it. A box inside the first keeps its kDepthInRange.
inline RasterTriangle clippedTo(const RasterTriangle& r, int x0, int y0, int x1, int y1) {
  RasterTriangle c = r;
  const int minX = std::max(r.minX, x0), minY = std::max(r.minY, y0);
  const int maxX = std::min(r.minX + r.width() - 1, x1), maxY = std::min(r.minY + r.height() - 1, y1);
  for (int k = 0; k < 3; ++k) c.edge[k] = r.edge[k] + r.stepX[k] * (minX - r.minX) + r.stepY[k] * (minY - r.minY);
  c.minX = minX, c.minY = minY;
  c.extent = std::uint32_t(maxX - minX) | std::uint32_t(maxY - minY) << 16 | (r.extent & kDepthInRange);
  return c;
}

// What setupTriangles (render/pass_kernel.cpp) hands its triangles to: the eight-at-a-time
// setup recognises it and writes the records from its lanes. With stripes (several threads)
// a triangle goes, whole, into the batch of each stripe that holds one of its rows, so that
// a thread drawing a stripe reads only its records (stripeOfRow: RowStripes::ofRow).
struct BatchSink {
  RasterBatch* batches;         // one per stripe; one in all without stripes
  const std::uint32_t* colors;  // per scene triangle
  const std::int32_t* stripeOfRow = nullptr;

  template <typename F>
  ZBUF_ALWAYS_INLINE void toBatches(int minY, int maxY, F&& f) const {
    if (!stripeOfRow) return f(batches[0]);
    const int k0 = stripeOfRow[minY], k1 = stripeOfRow[maxY];
    f(batches[k0]);
    for (int k = k0 + 1; k <= k1; ++k) f(batches[k]);
  }
  void operator()(const TriangleSetup& t, std::size_t triangle) const {
    toBatches(t.minY, t.maxY, [&](RasterBatch& batch) {
      if (isSmall(t)) batch.triangles.push_back(smallTriangle(t, colors[triangle]));
      else batch.addLarge(t, colors[triangle]);
    });
  }
};

}  // inline namespace ZBUF_KERNEL_ABI

}  // namespace zbuf
