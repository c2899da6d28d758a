// Stage: scene. Assimp meshes to the scene model. See assimp_mesh.h.
#include "renderer/scene/assimp_mesh.h"

#include "renderer/scene/gltf_hierarchy.h"

namespace zbuf {

Scene loadAssimpScene(const std::string& path) { return flatten(importAssimpHierarchy(path)).scene; }

}  // namespace zbuf
