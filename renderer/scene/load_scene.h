// Stage: scene. A scene name from the command line in, a Scene out: a built-in generator
// (scene/generators.h), a Composer file (recognized by its header, whatever its
// extension), or a foreign mesh through the loader the caller plugs in (Assimp, see
// scene/assimp_mesh.h), so that the core needs no Assimp.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "renderer/scene/composer.h"
#include "renderer/scene/limits.h"
#include "renderer/scene/scene.h"

namespace zbuf {

// A user error in a scene file or name; what() is one line, "file:line:col: message" or
// "file: byte N: message" where the place is known.
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct LoadOptions {
  BinaryLayout legacyLayout = kLegacyLayout;               // for binary files older than 2.1
  std::function<Scene(const std::string&)> foreignMeshes;  // for files that are not Composer
  std::uint64_t maxFileBytes = kDefaultMaxFileBytes;       // see limits.h
  std::uint64_t maxTriangles = kDefaultMaxTriangles;       // for generators (see limits.h)
};

Scene loadScene(const std::string& nameOrPath, const LoadOptions& options = {});

// What loadScene read, and how: `file` holds the scene, and for a Composer file its version,
// encoding and layout.
enum class SceneSourceKind { Generator, Composer, ForeignMesh };
struct LoadedSource {
  SceneSourceKind kind = SceneSourceKind::Generator;
  ComposerFile file;
};
LoadedSource readSceneSource(const std::string& nameOrPath, const LoadOptions& options = {});

// True when the path's extension, in any case, is `wanted` (".sc", ".bpt", ...).
bool hasExtension(const std::string& path, std::string_view wanted);

// A file is read as Composer when it starts with "Composer format", or its extension is
// .sc or .cam (so that a broken header gets the header message, not a mesh loader's).
bool isComposerName(const std::string& path, std::string_view head);

}  // namespace zbuf
