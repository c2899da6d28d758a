// Stage: scene. See triangle_soup.h.
#include "renderer/scene/triangle_soup.h"

#include <algorithm>
#include <cmath>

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
  const std::uint64_t triangleIndex = input++;
  for (const glm::vec3* p : {&a, &b, &c})
    if (std::isfinite(p->x) && std::isfinite(p->y) && std::isfinite(p->z)) bounds.add(*p);
  if (isDegenerate3d(a, b, c)) {
    ++degenerate3d;
    return;
  }
  positions.push_back(a);
  positions.push_back(b);
  positions.push_back(c);
  index.push_back(static_cast<std::uint32_t>(triangleIndex));
  materialRgb.push_back(rgb);
}

}  // namespace zbuf
