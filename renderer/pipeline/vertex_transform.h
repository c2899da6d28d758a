// Stage: pipeline, step 2 of contract section 4. World-space float32 vertices in, clip
// coordinates c = P V p out, in float32 as OpenGL computes them: P and V rounded to float,
// their product formed once in float (Mesa's matrix multiply), then per vertex
// c = col0 x + col1 y + col2 z + col3 (the fixed-function MUL/MAD sequence).
#pragma once


#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include "renderer/pipeline/kernel_abi.h"

namespace zbuf {

// float(P) * float(V), each entry summed left to right in float, as Mesa's matmul4 does.
glm::mat4 clipFromWorldFloat(const glm::dmat4& clipFromEye, const glm::dmat4& eyeFromWorld);

inline namespace ZBUF_KERNEL_ABI {

inline glm::vec4 transformToClip(const glm::mat4& clipFromWorld, const glm::vec3& pWorld) {
  glm::vec4 c = clipFromWorld[0] * pWorld.x;
  c = clipFromWorld[1] * pWorld.y + c;
  c = clipFromWorld[2] * pWorld.z + c;
  return clipFromWorld[3] + c;
}

}  // inline namespace ZBUF_KERNEL_ABI

}  // namespace zbuf
