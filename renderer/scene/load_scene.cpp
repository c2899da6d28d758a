// Stage: scene. See load_scene.h.
#include "renderer/scene/load_scene.h"

#include <cctype>
#include <filesystem>

#include "renderer/scene/composer.h"
#include "renderer/scene/generators.h"
#include "renderer/scene/scene_file.h"

namespace zbuf {

bool hasExtension(const std::string& path, std::string_view wanted) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == wanted;
}

bool isComposerName(const std::string& path, std::string_view head) {
  return isComposerData(head) || hasExtension(path, ".sc") || hasExtension(path, ".cam");
}

LoadedSource readSceneSource(const std::string& name, const LoadOptions& options) {
  LoadedSource out;
  if (isGeneratorSpec(name)) {
    try {
      out.file.scene = generateScene(name, options.maxTriangles);
    } catch (const GeneratorError& e) {
      throw SceneError(e.what());
    }
    return out;
  }
  std::error_code ec;
  if (!std::filesystem::exists(name, ec))
    throw SceneError(name + ": no such file, and not a generator (random:N, sphere:SxT, grid:NxM, teapot:N, ...: "
                            "docs/primitives.md)");
  if (hasExtension(name, ".bpt")) {  // Bezier patches (docs/patch-format.md), 8x8 segments each
    try {
      out.file.scene = generateScene("bezier:8:" + name, options.maxTriangles);
    } catch (const GeneratorError& e) {
      throw SceneError(e.what());
    }
    return out;
  }
  // One open, one read of the head: a pipe cannot be read twice, and a header is checked
  // before the rest of the file is read.
  SceneFile file(name, options.maxFileBytes);
  if (isComposerName(name, file.head())) {
    out.kind = SceneSourceKind::Composer;
    out.file = readComposerFile(file, options.legacyLayout);
    return out;
  }
  if (file.empty()) throw SceneError(name + ": the file is empty");
  if (!file.regular())
    throw SceneError(name + ":1:1: not a Composer file (it does not start with 'Composer format'), and other mesh "
                            "formats are read from regular files only, not from a pipe or device");
  if (!options.foreignMeshes)
    throw SceneError(name + ":1:1: not a Composer file (it does not start with 'Composer format')");
  file.checkSize();
  out.kind = SceneSourceKind::ForeignMesh;
  out.file.scene = options.foreignMeshes(name);
  return out;
}

Scene loadScene(const std::string& name, const LoadOptions& options) {
  return readSceneSource(name, options).file.scene;
}

}  // namespace zbuf
