// Stage: scene. Assimp run in this process: a foreign file's path in, its node tree out
// (gltf_hierarchy.h says what is kept). Only the import helper (zbuf-import, which runs it in
// a process of its own) and the sandbox's fallback call this: a file can make Assimp allocate
// without bound, crash or spin, so a user's program reads foreign files through
// importAssimpHierarchy (gltf_hierarchy.h), never through this.
#pragma once

#include <cstdint>
#include <string>

#include "renderer/scene/scene_graph.h"

namespace zbuf {

// Throws SceneError naming the file and Assimp's reason, std::bad_alloc when Assimp ran out.
SceneGraph importAssimpHierarchyInProcess(const std::string& path);

// The import's report, as the helper writes it to its parent: 'S' and the graph
// (serializeSceneGraph), or 'E' and the error message. Never throws.
std::string importReport(const std::string& path);

// Caps this process (the helper, or the fork fallback's child) before it imports: its address
// space at what it maps now plus `memoryAllowance` bytes (except under AddressSanitizer, whose
// shadow memory needs terabytes of address space; the parent watches resident memory there),
// and its processor time at `cpuSeconds` (SIGXCPU ends it).
void limitImportProcess(std::uint64_t memoryAllowance, unsigned cpuSeconds);

// The address space and resident memory of a process in bytes (zeros when unreadable).
struct MemoryUse {
  std::uint64_t virtualBytes = 0, residentBytes = 0;
};
MemoryUse memoryUse(int pid);

}  // namespace zbuf
