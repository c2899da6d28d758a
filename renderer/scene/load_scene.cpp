// Stage: scene. See load_scene.h.
#include "renderer/scene/load_scene.h"

#include <filesystem>

#include "renderer/scene/generators.h"

namespace zbuf {

Scene loadScene(const std::string& name) {
  if (isGeneratorSpec(name)) {
    try {
      return generateScene(name);
    } catch (const GeneratorError& e) {
      throw SceneError(e.what());
    }
  }
  std::error_code ec;
  if (!std::filesystem::exists(name, ec))
    throw SceneError(name + ": no such file, and not a generator (random:N, sphere:SxT, grid:NxM)");
  throw SceneError(name + ": unknown scene format");
}

}  // namespace zbuf
