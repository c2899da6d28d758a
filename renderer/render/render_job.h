// Stage: render. What a render takes and what it gives back, shared by the software
// renderer (render/software_renderer.h) and the OpenGL reference (reference/), so the two
// are called the same way and their results compare field by field.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>

#include "renderer/framebuffer/framebuffer.h"
#include "renderer/math/name_table.h"
#include "renderer/pipeline/counts.h"
#include "renderer/scene/triangle_colors.h"
#include "renderer/scene/triangle_soup.h"
#include "renderer/view/view.h"

namespace zbuf {

// Contract 4.3: discard a triangle with any vertex on or outside the frustum (the
// handout's rule, the default), or clip it as OpenGL does (Mesa's draw module).
enum class FrustumMode { Discard, Clip };

inline constexpr NameTable<FrustumMode, 2> kFrustumModeNames{
    {{{"discard", FrustumMode::Discard}, {"clip", FrustumMode::Clip}}}};
constexpr std::optional<FrustumMode> parseFrustumMode(std::string_view name) { return kFrustumModeNames.parse(name); }
constexpr std::string_view toString(FrustumMode mode) { return kFrustumModeNames.name(mode); }

// The OpenGL reference's Mesa drivers (reference/osmesa_reference.h draws with them); named
// here, below the reference, so that the suites, the CLI and the viewer read their names
// where OSMesa is not built.
enum class ReferenceDriver { Llvmpipe, Softpipe };
inline constexpr NameTable<ReferenceDriver, 2> kReferenceDriverNames{
    {{{"llvmpipe", ReferenceDriver::Llvmpipe}, {"softpipe", ReferenceDriver::Softpipe}}}};

// The triangles of a redraw where they are at a time, for the passes of a redraw during which
// they move (motion blur, an animation: animation/scene_animation.h implements it): index for
// index and colour for colour the redraw's own triangles. A pass asks for its triangles when it
// is drawn, so a redraw of N passes holds one moved copy at a time, not N.
class MovingSoup {
 public:
  virtual ~MovingSoup() = default;
  virtual std::shared_ptr<const TriangleSoup> at(double time) const = 0;
};

struct RenderJob {
  int width = 0, height = 0;
  glm::dmat4 eyeFromWorld{1.0};  // V, the modelview
  glm::dmat4 clipFromEye{1.0};   // P, the projection of this pass
  DepthFormat depthFormat = DepthFormat::Z24;
  FrustumMode frustumMode = FrustumMode::Discard;
  // Set when the triangles move while the shutter is open: the pass draws motion->at(time).
  // Null: the redraw's own triangles, where they are.
  std::shared_ptr<const MovingSoup> motion = nullptr;
  double time = 0;  // the pass's time, in frames (0 unless something moves)
  // Smooth: the colours come three per triangle (vertexColors) and are interpolated; flat:
  // one per triangle.
  Shading shading = Shading::Flat;
};

// How many colours a job's triangles take: one each when flat, three when smooth.
inline std::size_t colorsPerTriangle(const RenderJob& job) { return job.shading == Shading::Smooth ? 3 : 1; }

// The triangles a pass draws: where they are at its time when they move (made now, on the
// caller's thread), else the redraw's own (not copied).
std::shared_ptr<const TriangleSoup> passSoup(const RenderJob& job, const TriangleSoup& redrawSoup);

// One sample pass: the view under the sub-pixel offset `pixelShift` and, when the lens is
// open, with the eye at dof.aperture * lensPoint (lensPoint on the unit disc).
RenderJob samplePass(const ViewParams& view, const std::optional<Camera>& camera, glm::dvec2 pixelShift,
                     glm::dvec2 lensPoint, const DepthOfField& dof, DepthFormat depthFormat, FrustumMode frustumMode);

// One job per sample pass (contract section 6): pass k renders under the projection shifted
// by the k-th sample offset (view/sample_offsets.h); one pass is an ordinary render. With a
// lens (depth of field), pass k's eye also moves to the k-th lens point times the aperture.
std::vector<RenderJob> samplePasses(const ViewParams& view, const std::optional<Camera>& camera, int samples,
                                    DepthFormat depthFormat, FrustumMode frustumMode = FrustumMode::Discard,
                                    const DepthOfField& dof = {});

struct RenderResult;

// Called with each sample pass's own result (k from 1), before averaging: for progressive
// refinement (average the first k with a SampleAccumulator) and for per-pass checks.
using PassObserver = std::function<void(int k, const RenderResult& pass)>;

struct RenderResult {
  int width = 0, height = 0;
  DepthFormat depthFormat = DepthFormat::Z24;
  std::vector<std::uint8_t> rgb;       // RGB8, top row first
  std::vector<float> depth;            // window z, top row first; 1.0 where nothing drew
  std::vector<std::uint32_t> depthZ24; // the integers, for depth format z24
  Counts counts;                       // summed over the passes
  std::vector<Counts> passCounts;      // one per sample pass
  std::string renderer;                // "zbuf", or the GL renderer and version string

  // Colour and depth at pixel (i, j) of contract section 3: j = 0 is the bottom row.
  std::uint32_t colorAt(int i, int j) const {
    const std::size_t k = 3 * (std::size_t(height - 1 - j) * std::size_t(width) + std::size_t(i));
    return std::uint32_t(rgb[k]) << 16 | std::uint32_t(rgb[k + 1]) << 8 | rgb[k + 2];
  }
  float depthAt(int i, int j) const {
    return depth[std::size_t(height - 1 - j) * std::size_t(width) + std::size_t(i)];
  }
};

}  // namespace zbuf
