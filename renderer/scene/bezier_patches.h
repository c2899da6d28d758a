// Stage: scene. Bicubic Bezier patches: a patch file's text in (docs/patch-format.md, the
// layout of Newell's teapot data), a welded, consistently wound IndexedMesh out, by fixed
// or flatness-driven (adaptive) subdivision. The Utah teapot's data is bundled
// (examples/teapot.bpt, compiled in).
//
// Why the tessellation is crack-free: two patches that share an edge share its four control
// points; an edge is sampled with one resolution, agreed across every patch that uses it
// (raised to a fixed point), and its points come from the one curve evaluated in one
// canonical direction, so both patches compute the same bits and the welded mesh has no
// T-junctions or gaps along patch boundaries.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/scene/indexed_mesh.h"

namespace zbuf {

struct BezierPatches {
  std::vector<glm::dvec3> points;
  // Per patch 16 zero-based indices into points, row by row: control point (r, c) at 4 r + c,
  // r along the patch's u, c along v. Front faces are those where dv x du points out.
  std::vector<std::array<std::uint32_t, 16>> patches;
};

// Throws SceneError ("NAME:LINE:COL: expected ..., found '...'") on malformed text.
BezierPatches parseBezierPatches(std::string_view text, const std::string& name);
BezierPatches teapotPatches();

struct PatchTessellation {
  int segments = 8;        // fixed: segments x segments quads per patch
  double flatness = 0;     // > 0: adaptive; each patch direction gets the fewest segments whose
                           // polyline stays within this distance of the surface (the bound
                           // 3/4 max |P[i] - 2 P[i+1] + P[i+2]| / n^2), at most 256
};

// Segments per patch along u and v, after the shared-edge agreement.
std::vector<std::array<int, 2>> patchResolutions(const BezierPatches& patches, const PatchTessellation& how);
std::uint64_t patchTriangleCount(const std::vector<std::array<int, 2>>& resolutions);

// Triangles whose corners weld to one vertex (a patch edge collapsed to a point, as at the
// teapot's lid and bottom) are left out: they have no area.
IndexedMesh tessellatePatches(const BezierPatches& patches, const std::vector<std::array<int, 2>>& resolutions);

}  // namespace zbuf
