// Every file of Debian's assimp-testmodels (real meshes, bad ones too) either loads or is
// refused with a SceneError naming it: never a crash, a hang or an exhausted machine.
#include <catch2/catch.hpp>

#include <filesystem>
#include <map>

#include "renderer/scene/assimp_mesh.h"
#include "renderer/scene/load_scene.h"
#include "renderer/scene/triangulate.h"

namespace fs = std::filesystem;
using namespace zbuf;

TEST_CASE("every assimp test model loads or fails with a clear error", "[scene][assimp]") {
  const fs::path root = "/usr/share/assimp/models";
  if (!fs::is_directory(root)) {
    WARN("skipped: assimp-testmodels is not installed: nothing to check");
    return;
  }
  std::map<std::string, std::pair<int, int>> perFolder;  // loaded, refused
  std::uint64_t triangles = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    const std::string path = entry.path().string();
    const std::string folder = fs::relative(entry.path(), root).begin()->string();
    try {
      LoadOptions options;
      options.foreignMeshes = loadAssimpScene;
      const Scene scene = loadScene(path, options);
      triangles += triangulate(scene).input;
      ++perFolder[folder].first;
    } catch (const SceneError& e) {
      CAPTURE(path);
      CHECK(std::string(e.what()).starts_with(path));
      ++perFolder[folder].second;
    }
  }
  int loaded = 0;
  for (const auto& [folder, counts] : perFolder) loaded += counts.first;
  CHECK(loaded > 200);
  CHECK(perFolder["invalid"].second > 0);
  INFO(loaded << " files loaded, " << triangles << " triangles");
}
