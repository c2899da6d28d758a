// Stage: pipeline, step 3 of contract section 4 (mode discard). A clip-space vertex in, its
// outcode out: one bit per plane it is on or outside of, strictly, so a vertex exactly on a
// plane counts as outside. A triangle is kept only when its three outcodes are all zero.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec4.hpp>

#include "renderer/render/render_job.h"
#include "renderer/scene/triangle_soup.h"
#include "renderer/pipeline/kernel_abi.h"

namespace zbuf {

enum OutcodeBit : std::uint8_t {
  kOutLeft = 1 << 0,    // x <= -w
  kOutRight = 1 << 1,   // x >= w
  kOutBottom = 1 << 2,  // y <= -w
  kOutTop = 1 << 3,     // y >= w
  kOutNear = 1 << 4,    // z <= -w
  kOutFar = 1 << 5,     // z >= w
  kOutBehind = 1 << 6,  // w <= 0, or any coordinate NaN
};

inline namespace ZBUF_KERNEL_ABI {

inline std::uint8_t outcode(const glm::vec4& c) {
  // Written so that a NaN fails every comparison and lands in kOutBehind.
  if (!(c.w > 0)) return kOutBehind;
  std::uint8_t code = 0;
  if (!(c.x > -c.w)) code |= kOutLeft;
  if (!(c.x < c.w)) code |= kOutRight;
  if (!(c.y > -c.w)) code |= kOutBottom;
  if (!(c.y < c.w)) code |= kOutTop;
  if (!(c.z > -c.w)) code |= kOutNear;
  if (!(c.z < c.w)) code |= kOutFar;
  return code;
}

}  // inline namespace ZBUF_KERNEL_ABI

// With several sample passes a triangle is kept only if it is inside under the projection
// of every pass (contract 4.3), where that pass draws it (passSoup: a moving triangle is
// judged at every time of the shutter): one flag per soup triangle, 1 = discard. Passes in
// mode clip discard nothing here.
std::vector<std::uint8_t> outsideInAnyPass(const TriangleSoup& soup, std::span<const RenderJob> passes);

}  // namespace zbuf
