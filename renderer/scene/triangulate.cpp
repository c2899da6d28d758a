// Stage: scene. See triangulate.h.
#include "renderer/scene/triangulate.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace zbuf {
namespace {

// The polygon projected on the plane of its dominant Newell-normal axis, oriented so that
// the polygon's own winding is counter-clockwise there when its normal points up.
std::vector<glm::dvec2> projectPolygon(const std::vector<glm::vec3>& poly) {
  glm::dvec3 normal(0);
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const glm::dvec3 a = poly[i], b = poly[(i + 1) % poly.size()];
    normal += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x),
                         (a.x - b.x) * (a.y + b.y));
  }
  const glm::dvec3 an = glm::abs(normal);
  int drop = an.x > an.y ? (an.x > an.z ? 0 : 2) : (an.y > an.z ? 1 : 2);
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  const double flip = normal[drop] < 0 ? -1.0 : 1.0;
  std::vector<glm::dvec2> out;
  out.reserve(poly.size());
  for (const glm::vec3& p : poly) out.push_back({double(p[u]), flip * double(p[v])});
  return out;
}

double cross2(const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

bool isConvex(const std::vector<glm::dvec2>& p) {
  const std::size_t k = p.size();
  for (std::size_t i = 0; i < k; ++i)
    if (cross2(p[i], p[(i + 1) % k], p[(i + 2) % k]) < 0) return false;
  return true;
}

bool insideTriangle(const glm::dvec2& q, const glm::dvec2& a, const glm::dvec2& b,
                    const glm::dvec2& c) {
  return cross2(a, b, q) >= 0 && cross2(b, c, q) >= 0 && cross2(c, a, q) >= 0;
}

// Ear clipping, deterministic: scan the remaining vertices from the first; the first
// vertex whose corner (prev, i, next) turns left and holds no other remaining vertex is
// cut off as the triangle (prev, i, next), and the scan starts again from the first. When
// no ear exists (a self-intersecting or degenerate outline), the rest is emitted as a fan
// from its first remaining vertex, so the count stays k-2.
std::vector<std::uint32_t> earClip(const std::vector<glm::dvec2>& p) {
  std::vector<std::uint32_t> remaining(p.size()), out;
  for (std::uint32_t i = 0; i < p.size(); ++i) remaining[i] = i;
  while (remaining.size() > 3) {
    const std::size_t m = remaining.size();
    bool cut = false;
    for (std::size_t i = 0; i < m && !cut; ++i) {
      const std::uint32_t a = remaining[(i + m - 1) % m], b = remaining[i],
                          c = remaining[(i + 1) % m];
      if (cross2(p[a], p[b], p[c]) <= 0) continue;
      bool empty = true;
      for (std::uint32_t r : remaining)
        if (r != a && r != b && r != c && insideTriangle(p[r], p[a], p[b], p[c])) {
          empty = false;
          break;
        }
      if (!empty) continue;
      out.insert(out.end(), {a, b, c});
      remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(i));
      cut = true;
    }
    if (!cut) break;
  }
  for (std::size_t j = 1; j + 1 < remaining.size(); ++j)
    out.insert(out.end(), {remaining[0], remaining[j], remaining[j + 1]});
  return out;
}

}  // namespace

std::uint32_t packRgb(const glm::vec3& c) {
  auto channel = [](float v) {
    const float clamped = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
    return static_cast<std::uint32_t>(std::lround(clamped * 255.0f));
  };
  return channel(c.r) << 16 | channel(c.g) << 8 | channel(c.b);
}

std::vector<std::uint32_t> triangulatePolygon(const std::vector<glm::vec3>& polygon) {
  std::vector<std::uint32_t> out;
  if (polygon.size() < 3) return out;
  if (polygon.size() > 3) {
    const std::vector<glm::dvec2> projected = projectPolygon(polygon);
    if (!isConvex(projected)) return earClip(projected);
  }
  for (std::uint32_t j = 1; j + 1 < polygon.size(); ++j) out.insert(out.end(), {0, j, j + 1});
  return out;
}

std::vector<glm::vec3> tessellateSphere(const Sphere& s, int slices, int stacks) {
  slices = std::max(slices, 3);
  stacks = std::max(stacks, 2);
  // Longitude `slices` is longitude 0 again, and each pole is one point, so that the
  // seam and the poles are watertight (sin(pi) is not 0 in floating point).
  auto point = [&](int i, int j) {
    const double theta = std::numbers::pi * i / stacks;                // from the +z pole
    const double phi = 2 * std::numbers::pi * (j % slices) / slices;  // longitude
    const bool pole = i == 0 || i == stacks;
    const double x = pole ? 0.0 : std::sin(theta) * std::cos(phi),
                 y = pole ? 0.0 : std::sin(theta) * std::sin(phi), z = i == 0 ? 1.0 : i == stacks ? -1.0 : std::cos(theta);
    const glm::dvec3 p = glm::dvec3(s.origin) +
                         double(s.radius) * (x * double(s.xlength) * glm::dvec3(s.xaxis) +
                                             y * double(s.ylength) * glm::dvec3(s.yaxis) +
                                             z * double(s.zlength) * glm::dvec3(s.zaxis));
    return glm::vec3(p);
  };
  std::vector<glm::vec3> out;
  out.reserve(static_cast<std::size_t>(6) * slices * (stacks - 1));
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const glm::vec3 a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1),
                      d = point(i, j + 1);
      if (i == 0) {
        out.insert(out.end(), {a, b, c});
      } else if (i == stacks - 1) {
        out.insert(out.end(), {a, b, d});
      } else {
        out.insert(out.end(), {a, b, c, a, c, d});
      }
    }
  return out;
}

TriangleSoup triangulate(const Scene& scene, const TessellationOptions& options) {
  TriangleSoup soup;
  std::vector<glm::vec3> polygon;
  for (const Object& object : scene.objects) {
    auto materialRgb = [&](std::int64_t index) {
      if (index < 0 || static_cast<std::size_t>(index) >= object.materials.size())
        index = 0;
      return object.materials.empty() ? packRgb(Material{}.diffColor)
                                       : packRgb(object.materials[index].diffColor);
    };
    if (const Sphere* sphere = std::get_if<Sphere>(&object.shape)) {
      const std::vector<glm::vec3> tris =
          tessellateSphere(*sphere, options.sphereSlices, options.sphereStacks);
      const std::uint32_t rgb = materialRgb(0);
      for (std::size_t t = 0; t + 2 < tris.size(); t += 3)
        soup.add(tris[t], tris[t + 1], tris[t + 2], rgb);
      continue;
    }
    const PolySet& ps = std::get<PolySet>(object.shape);
    const bool perVertexMaterial = ps.materialBinding == MaterialBinding::PerVertex &&
                                   ps.materialIndices.size() == ps.positions.size();
    for (std::size_t p = 0; p < ps.polygonCount(); ++p) {
      const std::uint32_t first = ps.polygonStart[p], last = ps.polygonStart[p + 1];
      polygon.assign(ps.positions.begin() + first, ps.positions.begin() + last);
      if (polygon.size() < 3) {
        ++soup.degeneratePolygons;
        continue;
      }
      const std::vector<std::uint32_t> tris = triangulatePolygon(polygon);
      for (std::size_t t = 0; t + 2 < tris.size(); t += 3) {
        // GL_FLAT takes the colour of a triangle's last vertex (the provoking vertex).
        const std::uint32_t rgb =
            materialRgb(perVertexMaterial ? ps.materialIndices[first + tris[t + 2]] : 0);
        soup.add(polygon[tris[t]], polygon[tris[t + 1]], polygon[tris[t + 2]], rgb);
      }
    }
  }
  return soup;
}

}  // namespace zbuf
