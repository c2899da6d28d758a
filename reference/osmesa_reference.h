// The OpenGL reference (contract section 7): a triangle soup, its colours and a render job
// in; the picture OSMesa (Mesa's llvmpipe or softpipe) draws for them out, in the same
// RenderResult the software renderer gives. It never includes the software rasterizer; it
// shares with it only the contract's own pieces (the scene, the colours, the float32
// vertex transform and the frustum rule that it applies on the CPU in mode discard).
#pragma once

#include <span>
#include <stdexcept>
#include <string>

#include "renderer/render/render_job.h"
#include "renderer/scene/triangle_soup.h"

namespace zbuf {

struct ReferenceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class ReferenceDriver { Llvmpipe, Softpipe };

const char* driverName(ReferenceDriver driver);  // "llvmpipe", "softpipe"

// The gallium driver is chosen once per process, when the first context is made
// (GALLIUM_DRIVER); asking for another one later in the same process throws ReferenceError.
RenderResult renderReference(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                             const RenderJob& job, ReferenceDriver driver);

}  // namespace zbuf
