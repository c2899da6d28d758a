// Fuzz target: a foreign mesh file in, through our Assimp wrapper (scene/assimp_mesh.h: the
// import runs in a child with a memory cap and an alarm). The first byte picks the file's
// extension, so that every importer Assimp picks by extension is reached. Property: the
// wrapper returns a scene or throws a SceneError that names the file; it never crashes or
// hangs the caller, whatever the importer does.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

#include "renderer/scene/assimp_mesh.h"
#include "renderer/scene/load_scene.h"
#include "renderer/scene/triangulate.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace zbuf;
  if (size < 1) return 0;
  static const char* extensions[] = {".obj", ".off", ".ply", ".stl", ".3ds", ".dae", ".x",   ".ac",
                                     ".ase", ".nff", ".raw", ".smd", ".gltf", ".glb", ".md2", ".lwo"};
  const std::string path = "/tmp/zbuf-fuzz-assimp-" + std::to_string(::getpid()) + extensions[data[0] % 16];
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data) + 1, std::streamsize(size - 1));
  LoadOptions options;
  options.foreignMeshes = loadAssimpScene;
  try {
    const Scene scene = loadScene(path, options);
    (void)triangulate(scene, {8, 4, 2'000'000});
  } catch (const SceneError& e) {
    if (!std::string_view(e.what()).starts_with(path)) std::abort();
  } catch (const TriangleBudgetError&) {
  }
  std::remove(path.c_str());
  return 0;
}
