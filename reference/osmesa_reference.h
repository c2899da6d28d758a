// The OpenGL reference (contract section 7): a triangle soup, its colours and a render job
// in; the picture OSMesa (Mesa's llvmpipe or softpipe) draws for them out, in the same
// RenderResult the software renderer gives. It never includes the software rasterizer; it
// shares with it only the contract's own pieces (the scene, the colours, the float32
// vertex transform and the frustum rule that it applies on the CPU in mode discard).
//
// OSMesa is deprecated upstream (removed in Mesa 25.1), so everything goes through the
// small ReferenceBackend interface: an EGL surfaceless (pbuffer) backend can take its place
// without touching a caller.
//
// Two libraries give these functions; a program links one. zbuf::reference (what zbuf and
// the tests link) opens libzbuf-reference.so at the first call (renderer/io/module_loader.h),
// so that a program that never asks pays nothing for Mesa and its LLVM at start-up, and a
// missing OSMesa is a ReferenceError only there. zbuf::reference_osmesa links OSMesa itself:
// the viewer's, whose Qt brings glvnd's libOpenGL, whose gl* entry points a dlopened
// module's calls would bind to before OSMesa's (see viewer/CMakeLists.txt).
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include <glm/vec2.hpp>

#include "renderer/render/render_job.h"
#include "renderer/scene/triangle_soup.h"
#include "renderer/view/view.h"

namespace zbuf {

struct ReferenceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The table's names are string literals, so each view is NUL-terminated.
inline const char* driverName(ReferenceDriver d) { return kReferenceDriverNames.name(d).data(); }

class ReferenceBackend {
 public:
  virtual ~ReferenceBackend() = default;
  // Counts: input, degenerate_3d and outside (the CPU's), and fragments_written (an
  // occlusion query, GL_SAMPLES_PASSED); OpenGL does not report the others, left at 0.
  virtual RenderResult render(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                              const RenderJob& job) = 0;
  // The sample passes of contract section 6, each through OpenGL, averaged on the CPU the
  // same way as the software renderer (framebuffer/sample_accumulator.h); a triangle is
  // submitted only if it is inside under every pass's projection.
  virtual RenderResult render(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                              std::span<const RenderJob> passes, const PassObserver& observer = {}) = 0;
  // The view's matrices built on OpenGL's own stacks (glFrustum, glTranslated, glRotated,
  // gluLookAt) and read back: a second path to check the matrix package against.
  virtual ViewMatrices matrices(const ViewParams& params, const std::optional<Camera>& camera,
                                glm::dvec2 pixelShift = {0, 0}) = 0;
  // A redraw timed as an application would: prepare() once (the CPU frustum rule, the
  // vertex arrays), then each redrawPrepared() clears, draws every pass, waits (glFinish)
  // and reads the colour back (averaging the passes on the CPU when there are several).
  virtual void prepare(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                       std::span<const RenderJob> passes) = 0;
  // rgb: RGB8 as glReadPixels gives it, bottom row first.
  virtual void redrawPrepared(std::vector<std::uint8_t>& rgb) = 0;
  // The GL renderer and version strings, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) | 4.5 ... Mesa 22.3.6".
  virtual std::string description() = 0;
};

// The gallium driver is chosen once per process, when the first context is made
// (GALLIUM_DRIVER); asking for another one later in the same process throws ReferenceError.
ReferenceBackend& osmesaBackend(ReferenceDriver driver);

// osmesaBackend(driver).render(...), for callers that need nothing else.
inline RenderResult renderReference(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                                    const RenderJob& job, ReferenceDriver driver) {
  return osmesaBackend(driver).render(soup, colors, job);
}
inline RenderResult renderReference(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                                    std::span<const RenderJob> passes, ReferenceDriver driver) {
  return osmesaBackend(driver).render(soup, colors, passes);
}

}  // namespace zbuf
