// Fuzz target: the render entry point. 40 bytes of view (nine float32 sliders, canvas,
// samples, mode flags) then a scene (Composer bytes, or a generator spec) in; a render out,
// through the same viewing state the CLI and the viewer drive. Properties: a view the state
// accepts renders without a crash, every triangle is counted in exactly one outcome, and
// no more fragments are written than tested.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string_view>

#include "renderer/render/software_renderer.h"
#include "renderer/scene/composer.h"
#include "renderer/scene/generators.h"
#include "renderer/scene/load_scene.h"
#include "renderer/session/viewing_state.h"
#include "tests/fuzz/fuzz_require.h"

namespace {

using zbuf::fuzz::require;

constexpr std::size_t kViewBytes = 40;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace zbuf;
  if (size < kViewBytes) return 0;
  float sliders[9];
  std::memcpy(sliders, data, sizeof sliders);
  const int width = 1 + data[36] % 64, height = 1 + data[37] % 64, samples = 1 + data[38] % 4;
  const std::uint8_t flags = data[39];
  const std::string_view rest(reinterpret_cast<const char*>(data) + kViewBytes, size - kViewBytes);

  auto loaded = std::make_shared<LoadedScene>();
  loaded->settings.sphereSlices = 6, loaded->settings.sphereStacks = 3;
  loaded->settings.maxTriangles = 20'000;
  try {
    loaded->scene = isGeneratorSpec(rest) ? generateScene(rest, loaded->settings.maxTriangles)
                                          : parseComposer(rest, "fuzz.sc").scene;
    if (loaded->scene.camera) checkCamera(*loaded->scene.camera, "fuzz.sc");
    loaded->soup = triangulate(loaded->scene, loaded->settings.tessellation());
  } catch (const SceneError&) {
    return 0;
  } catch (const GeneratorError&) {
    return 0;
  } catch (const TriangleBudgetError&) {
    return 0;
  }
  loaded->origins = TriangleOrigins(loaded->scene, loaded->settings.tessellation());

  ViewingState state;
  RenderRequest request;
  try {
    state.setCanvasSize(width, height);
    state.setSamples(samples);
    state.setFrustumMode(flags & 1 ? FrustumMode::Clip : FrustumMode::Discard);
    state.setDepthFormat(flags & 2 ? DepthFormat::F32 : DepthFormat::Z24);
    ProjectionParams projection;
    projection.kind = static_cast<Projection>((flags >> 2) % 4);
    state.setProjection(projection);
    state.setScene(loaded);
    ViewParams v = state.view();
    if (flags & 16) {  // otherwise the view the scene's camera (or the default) gives
      v.d1 = sliders[0], v.d2 = sliders[1], v.fov = sliders[2];
      v.rx = sliders[3], v.ry = sliders[4], v.rz = sliders[5];
      v.tx = sliders[6], v.ty = sliders[7], v.tz = sliders[8];
    }
    state.setView(v);
    request = state.request();
  } catch (const ViewError&) {
    return 0;
  }
  SoftwareRenderer renderer(flags & 32 ? 2 : 1);
  const Counts& c = renderer.redraw(loaded->soup, *request.colorTable, request.passes);
  const std::uint64_t passes = request.passes.size();
  require(c.input == passes * loaded->soup.input);
  require(c.degenerate3d + c.outside + c.backfacing + c.degenerate2d + c.rasterized == c.input);
  require(c.fragmentsWritten <= c.fragmentsTested);
  require(renderer.rgb().size() == std::size_t(width) * height * 3);
  return 0;
}
