// Stage: scene. Foreign meshes (OBJ, PLY, STL, OFF, glTF, 3DS, ... whatever Assimp 5 reads)
// in, the scene model out: one poly_set object per mesh. The triangle order
// (docs/triangle-order.md): the meshes in the order Assimp gives them after
// aiProcess_PreTransformVertices (node transforms baked in), each mesh's faces in order,
// every face of 3 or more vertices triangulated by triangulate.h's rule, so the contract's
// fan and ear-clipping order holds here too. Points and lines count as degenerate polygons.
#pragma once

#include <string>

#include "renderer/scene/scene.h"

namespace zbuf {

// Throws SceneError naming the file and Assimp's reason.
Scene loadAssimpScene(const std::string& path);

}  // namespace zbuf
