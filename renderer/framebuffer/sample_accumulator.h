// Stage: framebuffer. The box filter of supersampling (contract section 6): the passes'
// RGB8 images and window depths in, one at a time; out, per channel floor((sum + N/2) / N)
// (halves round up) and the per-pixel mean depth. The partial average after k passes is
// what progressive refinement shows. Shared by the software renderer and the reference,
// so both average the same way.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#ifdef __AVX2__
#include <immintrin.h>
#endif

#include "renderer/framebuffer/framebuffer.h"

namespace zbuf {

// A pixel's colour sums as one 64-bit word, 16 bits per channel (blue lowest, as in the
// packed 0xRRGGBB colour): one add per pixel and pass, and no channel can carry into the
// next while at most kMaxAccumulatedPasses passes are added (255 x 257 = 65,535).
constexpr int kMaxAccumulatedPasses = 257;

// A cleared pixel's window depth in either format: f32's 1.0f, and z24's 2^24 - 1 as
// z24ToFloat gives it (a test checks both). k of them add to exactly k in double.
constexpr double kClearDepth = 1.0;

// The per-pixel loops, inline so that each pass kernel (render/pass_kernel.h) compiles them
// for its CPU level: the x86-64-v3 build vectorizes them (W5's eight adds and its resolve
// took a fifth of its redraw in the portable build). Both keep the portable arithmetic:
// the depth sums add the same floats in double, in pass order.
inline namespace ZBUF_KERNEL_ABI {

inline std::uint64_t spreadChannels(std::uint32_t packed) {
  const std::uint64_t c = packed;
  return (c & 0xff) | ((c & 0xff00) << 8) | ((c & 0xff0000) << 16);
}

// Pixels [first, last) of one pass's planes added to the sums (indexed as the planes), depth
// as Framebuffer::depthAsFloat gives it; `start`: the first pass, whose values are stored,
// not added (0 + x is x in double too), so that the sums need no clearing.
template <bool start>
inline void addPlanesToSumsLoop(const Framebuffer& fb, std::size_t first, std::size_t last, std::uint64_t* colorSum,
                                double* depthSum);

// Pixels [first, last) of rows the pass did not draw (outside Framebuffer::dirty): the
// clear's values, added without reading the planes. Colour 0 adds nothing; the depth is the
// value depthAsFloat gives a cleared pixel in either format (kClearDepth), in pass order.
template <bool start>
inline void addBackgroundToSums(std::size_t first, std::size_t last, std::uint64_t* colorSum, double* depthSum) {
  for (std::size_t i = first; i < last; ++i) {
    if constexpr (start) colorSum[i] = 0, depthSum[i] = kClearDepth;
    else depthSum[i] += kClearDepth;
  }
}

// The pass's pixels [first, last): its dirty rows from its planes, the others as background.
template <bool start>
inline void addPassToSums(const Framebuffer& fb, std::size_t first, std::size_t last, std::uint64_t* colorSum,
                          double* depthSum) {
  // The dirty rows' pixels within [first, last) (empty at `last` when none are).
  const auto [dirtyFirst, dirtyLast] = fb.dirty.empty() ? std::pair{last, last} : fb.dirty.pixels(fb.width);
  const std::size_t drawnFirst = std::clamp(dirtyFirst, first, last);
  const std::size_t drawnLast = std::clamp(dirtyLast, drawnFirst, last);
  addBackgroundToSums<start>(first, drawnFirst, colorSum, depthSum);
  addPlanesToSumsLoop<start>(fb, drawnFirst, drawnLast, colorSum, depthSum);
  addBackgroundToSums<start>(drawnLast, last, colorSum, depthSum);
}

template <bool start>
inline void addPlanesToSumsLoop(const Framebuffer& fb, std::size_t first, std::size_t last, std::uint64_t* colorSum,
                                double* depthSum) {
  auto put = [](auto& sum, auto value) {
    if constexpr (start) sum = value;
    else sum += value;
  };
  const std::uint32_t* color = fb.color.data();
  std::size_t i = first;
#ifdef __AVX2__
  // spreadChannels as one zero extension of bytes to 16-bit words (0xRRGGBB's bytes are blue,
  // green, red, 0 in memory) and a mask for the top byte, four pixels a step, where gcc's
  // vectorized shifts and masks took five times as many instructions.
  const __m256i keep = _mm256_set1_epi64x(0x0000ffffffffffff);
  for (; i + 4 <= last; i += 4) {
    const __m256i spread =
        _mm256_and_si256(keep, _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(color + i))));
    auto* sum = reinterpret_cast<__m256i*>(colorSum + i);
    if constexpr (start) _mm256_storeu_si256(sum, spread);
    else _mm256_storeu_si256(sum, _mm256_add_epi64(_mm256_loadu_si256(sum), spread));
  }
#endif
  for (; i < last; ++i) put(colorSum[i], spreadChannels(color[i]));
  if (fb.depthFormat == DepthFormat::F32) {
    const float* depth = fb.depthF32.data();
    for (std::size_t i = first; i < last; ++i) put(depthSum[i], double(depth[i]));
  } else {
    // z24 values are below 2^24: as int32 they convert to double in one vector instruction.
    const std::uint32_t* depth = fb.depthZ24.data();
    for (std::size_t i = first; i < last; ++i) put(depthSum[i], double(z24ToFloat(std::uint32_t(std::int32_t(depth[i])))));
  }
}
inline void addPlanesToSums(const Framebuffer& fb, std::size_t first, std::size_t last, std::uint64_t* colorSum,
                            double* depthSum, bool start) {
  if (start) addPassToSums<true>(fb, first, last, colorSum, depthSum);
  else addPassToSums<false>(fb, first, last, colorSum, depthSum);
}

// The averages of `passes` passes into RGB8 and depth: per channel floor((sum + N/2) / N),
// per pixel the mean depth. The quotient is taken in float: sum + N/2 is an integer below
// 2^24, and the true quotient is an integer or at least 1 / N from one, far more than
// float's rounding error for N <= kMaxAccumulatedPasses, so truncating gives the integer one.
inline void resolveSums(const std::uint64_t* colorSum, const double* depthSum, std::size_t n, std::uint32_t passes,
                        std::uint8_t* rgb, float* depth) {
  const float divisor = float(passes);
  const std::int32_t half = std::int32_t(passes / 2);
  auto average = [&](std::uint64_t sum, int shift) {
    return std::uint8_t(std::int32_t(float(std::int32_t((sum >> shift) & 0xffff) + half) / divisor));
  };
  for (std::size_t i = 0; i < n; ++i) {
    rgb[3 * i + 0] = average(colorSum[i], 32);
    rgb[3 * i + 1] = average(colorSum[i], 16);
    rgb[3 * i + 2] = average(colorSum[i], 0);
  }
  const double count = double(passes);
  for (std::size_t i = 0; i < n; ++i) depth[i] = float(depthSum[i] / count);
}

}  // inline namespace ZBUF_KERNEL_ABI

class SampleAccumulator {
 public:
  // How the per-pixel loops are shared out: calls body(a, b) on ranges that cover pixels
  // [first, last) once each, maybe side by side on several threads. Each pixel's sums do not
  // depend on the others', so the sums are the same for any share-out.
  using PixelRangeBody = std::function<void(std::size_t first, std::size_t last)>;
  using ForPixelRanges = std::function<void(std::size_t first, std::size_t last, const PixelRangeBody& body)>;
  static void serially(std::size_t first, std::size_t last, const PixelRangeBody& body) { body(first, last); }

  void reset(int width, int height);
  // rgb: 3 bytes per pixel; depth: window z per pixel; both in the same pixel order.
  void add(const std::vector<std::uint8_t>& rgb, const std::vector<float>& depth);
  // The same straight from a framebuffer's planes (packed colour, f32 or z24 depth), with
  // the depth as Framebuffer::depthAsFloat gives it: no RGB8 or float copy per pass.
  // addPlanes: the loop as a pass kernel compiled it (PassKernel::addPlanesToSums).
  using AddPlanesFn = void (*)(const Framebuffer&, std::size_t, std::size_t, std::uint64_t*, double*, bool);
  void add(const Framebuffer& fb, AddPlanesFn addPlanes = &addPlanesToSums);
  // Several passes' framebuffers, in pass order: the same sums as adding them one by one
  // (each pixel's depths are added in pass order), the pixels shared out by forRanges.
  void add(std::span<const Framebuffer* const> passes, AddPlanesFn addPlanes, const ForPixelRanges& forRanges);
  int passes() const { return passes_; }
  // The average of the passes added so far; resolveLoop as PassKernel::resolveSums.
  using ResolveSumsFn = void (*)(const std::uint64_t*, const double*, std::size_t, std::uint32_t, std::uint8_t*, float*);
  void resolve(std::vector<std::uint8_t>& rgb, std::vector<float>& depth, ResolveSumsFn resolveLoop = &resolveSums,
               const ForPixelRanges& forRanges = &serially) const;

 private:
  void checkRoom(std::size_t more) const;  // throws past kMaxAccumulatedPasses
  void clearSums();  // before a first pass that does not store its values
  // Adds rows to summed_, their sums set to passes_ cleared pixels' (after the first pass).
  void sumRows(const RowRange& rows);
  int passes_ = 0;  // the sums hold stale values while it is 0
  int width_ = 0, height_ = 0;
  // The rows whose sums are stored. Every pass so far left the others cleared (no pass's
  // Framebuffer::dirty met them): they are neither added to nor read, and resolve to the
  // background, so a scene in a band of the canvas accumulates what it covers.
  RowRange summed_;
  std::vector<std::uint64_t> colorSum_;  // spreadChannels, per pixel
  std::vector<double> depthSum_;
};

}  // namespace zbuf
