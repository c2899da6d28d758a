// Stage: scene. See indexed_mesh.h.
#include "renderer/scene/indexed_mesh.h"

#include <algorithm>
#include <utility>

namespace zbuf {

EdgeReport checkEdges(const IndexedMesh& mesh) {
  // Every directed edge as (min, max, forward?), sorted: an undirected edge's uses sit together.
  struct Use {
    std::uint32_t lo, hi;
    bool forward;
  };
  std::vector<Use> uses;
  uses.reserve(mesh.indices.size());
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = mesh.indices[t + k], b = mesh.indices[t + (k + 1) % 3];
      uses.push_back({std::min(a, b), std::max(a, b), a < b});
    }
  std::sort(uses.begin(), uses.end(),
            [](const Use& x, const Use& y) { return std::pair(x.lo, x.hi) < std::pair(y.lo, y.hi); });
  EdgeReport report;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    int forward = 0;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) forward += uses[j++].forward;
    const std::size_t n = j - i;
    ++report.edges;
    if (n == 1) ++report.boundary;
    else if (n > 2) ++report.overShared;
    else if (forward != 1) ++report.misoriented;
    i = j;
  }
  return report;
}

Object meshObject(std::string name, const IndexedMesh& mesh, const Material& material) {
  PolySet ps;
  ps.type = PolySetType::TriMesh;
  ps.positions.reserve(mesh.indices.size());
  for (std::uint32_t i : mesh.indices) ps.positions.push_back(mesh.vertices[i]);
  std::vector<std::uint32_t> starts(mesh.triangleCount() + 1);
  for (std::size_t p = 0; p < starts.size(); ++p) starts[p] = std::uint32_t(3 * p);
  ps.polygonStart = std::move(starts);
  Object o;
  o.name = std::move(name);
  o.materials.push_back(material);
  o.shape = std::move(ps);
  return o;
}

}  // namespace zbuf
