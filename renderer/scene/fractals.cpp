// Stage: scene. See fractals.h.
#include "renderer/scene/fractals.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "renderer/scene/splitmix64.h"

namespace zbuf {

std::uint64_t terrainTriangleCount(int depth) { return 2ull << (2 * std::uint64_t(depth)); }
std::uint64_t mountainTriangleCount(int depth) { return 1ull << (2 * std::uint64_t(depth)); }

IndexedMesh diamondSquareTerrain(const FractalOptions& o) {
  const int n = 1 << o.depth, side = n + 1;
  std::vector<double> z(std::size_t(side) * std::size_t(side), 0.0);
  auto at = [&](int i, int j) -> double& { return z[std::size_t(j) * std::size_t(side) + std::size_t(i)]; };
  SplitMix64 rng{o.seed};
  double h = o.height;
  for (int step = n; step > 1; step /= 2, h *= o.roughness) {
    const int half = step / 2;
    for (int j = half; j < n; j += step)  // diamond: the centre of each square
      for (int i = half; i < n; i += step)
        at(i, j) = (at(i - half, j - half) + at(i + half, j - half) + at(i - half, j + half) + at(i + half, j + half)) / 4 +
                   h * rng.symmetricDouble();
    for (int j = 0; j <= n; j += half)  // square: the midpoints of the edges, 3 or 4 neighbours
      for (int i = (j / half) % 2 == 0 ? half : 0; i <= n; i += step) {
        double sum = 0;
        int count = 0;
        if (i >= half) sum += at(i - half, j), ++count;
        if (i + half <= n) sum += at(i + half, j), ++count;
        if (j >= half) sum += at(i, j - half), ++count;
        if (j + half <= n) sum += at(i, j + half), ++count;
        at(i, j) = sum / count + h * rng.symmetricDouble();
      }
  }
  IndexedMesh mesh;
  mesh.vertices.reserve(z.size());
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      mesh.vertices.emplace_back(float(-1.0 + 2.0 * i / n), float(-1.0 + 2.0 * j / n), float(at(i, j)));
  mesh.indices.reserve(3 * terrainTriangleCount(o.depth));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto v = [&](int a, int b) { return std::uint32_t(b * side + a); };
      mesh.addTriangle(v(i, j), v(i + 1, j), v(i + 1, j + 1));
      mesh.addTriangle(v(i, j), v(i + 1, j + 1), v(i, j + 1));
    }
  return mesh;
}

IndexedMesh fractalMountain(const FractalOptions& o) {
  struct Point {
    double x, y, z;
  };
  std::vector<Point> points{{-1, -0.8660254037844386, 0}, {1, -0.8660254037844386, 0}, {0, 0.8660254037844386, 0}};
  std::vector<std::uint32_t> tris{0, 1, 2};
  double scale = o.height;
  for (int level = 0; level < o.depth; ++level, scale *= o.roughness) {
    std::unordered_map<std::uint64_t, std::uint32_t> midpoints;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
      const auto [it, inserted] = midpoints.try_emplace(key, std::uint32_t(points.size()));
      if (inserted) {
        // The displacement from the seed and the edge alone: whichever triangle reaches the
        // edge first, it rises the same.
        SplitMix64 rng{o.seed ^ (key * 0xD1B54A32D192ED03ull)};
        rng.next();
        const Point& p = points[a];
        const Point& q = points[b];
        const double length = std::hypot(q.x - p.x, q.y - p.y, q.z - p.z);
        points.push_back({(p.x + q.x) / 2, (p.y + q.y) / 2, (p.z + q.z) / 2 + scale * length * rng.symmetricDouble()});
      }
      return it->second;
    };
    std::vector<std::uint32_t> next;
    next.reserve(4 * tris.size());
    for (std::size_t t = 0; t < tris.size(); t += 3) {
      const std::uint32_t a = tris[t], b = tris[t + 1], c = tris[t + 2];
      const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.insert(next.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
    }
    tris.swap(next);
  }
  IndexedMesh mesh;
  mesh.vertices.reserve(points.size());
  for (const Point& p : points) mesh.vertices.emplace_back(float(p.x), float(p.y), float(p.z));
  mesh.indices = std::move(tris);
  return mesh;
}

}  // namespace zbuf
