// Fuzz target: Composer bytes (ASCII or binary, any version) in; the reader, triangulation
// and both writers exercised. Properties checked on every input the reader accepts: the
// triangulation makes triangleCount() triangles, and ASCII and binary round trips give the
// scene back (names byte for byte, numbers bit for bit).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "renderer/scene/composer.h"
#include "renderer/scene/load_scene.h"
#include "renderer/scene/triangulate.h"
#include "tests/fuzz/fuzz_require.h"

using zbuf::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace zbuf;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // The first byte picks the layout assumed for files older than 2.1, as --binary-layout does.
  static const BinaryLayout layouts[] = {{true, 4}, {false, 4}, {true, 8}, {false, 8}};
  const BinaryLayout legacy = layouts[size > 0 ? data[0] % 4 : 0];
  ComposerFile file;
  try {
    file = parseComposer(bytes, "fuzz.sc", legacy);
  } catch (const SceneError&) {
    return 0;
  }
  TessellationOptions tess{8, 4, 2'000'000};
  try {
    const TriangleSoup soup = triangulate(file.scene, tess);
    require(soup.input == triangleCount(file.scene, tess));
  } catch (const TriangleBudgetError&) {
    require(triangleCount(file.scene, tess) > tess.maxTriangles);
  }
  const ComposerFile ascii = parseComposer(writeComposerAscii(file.scene), "round-trip.sc");
  const ComposerFile binary = parseComposer(writeComposerBinary(file.scene), "round-trip.sc");
  // A 32-bit layout either holds every value or says which one it cannot hold.
  try {
    const ComposerFile narrow = parseComposer(writeComposerBinary(file.scene, {true, 4}), "round-trip.sc");
    require(writeComposerBinary(narrow.scene) == writeComposerBinary(file.scene));
  } catch (const SceneError& e) {
    require(std::string_view(e.what()).find("does not fit in the 32-bit longs of be32") != std::string_view::npos);
  }
  require(ascii.scene.objects.size() == file.scene.objects.size());
  require(binary.scene.objects.size() == file.scene.objects.size());
  for (std::size_t i = 0; i < file.scene.objects.size(); ++i) {
    require(ascii.scene.objects[i].name == file.scene.objects[i].name);
    require(binary.scene.objects[i].name == file.scene.objects[i].name);
  }
  require(writeComposerAscii(ascii.scene) == writeComposerAscii(file.scene));
  require(writeComposerBinary(binary.scene) == writeComposerBinary(file.scene));
  return 0;
}
