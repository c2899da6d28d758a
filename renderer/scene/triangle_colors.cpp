// Stage: scene. See triangle_colors.h.
#include "renderer/scene/triangle_colors.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace zbuf {

std::uint32_t triangleColor(ColorMode mode, std::uint32_t index, std::uint32_t materialRgb) {
  switch (mode) {
    case ColorMode::Id: return (index + 1) & 0xFFFFFF;
    case ColorMode::Random: return mix24(index + 1);
    case ColorMode::Shaded:  // needs the triangle's vertices: shadedColor
    case ColorMode::Material: {
      const std::uint32_t m = mix24(index + 1);
      std::uint32_t out = 0;
      for (int c = 0; c < 3; ++c) {
        const int base = static_cast<int>((materialRgb >> (8 * c)) & 0xFF);
        const int offset = static_cast<int>((m >> (8 * c)) & 15) - 8;
        out |= static_cast<std::uint32_t>(std::clamp(base + offset, 0, 255)) << (8 * c);
      }
      return out;
    }
  }
  return 0;
}

namespace {

std::uint32_t litColor(const glm::dvec3& n, std::uint32_t materialRgb, const glm::vec3& lightDirection) {
  const glm::dvec3 l = glm::dvec3(lightDirection);
  const double nl = glm::length(n) * glm::length(l);
  const double lambert = nl > 0 ? std::max(0.0, -glm::dot(n, l) / nl) : 0.0;
  const double factor = kShadedAmbient + (1 - kShadedAmbient) * lambert;
  std::uint32_t out = 0;
  for (int ch = 0; ch < 3; ++ch) {
    const double base = double((materialRgb >> (8 * ch)) & 0xFF);
    out |= std::uint32_t(std::clamp(std::lround(base * factor), 0L, 255L)) << (8 * ch);
  }
  return out;
}

// Normals per vertex for a soup without its own: at each vertex of a triangle, the
// area-weighted sum of the face normals of the triangles with a vertex at exactly that
// position whose faces turn from this triangle's by at most kCreaseDegrees (so a cube keeps its
// edges and a tessellated sphere, teapot or terrain looks round). Not normalized: litColor
// divides by the length.
constexpr double kCreaseDegrees = 60;

std::vector<glm::dvec3> weldedNormals(const TriangleSoup& soup) {
  const std::size_t vertices = soup.positions.size();
  std::vector<glm::dvec3> faces(soup.size());
  std::vector<double> lengths(soup.size());
  for (std::size_t t = 0; t < soup.size(); ++t) {
    const glm::vec3* p = &soup.positions[3 * t];
    faces[t] = glm::cross(glm::dvec3(p[1]) - glm::dvec3(p[0]), glm::dvec3(p[2]) - glm::dvec3(p[0]));
    lengths[t] = glm::length(faces[t]);
  }
  // The vertices sorted by position (its bits; -0 as +0), so that each position's vertices
  // are one run: sorting measured several times faster than a hash map of 3 million positions.
  struct Key {
    std::uint64_t xy;
    std::uint32_t z, vertex;
  };
  const auto bits = [](float f) { return std::bit_cast<std::uint32_t>(f == 0 ? 0.0f : f); };
  std::vector<Key> keys(vertices);
  for (std::size_t v = 0; v < vertices; ++v) {
    const glm::vec3& p = soup.positions[v];
    keys[v] = {std::uint64_t(bits(p.x)) << 32 | bits(p.y), bits(p.z), std::uint32_t(v)};
  }
  std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
    return a.xy != b.xy ? a.xy < b.xy : a.z != b.z ? a.z < b.z : a.vertex < b.vertex;
  });
  const double cosCrease = std::cos(kCreaseDegrees * std::numbers::pi / 180);
  std::vector<glm::dvec3> out(vertices);
  for (std::size_t first = 0; first < vertices;) {
    std::size_t last = first + 1;
    while (last < vertices && keys[last].xy == keys[first].xy && keys[last].z == keys[first].z) ++last;
    for (std::size_t i = first; i < last; ++i) {
      const std::size_t t = keys[i].vertex / 3;
      const glm::dvec3 face = faces[t];
      glm::dvec3 sum = face;
      for (std::size_t j = first; j < last; ++j) {
        const std::size_t u = keys[j].vertex / 3;
        if (u == t) continue;
        if (lengths[u] > 0 && lengths[t] > 0 && glm::dot(faces[u], face) >= cosCrease * lengths[u] * lengths[t])
          sum += faces[u];
      }
      out[keys[i].vertex] = sum;
    }
    first = last;
  }
  return out;
}

}  // namespace

std::uint32_t shadedColor(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, std::uint32_t materialRgb,
                          const glm::vec3& lightDirection) {
  return litColor(glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a)), materialRgb,
                  lightDirection);
}

std::vector<std::uint32_t> vertexColors(const TriangleSoup& soup, ColorMode mode,
                                        const std::optional<glm::vec3>& light) {
  std::vector<std::uint32_t> out(3 * soup.size());
  if (mode == ColorMode::Random || mode == ColorMode::Id) {
    for (std::size_t t = 0; t < soup.size(); ++t)
      std::fill_n(out.begin() + std::ptrdiff_t(3 * t), 3, triangleColor(mode, soup.index[t], soup.materialRgb[t]));
    return out;
  }
  const bool perVertexRgb = soup.vertexRgb.size() == out.size();
  for (std::size_t v = 0; v < out.size(); ++v) out[v] = perVertexRgb ? soup.vertexRgb[v] : soup.materialRgb[v / 3];
  if (mode == ColorMode::Material) return out;
  const glm::vec3 l = light.value_or(soup.lightDirection.value_or(kDefaultLightDirection));
  const std::vector<glm::dvec3> welded =
      soup.vertexNormals.size() == out.size() ? std::vector<glm::dvec3>() : weldedNormals(soup);
  for (std::size_t v = 0; v < out.size(); ++v)
    out[v] = litColor(welded.empty() ? glm::dvec3(soup.vertexNormals[v]) : welded[v], out[v], l);
  return out;
}

std::vector<std::uint32_t> renderColors(const TriangleSoup& soup, ColorMode mode, Shading shading,
                                        const std::optional<glm::vec3>& light) {
  return shading == Shading::Smooth ? vertexColors(soup, mode, light) : triangleColors(soup, mode, light);
}

std::vector<std::uint32_t> triangleColors(const TriangleSoup& soup, ColorMode mode,
                                          const std::optional<glm::vec3>& light) {
  std::vector<std::uint32_t> out(soup.size());
  if (mode == ColorMode::Shaded) {
    const glm::vec3 l = light.value_or(soup.lightDirection.value_or(kDefaultLightDirection));
    for (std::size_t t = 0; t < soup.size(); ++t)
      out[t] = shadedColor(soup.positions[3 * t], soup.positions[3 * t + 1], soup.positions[3 * t + 2],
                           soup.materialRgb[t], l);
    return out;
  }
  for (std::size_t t = 0; t < soup.size(); ++t)
    out[t] = triangleColor(mode, soup.index[t], soup.materialRgb[t]);
  return out;
}

}  // namespace zbuf
