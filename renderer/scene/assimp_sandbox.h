// Stage: scene. For the readers that run Assimp (assimp_mesh.cpp, gltf_hierarchy.cpp): a
// foreign file's path in, its node tree (serializeSceneGraph's bytes) out, read by the import
// helper zbuf-import in a process of its own, with caps on its memory and processor time, so
// that a file that makes Assimp allocate without bound, crash or spin never takes the user's
// process with it.
//
// A new process, not a fork of this one: the viewer and the CLI import from a worker thread
// while other threads render, and a forked child inherits whatever locks those threads held
// at the fork with no thread left to release them (CI saw a 0.1 s glTF import stay stuck
// until its 12 s alarm, in the viewer's tests). The helper is found as the modules are
// (io/module_loader.h): beside an installed program, else in the build tree.
#pragma once

#include <cstdint>
#include <string>

namespace zbuf {

// Throws SceneError naming `path`: the importer's own error, its crash, the memory cap, the
// time limit. Without the helper (a program copied away from its installation) the import
// runs in a forked child as a last resort.
std::string importInSandbox(const std::string& path);

// The helper's full path, or empty when it cannot be found (so the fork fallback is in use).
std::string importHelperPath();

// The caps for a file of `fileBytes` bytes: the memory Assimp may use beyond what the
// process maps at its start, and the processor time it may take.
std::uint64_t importMemoryAllowance(std::uintmax_t fileBytes);
unsigned importCpuSeconds(std::uintmax_t fileBytes);

}  // namespace zbuf
