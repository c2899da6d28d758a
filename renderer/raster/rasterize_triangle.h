// Stage: raster. One set-up triangle in; its covered pixels depth-tested (GL_LESS) and
// written into the framebuffer with the triangle's flat colour (contract 4.7 to 4.9).
#pragma once

#include <cstdint>

#include "renderer/framebuffer/framebuffer.h"
#include "renderer/pipeline/counts.h"
#include "renderer/pipeline/triangle_setup.h"

namespace zbuf {

void rasterizeTriangle(const TriangleSetup& setup, std::uint32_t color, Framebuffer& fb,
                       Counts& counts);

}  // namespace zbuf
