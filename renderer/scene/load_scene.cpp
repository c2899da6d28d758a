// Stage: scene. See load_scene.h.
#include "renderer/scene/load_scene.h"

#include <cctype>
#include <filesystem>
#include <fstream>

#include "renderer/scene/composer.h"
#include "renderer/scene/generators.h"

namespace zbuf {

bool isComposerPath(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[16] = {};
  in.read(head, sizeof head);
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  // A .sc or .cam file is a Composer file even with a broken header, so that the header
  // message, not a foreign-mesh loader's, is what the user sees.
  return isComposerData(std::string_view(head, static_cast<std::size_t>(in.gcount()))) || ext == ".sc" ||
         ext == ".cam";
}

Scene loadScene(const std::string& name, const LoadOptions& options) {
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
  if (std::filesystem::is_directory(name, ec)) throw SceneError(name + ": is a directory");
  if (isComposerPath(name)) return readComposerFile(name, options.legacyLayout).scene;
  if (std::filesystem::file_size(name, ec) == 0 && !ec) throw SceneError(name + ": the file is empty");
  if (options.foreignMeshes) return options.foreignMeshes(name);
  throw SceneError(name + ":1:1: not a Composer file (it does not start with 'Composer format')");
}

}  // namespace zbuf
