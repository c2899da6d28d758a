// Stage: scene. See triangle_soup.h.
#include "renderer/scene/triangle_soup.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>

namespace zbuf {

bool isDegenerate3d(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  for (const glm::vec3* p : {&a, &b, &c})
    if (!std::isfinite(p->x) || !std::isfinite(p->y) || !std::isfinite(p->z)) return true;
  const glm::dvec3 da(a), db(b), dc(c);
  const glm::dvec3 ab = db - da, bc = dc - db, ca = da - dc;
  const double longest2 = std::max({glm::dot(ab, ab), glm::dot(bc, bc), glm::dot(ca, ca)});
  const double crossLength = glm::length(glm::cross(ab, dc - da));
  return crossLength <= 1e-12 * longest2;
}

void TriangleSoup::add(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                       std::uint32_t rgb) {
  add(a, b, c, rgb, isDegenerate3d(a, b, c));
}

void TriangleSoup::add(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, std::uint32_t rgb,
                       bool degenerate) {
  const std::uint64_t triangleIndex = input++;
  for (const glm::vec3* p : {&a, &b, &c})
    if (std::isfinite(p->x) && std::isfinite(p->y) && std::isfinite(p->z)) bounds.add(*p);
  if (degenerate) {
    ++degenerate3d;
    return;
  }
  positions.push_back(a);
  positions.push_back(b);
  positions.push_back(c);
  index.push_back(static_cast<std::uint32_t>(triangleIndex));
  materialRgb.push_back(rgb);
}

void TriangleSoup::unshareCorners() {
  std::vector<glm::vec3>().swap(sharedPositions);
  std::vector<std::uint32_t>().swap(sharedCorners);
}

void TriangleSoup::shareCorners(double mostDistinct) {
  unshareCorners();
  const std::size_t corners = positions.size();
  if (corners == 0 || corners > std::size_t(UINT32_MAX)) return;
  // Open addressing on the position's bits, the table kept under half full: one pass, and it
  // can give up early, which a sort (triangle_colors.cpp) cannot.
  const auto hash = [](const glm::vec3& p) {
    std::uint32_t b[3];
    std::memcpy(b, &p, sizeof b);
    std::uint64_t h = (std::uint64_t(b[0]) << 32 | b[1]) * 0x9E3779B97F4A7C15ull;
    h ^= (h >> 29) + std::uint64_t(b[2]) * 0xC2B2AE3D27D4EB4Full;
    return h ^ (h >> 32);
  };
  std::vector<std::uint32_t> table(64);  // distinct position + 1; 0 is an empty slot
  std::size_t mask = table.size() - 1;
  std::vector<glm::vec3> distinct;
  std::vector<std::uint32_t> cornerOf(corners);
  const auto insert = [&](std::uint32_t id) {
    std::size_t slot = hash(distinct[id]) & mask;
    while (table[slot] != 0) slot = (slot + 1) & mask;
    table[slot] = id + 1;
  };
  for (std::size_t k = 0; k < corners; ++k) {
    if (k == kShareProbeCorners && double(distinct.size()) > mostDistinct * double(k)) return;
    const glm::vec3& p = positions[k];
    std::size_t slot = hash(p) & mask;
    std::uint32_t id = 0;
    for (;; slot = (slot + 1) & mask) {
      if (table[slot] == 0) {
        id = std::uint32_t(distinct.size());
        distinct.push_back(p);
        table[slot] = id + 1;
        break;
      }
      if (std::memcmp(&distinct[table[slot] - 1], &p, sizeof p) == 0) {
        id = table[slot] - 1;
        break;
      }
    }
    cornerOf[k] = id;
    if (2 * distinct.size() > table.size()) {
      table.assign(2 * table.size(), 0);
      mask = table.size() - 1;
      for (std::uint32_t d = 0; d < distinct.size(); ++d) insert(d);
    }
  }
  if (double(distinct.size()) > mostDistinct * double(corners)) return;
  distinct.shrink_to_fit();
  sharedPositions = std::move(distinct);
  sharedCorners = std::move(cornerOf);
}

}  // namespace zbuf
