// Stage: scene. Parameters in, closed tessellated quadrics out (IndexedMesh): every one is
// a surface of revolution about the z axis, built by revolving a profile, so every edge is
// shared by two triangles that run it in opposite directions and the front faces point
// outward (back-face culling is right from every side). Vertices on the axis are single
// points (poles); the seam at longitude 0 reuses its vertices, so nothing cracks.
#pragma once

#include <cstdint>

#include "renderer/scene/indexed_mesh.h"

namespace zbuf {

// A point of a profile in the (rho, z) half plane, rho >= 0 the distance from the z axis.
struct ProfilePoint {
  double rho, z;
};

// Revolves `profile` about z in `slices` steps of longitude (counter-clockwise seen from +z).
// The outward normal is the profile's direction turned a quarter turn counter-clockwise in
// the (rho, z) plane: a profile runs from the top (+z) down the outside, as a sphere's runs
// from the north pole to the south one. closed: the last point joins the first (a torus).
// A point with rho == 0 is a pole: one vertex, and its bands are fans.
IndexedMesh revolve(const std::vector<ProfilePoint>& profile, int slices, bool closed = false);

// The triangles revolve() will make (for the budget check, before anything is built).
std::uint64_t revolveTriangleCount(const std::vector<ProfilePoint>& profile, int slices, bool closed = false);

// Semi-axes a, b, c along x, y, z; `stacks` bands from pole to pole.
std::vector<ProfilePoint> ellipsoidProfile(int stacks);  // the unit sphere's; scale after
// Radius r, height h along z, centred on the origin, flat caps; `stacks` bands on the side.
std::vector<ProfilePoint> cylinderProfile(double r, double h, int stacks);
// Base radius r at z = -h/2, apex at +h/2, flat base; `stacks` bands on the slant.
std::vector<ProfilePoint> coneProfile(double r, double h, int stacks);
// z = h (rho / r)^2 - h/2 from the vertex up to the rim at rho = r, closed by a flat lid.
std::vector<ProfilePoint> paraboloidProfile(double r, double h, int stacks);
// Tube of radius minor around the circle of radius major in the xy plane: closed profile.
std::vector<ProfilePoint> torusProfile(double major, double minor, int stacks);

}  // namespace zbuf
