// Stage: scene. See triangulate.h.
#include "renderer/scene/triangulate.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <numbers>
#include <queue>
#include <span>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace zbuf {
namespace {

// The polygon projected on the plane of its dominant Newell-normal axis, oriented so that
// the polygon's own winding is counter-clockwise there when its normal points up.
std::vector<glm::dvec2> projectPolygon(std::span<const glm::vec3> poly) {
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

// Ear clipping, deterministic: the ear cut next is always the one with the lowest vertex
// index among the remaining vertices, so the result is the same as scanning the remaining
// vertices from the first after every cut (the rule docs/triangle-order.md states) but the
// work is O(n^2) in the worst case, not O(n^3) (Eberly, "Triangulation by ear clipping"):
//  - a corner (prev, i, next) is an ear when it turns left and no remaining vertex that does
//    not turn left (a reflex or straight corner) lies in it or on its boundary; in a simple
//    polygon a vertex that turns left never lies in an ear unless a reflex one does, so only
//    reflex vertices need testing;
//  - cutting an ear changes the corners of its two neighbours only, so only they are tested
//    again; every other vertex keeps its status.
// The ears wait in a min-heap of indices. When no ear is left (a self-intersecting or
// degenerate outline), the rest is emitted as a fan from its lowest remaining vertex, so the
// count stays k-2.
std::vector<std::uint32_t> earClip(const std::vector<glm::dvec2>& p) {
  const std::uint32_t n = static_cast<std::uint32_t>(p.size());
  std::vector<std::uint32_t> prev(n), next(n), out, reflexes;
  std::vector<char> isReflex(n), isEar(n), listed(n);
  for (std::uint32_t i = 0; i < n; ++i) prev[i] = (i + n - 1) % n, next[i] = (i + 1) % n;
  auto turnsLeft = [&](std::uint32_t i) { return cross2(p[prev[i]], p[i], p[next[i]]) > 0; };
  auto classify = [&](std::uint32_t i) {
    isReflex[i] = !turnsLeft(i);
    if (isReflex[i] && !listed[i]) reflexes.push_back(i), listed[i] = 1;
  };
  auto earTest = [&](std::uint32_t b) {
    if (isReflex[b]) return false;
    const std::uint32_t a = prev[b], c = next[b];
    for (const std::uint32_t r : reflexes)
      if (isReflex[r] && r != a && r != b && r != c && insideTriangle(p[r], p[a], p[b], p[c])) return false;
    return true;
  };
  for (std::uint32_t i = 0; i < n; ++i) classify(i);
  std::priority_queue<std::uint32_t, std::vector<std::uint32_t>, std::greater<>> ears;
  for (std::uint32_t i = 0; i < n; ++i)
    if ((isEar[i] = earTest(i))) ears.push(i);
  std::uint32_t left = n, first = 0;
  while (left > 3 && !ears.empty()) {
    const std::uint32_t b = ears.top();
    ears.pop();
    if (!isEar[b]) continue;  // a stale entry: b stopped being an ear after it was pushed
    const std::uint32_t a = prev[b], c = next[b];
    out.insert(out.end(), {a, b, c});
    next[a] = c, prev[c] = a;
    isEar[b] = 0, isReflex[b] = 0;  // removed: never tested again, never a blocker
    if (b == first) first = c;
    --left;
    for (const std::uint32_t v : {a, c}) {
      classify(v);
      const bool ear = earTest(v);
      if (ear && !isEar[v]) ears.push(v);
      isEar[v] = ear;
    }
    // Removed and no-longer-reflex vertices are skipped by earTest; drop them now and then
    // so that the list stays as short as the reflex vertices that remain.
    if (reflexes.size() > 64 && reflexes.size() > 2 * left) {
      std::erase_if(reflexes, [&](std::uint32_t r) {
        if (isReflex[r]) return false;
        listed[r] = 0;
        return true;
      });
    }
  }
  // The lowest remaining index, then on around the outline.
  std::uint32_t start = first;
  for (std::uint32_t v = next[first]; v != first; v = next[v]) start = std::min(start, v);
  std::vector<std::uint32_t> rest{start};
  for (std::uint32_t v = next[start]; v != start; v = next[v]) rest.push_back(v);
  for (std::size_t j = 1; j + 1 < rest.size(); ++j) out.insert(out.end(), {rest[0], rest[j], rest[j + 1]});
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

std::vector<std::uint32_t> triangulatePolygon(std::span<const glm::vec3> polygon) {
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

std::uint64_t sphereTriangleCount(int slices, int stacks) {
  return 2 * std::uint64_t(std::max(slices, 3)) * std::uint64_t(std::max(stacks, 2) - 1);
}

std::uint64_t triangleCount(const Scene& scene, const TessellationOptions& options) {
  std::uint64_t total = 0;
  const std::uint64_t perSphere = sphereTriangleCount(options.sphereSlices, options.sphereStacks);
  for (const Object& object : scene.objects) {
    std::uint64_t add = 0;
    if (std::holds_alternative<Sphere>(object.shape)) {
      add = perSphere;
    } else {
      const PolySet& ps = std::get<PolySet>(object.shape);
      for (std::size_t p = 0; p < ps.polygonCount(); ++p) {
        const std::uint32_t k = ps.polygonStart[p + 1] - ps.polygonStart[p];
        add += k >= 3 ? k - 2 : 0;
      }
    }
    total = add > UINT64_MAX - total ? UINT64_MAX : total + add;
  }
  return total;
}

namespace {

// n at unit length, or `fallback` where it has none (zero or not finite).
glm::vec3 unitOr(const glm::dvec3& n, const glm::vec3& fallback) {
  const double l = glm::length(n);
  return l > 0 && std::isfinite(l) ? glm::vec3(n / l) : fallback;
}

}  // namespace

glm::vec3 faceNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  return glm::vec3(glm::normalize(glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a))));
}

void polygonTriangles(const Object& object, std::size_t polygon, std::vector<PolygonTriangle>& out) {
  out.clear();
  const PolySet& ps = std::get<PolySet>(object.shape);
  const std::uint32_t first = ps.polygonStart[polygon], last = ps.polygonStart[polygon + 1];
  if (last - first < 3) return;
  const bool perVertexMaterial =
      ps.materialBinding == MaterialBinding::PerVertex && ps.materialIndices.size() == ps.positions.size();
  const bool perVertexNormal = ps.normType == NormalType::PerVertex && ps.normals.size() == ps.positions.size();
  auto diffuse = [&](std::uint32_t v) { return object.material(ps.materialIndices[v]).diffColor; };
  const std::vector<std::uint32_t> tris =
      triangulatePolygon(std::span<const glm::vec3>(ps.positions.data() + first, last - first));
  for (std::size_t t = 0; t + 2 < tris.size(); t += 3) {
    PolygonTriangle out3;
    std::uint32_t v[3];
    for (int k = 0; k < 3; ++k) {
      v[k] = first + tris[t + std::size_t(k)];
      out3.corners[k] = ps.positions[v[k]];
    }
    out3.degenerate = isDegenerate3d(out3.corners[0], out3.corners[1], out3.corners[2]);
    // With materials per vertex (painted ones among them), a flat triangle shows the mean of
    // its vertices' colours, not GL_FLAT's last vertex: a painted stroke's edge then fades over
    // one triangle instead of jumping with the triangulation's order. Both sides of a
    // comparison take the colour from here.
    out3.rgb = perVertexMaterial ? packRgb((diffuse(v[0]) + diffuse(v[1]) + diffuse(v[2])) / 3.0f)
                                 : packRgb(object.material(0).diffColor);
    out3.hasVertexRgb = perVertexMaterial;
    out3.hasVertexNormals = perVertexNormal;
    for (int k = 0; k < 3; ++k) {
      if (perVertexMaterial) out3.vertexRgb[k] = packRgb(diffuse(v[k]));
      if (perVertexNormal) out3.vertexNormals[k] = unitOr(glm::dvec3(ps.normals[v[k]]), glm::vec3(0));
    }
    if (perVertexNormal && !out3.degenerate)  // a zero normal in the file: the face's
      for (glm::vec3& n : out3.vertexNormals)
        if (n == glm::vec3(0)) n = faceNormal(out3.corners[0], out3.corners[1], out3.corners[2]);
    out.push_back(out3);
  }
}

TriangleSoup triangulate(const Scene& scene, const TessellationOptions& options) {
  const std::uint64_t count = triangleCount(scene, options);
  if (count > options.maxTriangles) {
    std::uint64_t spheres = 0;
    for (const Object& object : scene.objects) spheres += std::holds_alternative<Sphere>(object.shape);
    // Appended piece by piece: gcc 12 warns (-Wrestrict, a false positive) on one long chain of +.
    std::string why = "the scene makes " + std::to_string(count);
    why += " triangles, more than " + triangleBudgetHint(options.maxTriangles);
    if (spheres > 0) {
      why += "; its " + std::to_string(spheres) + (spheres == 1 ? " sphere makes " : " spheres make ");
      why += std::to_string(spheres * sphereTriangleCount(options.sphereSlices, options.sphereStacks));
      why += " at " + std::to_string(options.sphereSlices) + "x" + std::to_string(options.sphereStacks);
      why += " (a smaller --sphere-res makes fewer)";
    }
    throw TriangleBudgetError(why);
  }
  TriangleSoup soup;
  // Reserved from the count above: growing by doubling copied a generated terrain's
  // 8 million triangles several times over (a fifth of its load time).
  soup.positions.reserve(std::size_t(3 * count));
  soup.index.reserve(std::size_t(count));
  soup.materialRgb.reserve(std::size_t(count));
  for (const Light& light : scene.lights)
    if (light.type == LightType::Directional) {
      soup.lightDirection = light.direction;
      break;
    }
  // The per-vertex arrays start at the first triangle that has per-vertex data; the
  // triangles before it get their own colour and face normal then.
  auto faceNormalOf = [&](std::size_t t) {
    const glm::vec3* p = &soup.positions[3 * t];
    return faceNormal(p[0], p[1], p[2]);
  };
  bool vertexRgb = false, vertexNormals = false;  // the arrays have started
  auto addVertexData = [&](std::size_t before, const std::uint32_t* rgb3, const glm::vec3* normals3) {
    if (soup.size() == before) return;  // dropped as degenerate
    const std::size_t t = before;
    if (rgb3 && !vertexRgb) {
      for (std::size_t k = 0; k < t; ++k) soup.vertexRgb.insert(soup.vertexRgb.end(), 3, soup.materialRgb[k]);
      vertexRgb = true;
    }
    if (normals3 && !vertexNormals) {
      for (std::size_t k = 0; k < t; ++k) soup.vertexNormals.insert(soup.vertexNormals.end(), 3, faceNormalOf(k));
      vertexNormals = true;
    }
    if (vertexRgb) {
      if (rgb3) soup.vertexRgb.insert(soup.vertexRgb.end(), rgb3, rgb3 + 3);
      else soup.vertexRgb.insert(soup.vertexRgb.end(), 3, soup.materialRgb[t]);
    }
    if (vertexNormals) {
      if (normals3) soup.vertexNormals.insert(soup.vertexNormals.end(), normals3, normals3 + 3);
      else soup.vertexNormals.insert(soup.vertexNormals.end(), 3, faceNormalOf(t));
    }
  };
  std::vector<PolygonTriangle> triangles;
  for (const Object& object : scene.objects) {
    auto materialDiffuse = [&](std::int64_t index) { return object.material(index).diffColor; };
    auto materialRgb = [&](std::int64_t index) { return packRgb(materialDiffuse(index)); };
    if (const Sphere* sphere = std::get_if<Sphere>(&object.shape)) {
      const std::vector<glm::vec3> tris =
          tessellateSphere(*sphere, options.sphereSlices, options.sphereStacks);
      const std::uint32_t rgb = materialRgb(0);
      // The ellipsoid's normal at a point: its coordinates along the axes, each divided by
      // its length again (the gradient of the implicit surface; the axes are orthonormal).
      auto normalAt = [&](const glm::vec3& p) {
        const glm::dvec3 q = glm::dvec3(p) - glm::dvec3(sphere->origin);
        glm::dvec3 n(0);
        const glm::vec3* axes[3] = {&sphere->xaxis, &sphere->yaxis, &sphere->zaxis};
        const float lengths[3] = {sphere->xlength, sphere->ylength, sphere->zlength};
        for (int k = 0; k < 3; ++k) {
          const double len = double(lengths[k]) * double(lengths[k]);
          n += (glm::dot(q, glm::dvec3(*axes[k])) / (len != 0 ? len : 1.0)) * glm::dvec3(*axes[k]);
        }
        return unitOr(n, glm::vec3(0, 0, 1));
      };
      for (std::size_t t = 0; t + 2 < tris.size(); t += 3) {
        const std::size_t before = soup.size();
        soup.add(tris[t], tris[t + 1], tris[t + 2], rgb);
        const glm::vec3 normals[3] = {normalAt(tris[t]), normalAt(tris[t + 1]), normalAt(tris[t + 2])};
        addVertexData(before, nullptr, normals);
      }
      continue;
    }
    const PolySet& ps = std::get<PolySet>(object.shape);
    for (std::size_t p = 0; p < ps.polygonCount(); ++p) {
      if (ps.polygonStart[p + 1] - ps.polygonStart[p] < 3) {
        ++soup.degeneratePolygons;
        continue;
      }
      polygonTriangles(object, p, triangles);
      for (const PolygonTriangle& t : triangles) {
        const std::size_t before = soup.size();
        soup.add(t.corners[0], t.corners[1], t.corners[2], t.rgb, t.degenerate);
        if (!t.hasVertexRgb && !t.hasVertexNormals && !vertexRgb && !vertexNormals) continue;
        addVertexData(before, t.hasVertexRgb ? t.vertexRgb : nullptr, t.hasVertexNormals ? t.vertexNormals : nullptr);
      }
    }
  }
  soup.shareCorners();
  return soup;
}

}  // namespace zbuf
