// Stage: pipeline, steps 4 and 5 of contract section 4. A clip-space vertex in, its raster
// position out: the perspective divide and viewport in float32 as llvmpipe does them
// (w' = 1/w, then scale and offset), and the 1/256-pixel snap.
//
// Raster space is the window space of contract section 3 turned upside down: x to the
// right, y down from the top edge, z in [0, 1]; pixel (i, r) has its centre at
// (i + 0.5, r + 0.5), and row r is GL row H - 1 - r. OpenGL's framebuffer in Mesa is stored
// top row first and llvmpipe rasterizes in that space, so the float rounding, the snap and
// the depth plane here reproduce its bits; coverage and culling below are stated in GL
// terms (y up) where they are defined.
#pragma once

#include <cmath>
#include <cstdint>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include "renderer/pipeline/kernel_abi.h"

namespace zbuf {

constexpr int kSubpixelBits = 8;
constexpr int kSubpixelOne = 1 << kSubpixelBits;  // 256 sub-pixel steps per pixel

struct RasterFromNdc {
  float scaleX, offsetX, scaleY, offsetY, scaleZ, offsetZ;

  static RasterFromNdc forCanvas(int width, int height) {
    const float hw = 0.5f * float(width), hh = 0.5f * float(height);
    return {hw, hw, -hh, hh, 0.5f, 0.5f};
  }
};

inline namespace ZBUF_KERNEL_ABI {

// llvmpipe's vertex stage fuses the scale and offset (llvm.fmuladd on an FMA machine).
inline glm::vec3 rasterFromClip(const RasterFromNdc& v, const glm::vec4& pClip) {
  const float invW = 1.0f / pClip.w;
  return {std::fma(pClip.x * invW, v.scaleX, v.offsetX),
          std::fma(pClip.y * invW, v.scaleY, v.offsetY),
          std::fma(pClip.z * invW, v.scaleZ, v.offsetZ)};
}

// The sub-pixel position relative to the centre of pixel (0, 0): round((x - 0.5) * 256) to
// nearest, ties to even (the FPU's default mode, as llvmpipe's cvtps2dq).
inline std::int32_t snapToSubpixel(float raster) {
  return static_cast<std::int32_t>(std::nearbyint((raster - 0.5f) * float(kSubpixelOne)));
}

// The largest |raster coordinate| the snap takes: 2^22 pixels times 256 fits int32 with room,
// and the edge functions' products fit int64. A vertex inside the frustum lies within the
// canvas; only float32 rounding while clipping coordinates near 1e30 strays beyond, and a
// piece with such a vertex (or a non-finite one) is dropped before the snap (found by
// fuzz_render: the cast to int32 was undefined behaviour).
constexpr float kMaxSnappableRaster = 4194304.0f;

inline bool snappable(const glm::vec3& p) {
  return std::abs(p.x) <= kMaxSnappableRaster && std::abs(p.y) <= kMaxSnappableRaster && std::isfinite(p.z);
}

}  // inline namespace ZBUF_KERNEL_ABI

}  // namespace zbuf
