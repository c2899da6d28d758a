// Stage: scene. Seeded fractal surfaces out (IndexedMesh, front faces up, +z): a
// midpoint-displacement (diamond-square) terrain and the fractal subdivision of a triangle
// into a mountain. Both draw their numbers from SplitMix64, so a seed gives the same
// surface on every platform and compiler.
#pragma once

#include <cstdint>

#include "renderer/scene/indexed_mesh.h"

namespace zbuf {

struct FractalOptions {
  std::uint64_t seed = 1;
  int depth = 7;            // terrain: (2^depth + 1)^2 heights; mountain: 4^depth triangles
  double roughness = 0.5;   // each level's displacement is the previous one's times this
  double height = 0.5;      // the first level's displacement
};

// Heights over [-1, 1]^2 in the xy plane: the four corners start at 0; each level sets the
// squares' centres (diamond step) then the edges' midpoints (square step) to the mean of
// their neighbours plus a uniform displacement in [-h, h), h shrinking by `roughness`.
// 2 * 4^depth triangles.
IndexedMesh diamondSquareTerrain(const FractalOptions& options);
std::uint64_t terrainTriangleCount(int depth);

// The triangle (-1, -0.866, 0), (1, -0.866, 0), (0, 0.866, 0) split into four at its edges'
// midpoints, depth times; each new midpoint rises by a displacement drawn from the seed and
// the midpoint's two end vertices (so the two triangles sharing an edge move it the same way
// and nothing cracks), scaled by the edge's length and `roughness` per level.
IndexedMesh fractalMountain(const FractalOptions& options);
std::uint64_t mountainTriangleCount(int depth);

}  // namespace zbuf
