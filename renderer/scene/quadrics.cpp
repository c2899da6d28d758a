// Stage: scene. See quadrics.h.
#include "renderer/scene/quadrics.h"

#include <cmath>
#include <numbers>

namespace zbuf {
namespace {

bool onAxis(const ProfilePoint& p) { return p.rho == 0; }

}  // namespace

std::uint64_t revolveTriangleCount(const std::vector<ProfilePoint>& profile, int slices, bool closed) {
  const std::size_t n = profile.size();
  const std::size_t bands = closed ? n : n - 1;
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < bands; ++i) {
    const bool a = onAxis(profile[i]), b = onAxis(profile[(i + 1) % n]);
    if (!a || !b) total += std::uint64_t(slices) * ((a || b) ? 1 : 2);
  }
  return total;
}

IndexedMesh revolve(const std::vector<ProfilePoint>& profile, int slices, bool closed) {
  IndexedMesh mesh;
  const std::size_t n = profile.size();
  // ring[i][j]: the vertex of profile point i at longitude j; a pole has one vertex.
  std::vector<std::vector<std::uint32_t>> ring(n);
  for (std::size_t i = 0; i < n; ++i) {
    const ProfilePoint& p = profile[i];
    if (onAxis(p)) {
      ring[i].assign(std::size_t(slices), mesh.addVertex(glm::vec3(0.0f, 0.0f, float(p.z))));
      continue;
    }
    for (int j = 0; j < slices; ++j) {
      const double phi = 2 * std::numbers::pi * j / slices;
      ring[i].push_back(mesh.addVertex(glm::vec3(float(p.rho * std::cos(phi)), float(p.rho * std::sin(phi)), float(p.z))));
    }
  }
  const std::size_t bands = closed ? n : n - 1;
  mesh.indices.reserve(3 * revolveTriangleCount(profile, slices, closed));
  for (std::size_t i = 0; i < bands; ++i) {
    const std::size_t k = (i + 1) % n;
    const bool topPole = onAxis(profile[i]), bottomPole = onAxis(profile[k]);
    if (topPole && bottomPole) continue;  // a segment along the axis sweeps nothing
    for (int j = 0; j < slices; ++j) {
      const std::size_t j1 = std::size_t((j + 1) % slices);
      // The quad a = (i, j), b = (k, j), c = (k, j + 1), d = (i, j + 1), as the sphere's.
      const std::uint32_t a = ring[i][std::size_t(j)], b = ring[k][std::size_t(j)], c = ring[k][j1], d = ring[i][j1];
      if (topPole) {
        mesh.addTriangle(a, b, c);
      } else if (bottomPole) {
        mesh.addTriangle(a, b, d);
      } else {
        mesh.addTriangle(a, b, c);
        mesh.addTriangle(a, c, d);
      }
    }
  }
  return mesh;
}

std::vector<ProfilePoint> ellipsoidProfile(int stacks) {
  std::vector<ProfilePoint> p;
  for (int i = 0; i <= stacks; ++i) {
    const double theta = std::numbers::pi * i / stacks;
    // The poles exactly on the axis (sin(pi) is not 0 in floating point).
    p.push_back({i == 0 || i == stacks ? 0.0 : std::sin(theta), i == 0 ? 1.0 : i == stacks ? -1.0 : std::cos(theta)});
  }
  return p;
}

std::vector<ProfilePoint> cylinderProfile(double r, double h, int stacks) {
  std::vector<ProfilePoint> p{{0, h / 2}};
  for (int i = 0; i <= stacks; ++i) p.push_back({r, h / 2 - h * i / stacks});
  p.push_back({0, -h / 2});
  return p;
}

std::vector<ProfilePoint> coneProfile(double r, double h, int stacks) {
  std::vector<ProfilePoint> p{{0, h / 2}};
  for (int i = 1; i <= stacks; ++i) p.push_back({r * i / stacks, h / 2 - h * i / stacks});
  p.push_back({0, -h / 2});
  return p;
}

std::vector<ProfilePoint> paraboloidProfile(double r, double h, int stacks) {
  std::vector<ProfilePoint> p{{0, h / 2}};
  for (int i = stacks; i >= 1; --i) {
    const double t = double(i) / stacks;  // rho / r, from the rim down to the vertex
    p.push_back({r * t, h * t * t - h / 2});
  }
  p.push_back({0, -h / 2});
  return p;
}

std::vector<ProfilePoint> torusProfile(double major, double minor, int stacks) {
  std::vector<ProfilePoint> p;
  for (int i = 0; i < stacks; ++i) {
    // From the top of the tube, clockwise in the (rho, z) plane: outward is then on the left.
    const double t = 2 * std::numbers::pi * i / stacks;
    p.push_back({major + minor * std::sin(t), minor * std::cos(t)});
  }
  return p;
}

}  // namespace zbuf
