// Stage: scene. A scene name from the command line in, a Scene out: a built-in generator
// (scene/generators.h) or a file, read by the reader its extension or header names.
#pragma once

#include <stdexcept>
#include <string>

#include "renderer/scene/scene.h"

namespace zbuf {

// A user error in a scene file or name; what() is one line, "file:line: message" where
// the place is known.
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

Scene loadScene(const std::string& nameOrPath);

}  // namespace zbuf
