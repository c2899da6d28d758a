// Stage: render. The pass kernel: one sample pass of contract section 4, from the world-space
// vertices to the filled framebuffer (transform, frustum rule, viewport and snap, setup,
// rasterization and depth test). It is compiled twice, once for any x86-64 and once for
// x86-64-v3 (AVX2, FMA), and picked at run time by what the CPU supports: the fused
// multiply-adds and roundings that the contract fixes are single instructions on v3 and
// library calls on the portable build. Both give the same bits (a test checks it).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec4.hpp>

#include "renderer/framebuffer/framebuffer.h"
#include "renderer/pipeline/counts.h"
#include "renderer/render/render_job.h"
#include "renderer/scene/triangle_soup.h"

namespace zbuf {

struct PassScratch {
  std::vector<glm::vec4> pClip;
};

using PassKernelFn = Counts (*)(const TriangleSoup& soup, std::span<const std::uint32_t> colors, const RenderJob& job,
                                const std::vector<std::uint8_t>* discard, Framebuffer& fb, PassScratch& scratch);

struct PassKernel {
  const char* name;  // "x86-64-v3" or "portable"
  PassKernelFn run;
};

// The fastest kernel this CPU runs; ZBUF_KERNEL=portable in the environment forces the
// portable one.
const PassKernel& passKernel();
const PassKernel& portablePassKernel();
// Null where the CPU or the build lacks it.
const PassKernel* x86_64_v3PassKernel();

}  // namespace zbuf
