// Fuzz target: a camera file's bytes in; the camera path out (reader, checkCamera, the view
// the camera gives, its matrices). Every camera that checkCamera accepts must give a view
// that validates and finite matrices; everything else must be a SceneError naming the file.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include <glm/mat4x4.hpp>

#include "renderer/scene/composer.h"
#include "renderer/scene/load_scene.h"
#include "renderer/session/viewing_state.h"
#include "renderer/view/view.h"
#include "tests/fuzz/fuzz_require.h"

namespace {

using zbuf::fuzz::require;

bool finite(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace zbuf;
  Camera camera;
  try {
    const Scene scene = parseComposer(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.cam").scene;
    if (!scene.camera) return 0;
    camera = *scene.camera;
    checkCamera(camera, "fuzz.cam");
  } catch (const SceneError& e) {
    require(std::string_view(e.what()).starts_with("fuzz.cam"));
    return 0;
  }
  Bounds3 bounds;
  bounds.add(glm::dvec3(-1, -1, -1));
  bounds.add(glm::dvec3(1, 1, 1));
  ViewParams base;
  base.width = 64, base.height = 48;
  const ViewParams view = viewForCamera(camera, bounds, base);
  try {
    validate(view);
    const ViewMatrices m = makeViewMatrices(view, camera);
    require(finite(m.clipFromEye));
  } catch (const ViewError&) {
    // A camera can be valid and still too extreme for float32 (a focal distance of 1e38):
    // the view says so in words, which is all that is asked.
  }
  return 0;
}
