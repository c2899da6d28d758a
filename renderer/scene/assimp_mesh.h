// Stage: scene. Foreign meshes (OBJ, PLY, STL, OFF, glTF, 3DS, ... whatever Assimp 5 reads)
// in, the scene model out: the file's node hierarchy (gltf_hierarchy.h) flattened, one
// poly_set object per mesh a node holds. The triangle order (docs/triangle-order.md): nodes
// depth first, children in order, each node's meshes in order, each mesh's faces in order,
// every face of 3 or more vertices triangulated by triangulate.h's rule, so the contract's
// fan and ear-clipping order holds here too, and the viewer's hierarchy draws the very same
// triangles. Points and lines count as degenerate polygons.
#pragma once

#include <string>

#include "renderer/scene/scene.h"

namespace zbuf {

// Throws SceneError naming the file and Assimp's reason.
Scene loadAssimpScene(const std::string& path);

}  // namespace zbuf
