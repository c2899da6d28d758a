// Fuzz target: a Bezier patch file's bytes in (docs/patch-format.md); the patch path out:
// the reader, the resolutions (fixed and adaptive, the first byte picks the tolerance), the
// budget, the tessellation and the edge walk. Every file is a BezierPatches or a SceneError
// naming the file at a line and column; a tessellation has as many triangles as counted at
// most, and indices inside its vertices.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "renderer/scene/bezier_patches.h"
#include "renderer/scene/indexed_mesh.h"
#include "renderer/scene/load_scene.h"
#include "tests/fuzz/fuzz_require.h"

using zbuf::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace zbuf;
  if (size < 1) return 0;
  const double tolerances[4] = {0, 0.1, 0.01, 1e-4};
  PatchTessellation how;
  how.segments = 1 + data[0] % 8;
  how.flatness = tolerances[(data[0] >> 3) % 4];
  BezierPatches set;
  try {
    set = parseBezierPatches(std::string_view(reinterpret_cast<const char*>(data + 1), size - 1), "fuzz.bpt");
  } catch (const SceneError& e) {
    require(std::string_view(e.what()).starts_with("fuzz.bpt:"));
    return 0;
  }
  require(!set.patches.empty());
  for (const auto& p : set.patches)
    for (std::uint32_t i : p) require(i < set.points.size());
  const auto resolutions = patchResolutions(set, how);
  require(resolutions.size() == set.patches.size());
  for (const auto& r : resolutions) require(r[0] >= 1 && r[1] >= 1 && r[0] <= 256 && r[1] <= 256);
  const std::uint64_t count = patchTriangleCount(resolutions);
  if (count > 200000) return 0;  // the generator refuses it against the budget before building
  const IndexedMesh mesh = tessellatePatches(set, resolutions);
  require(mesh.triangleCount() <= count);
  for (std::uint32_t i : mesh.indices) require(i < mesh.vertices.size());
  (void)checkEdges(mesh);
  return 0;
}
