// Stage: framebuffer. The colour and depth planes the rasterizer writes, in raster order
// (top row first, see pipeline/viewport.h): colour as packed 0xRRGGBB words, depth as
// float (f32) or as 24-bit integers (z24), with the clear and the conversion to RGB8.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>
#include "renderer/math/name_table.h"
#include "renderer/pipeline/kernel_abi.h"

namespace zbuf {

enum class DepthFormat { F32, Z24 };

inline constexpr NameTable<DepthFormat, 2> kDepthFormatNames{{{{"z24", DepthFormat::Z24}, {"f32", DepthFormat::F32}}}};
constexpr std::optional<DepthFormat> parseDepthFormat(std::string_view name) { return kDepthFormatNames.parse(name); }
constexpr std::string_view toString(DepthFormat format) { return kDepthFormatNames.name(format); }

constexpr std::uint32_t kZ24Max = (1u << 24) - 1;

inline namespace ZBUF_KERNEL_ABI {

// round(z * (2^24 - 1)) for z in [0, 1], ties away from zero.
inline std::uint32_t toZ24(float z) {
  return static_cast<std::uint32_t>(std::nearbyint(z * float(kZ24Max)));
}

// A z24 value as window z: float(z / (2^24 - 1)), the division done in double. Multiplying
// by the double reciprocal gives the same float for every one of the 2^24 values (checked
// exhaustively by tests/framebuffer), and costs a quarter of the division.
inline float z24ToFloat(std::uint32_t z) {
  constexpr double kInverse = 1.0 / double(kZ24Max);
  return static_cast<float>(double(z) * kInverse);
}

}  // inline namespace ZBUF_KERNEL_ABI

// Rows first to last, inclusive (empty while first > last): the rows a pass drew into.
struct RowRange {
  int first = std::numeric_limits<int>::max(), last = std::numeric_limits<int>::min();

  static RowRange all(int height) { return {0, height - 1}; }
  bool empty() const { return first > last; }
  void add(int y0, int y1) {
    first = std::min(first, y0);
    last = std::max(last, y1);
  }
  void add(const RowRange& o) { add(o.first, o.last); }
  // Their pixels [first, last) in raster order, in planes `width` wide; [0, 0) when empty.
  std::pair<std::size_t, std::size_t> pixels(int width) const {
    if (empty()) return {0, 0};
    return {std::size_t(first) * std::size_t(width), std::size_t(last + 1) * std::size_t(width)};
  }
};

// A pass clears only the rows that the last pass into these planes drew (`dirty`): a scene
// that fills a band of the canvas, as most course scenes do, spends in the clear what it
// covers, where a whole clear cost as much as its raster and, after another program's work,
// most of the frame (docs/performance.md).
struct Framebuffer {
  int width = 0, height = 0;
  DepthFormat depthFormat = DepthFormat::Z24;
  std::vector<std::uint32_t> color;    // 0xRRGGBB, background 0
  std::vector<float> depthF32;         // used when depthFormat == F32, cleared to 1.0
  std::vector<std::uint32_t> depthZ24; // used when depthFormat == Z24, cleared to 2^24 - 1
  // Rows that may hold other values than the clear's; every row after the planes change shape.
  // The clear, the resolve and the sample accumulator leave the other rows unread, so any
  // writer of the planes besides a pass adds the rows it writes.
  RowRange dirty;

  // Sizes the planes (reusing their storage) and clears them.
  void reset(int width, int height, DepthFormat format);
  void clear();
  // A pass in three steps, so that threads can clear rows [y0, y1) each: startPass, then
  // clearRows over every row (only the dirty ones are written), then finishPass with the rows
  // drawn. Between the first and the last every row counts as dirty, so that a pass cut short
  // (an exception in its setup) leaves none of its pixels behind the next one's clear.
  void resize(int width, int height, DepthFormat format);
  void startPass();
  void clearRows(int y0, int y1);
  void finishPass(const RowRange& drawn) { dirty = drawn; }

  // Window z of every pixel (raster order): the float, or the integer / (2^24 - 1).
  std::vector<float> depthAsFloat() const;

 private:
  RowRange clearing_;  // the rows this pass's clearRows writes: dirty at startPass
};

}  // namespace zbuf
