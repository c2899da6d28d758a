// Stage: scene. For the readers that run Assimp (assimp_mesh.cpp, gltf_hierarchy.cpp):
// a unit of import work in, its result bytes out, computed in a child process with an
// address-space cap and an alarm, so that a file that makes Assimp allocate without bound,
// crash or spin never takes the user's process with it.
#pragma once

#include <functional>
#include <string>

namespace zbuf {

// work() runs in the child (in this process if fork or pipe fail); its exceptions, a crash,
// the memory cap and the alarm come back as SceneError naming `path`.
std::string runImporterSandboxed(const std::string& path, const std::function<std::string()>& work);

}  // namespace zbuf
