// Stage: scene. Files with a transformation hierarchy in and out through Assimp:
// loadHierarchy reads any file Assimp reads keeping its node tree (glTF 2.0 above all;
// Composer files load as a flat hierarchy), saveGltf writes glTF 2.0 (.gltf with its .bin,
// or one .glb) that Blender and other tools open, and savePly writes PLY with vertex colours. Kept: nodes (names, order), their
// transforms (translation, rotation, scale), meshes (polygons, positions) and each mesh's
// base colour. Left out: cameras and lights (zbuf's camera is the view's; the shaded mode's
// light comes from the scene or --light), textures, normals, skins, animations, morph targets
// and extensions. docs/hierarchy.md says more.
#pragma once

#include <string>

#include "renderer/scene/scene_graph.h"

namespace zbuf {

// Throws SceneError naming the file. Composer files become a flat hierarchy; everything else
// goes to importAssimpHierarchy.
SceneGraph loadHierarchy(const std::string& path);

// Assimp's node tree, read by the import helper in a process of its own (assimp_sandbox.h):
// nodes depth first, children in order, each node's transform decomposed into translation,
// rotation and scale (glTF forbids shear; another format's sheared node matrix is taken as
// its decomposition).
SceneGraph importAssimpHierarchy(const std::string& path);

// True for a .gltf or .glb file name (any case): the names saveGltf writes.
bool isGltfName(const std::string& path);

// Throws SceneError naming the file. Spheres are written as their tessellation at
// slices x stacks. The file is written beside its target and renamed over it, so a failed
// save leaves the old file as it was.
void saveGltf(const SceneGraph& graph, const std::string& path, int sphereSlices = 32, int sphereStacks = 16);

// The same for a .ply file (ASCII, or binary little-endian): every object's triangles in world
// space; when any object has materials per vertex (painted ones: docs/editing.md), every
// vertex with its colour in 8 bits per channel (an unpainted object's: its material's).
// Throws SceneError naming the file.
void savePly(const SceneGraph& graph, const std::string& path, bool binary = false, int sphereSlices = 32,
             int sphereStacks = 16);

}  // namespace zbuf
