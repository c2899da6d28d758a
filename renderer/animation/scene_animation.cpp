// Stage: animation. See scene_animation.h.
#include "renderer/animation/scene_animation.h"

#include <algorithm>
#include <map>

#include "renderer/scene/triangulate.h"

namespace zbuf {
namespace {

std::vector<std::size_t> objectsOf(const ObjectRef& ref, const Scene& scene, const std::string& place) {
  std::vector<std::size_t> out;
  if (ref.all) {
    for (std::size_t o = 0; o < scene.objects.size(); ++o) out.push_back(o);
    return out;
  }
  if (ref.index) {
    if (*ref.index >= scene.objects.size())
      throw AnimationError(place + ": " + ref.describe() + " is not in the scene (it has " +
                           std::to_string(scene.objects.size()) + " objects" +
                           (scene.objects.empty() ? std::string() : ", #0 to #" + std::to_string(scene.objects.size() - 1)) +
                           ")");
    return {*ref.index};
  }
  std::string names;
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const auto& name = scene.objects[o].name;
    if (name && *name == *ref.name) out.push_back(o);
    if (name && names.size() < 200) names += (names.empty() ? "" : ", ") + *name;
  }
  if (out.empty())
    throw AnimationError(place + ": " + ref.describe() + " is not in the scene (" +
                         (names.empty() ? std::string("its objects have no names: use #N") : "its objects: " + names) +
                         ")");
  if (out.size() > 1)
    throw AnimationError(place + ": " + std::to_string(out.size()) + " objects are called '" + *ref.name +
                         "': name one by its index, #" + std::to_string(out.front()));
  return out;
}

glm::dvec3 centreOf(const TriangleSoup& soup, const std::vector<std::size_t>& rows) {
  Bounds3 b;
  for (std::size_t row : rows)
    for (int c = 0; c < 3; ++c) b.add(glm::dvec3(soup.positions[3 * row + std::size_t(c)]));
  return b.empty() ? glm::dvec3(0) : (b.lo + b.hi) * 0.5;
}

}  // namespace

SceneAnimation::SceneAnimation(std::shared_ptr<const Animation> animation, const Scene& scene,
                               std::shared_ptr<const TriangleSoup> restSoup, const TriangleOrigins& origins)
    : animation_(std::move(animation)), rest_(std::move(restSoup)) {
  const Animation& a = *animation_;
  const TriangleSoup& soup = *rest_;
  // Each soup row's object, looked up once (4 bytes a row), when a track needs it.
  std::vector<std::uint32_t> rowObject;
  if (!a.objects.empty() || !a.vertices.empty()) {
    rowObject.resize(soup.size());
    for (std::size_t row = 0; row < soup.size(); ++row)
      rowObject[row] = std::uint32_t(origins.find(soup.index[row]).value().object);
  }

  for (const VertexTrack& t : a.vertices) {
    const std::size_t o = objectsOf(t.object, scene, t.place).front();
    const auto* polys = std::get_if<PolySet>(&scene.objects[o].shape);
    if (!polys)
      throw AnimationError(t.place + ": " + t.object.describe() + " is a sphere: only a polygon set's vertices can be keyed");
    if (t.polygon >= polys->polygonCount())
      throw AnimationError(t.place + ": " + t.object.describe() + " has " + std::to_string(polys->polygonCount()) +
                           " polygons, no polygon " + std::to_string(t.polygon));
    const std::size_t first = polys->polygonStart[t.polygon], last = polys->polygonStart[t.polygon + 1];
    if (t.vertex >= last - first)
      throw AnimationError(t.place + ": polygon " + std::to_string(t.polygon) + " of " + t.object.describe() + " has " +
                           std::to_string(last - first) + " vertices, no vertex " + std::to_string(t.vertex));
    // The polygon's triangles as triangulate() made them, to find the corners that are this vertex.
    const std::vector<glm::vec3> polygon(polys->positions.begin() + std::ptrdiff_t(first),
                                         polys->positions.begin() + std::ptrdiff_t(last));
    const std::vector<std::uint32_t> tris = polygon.size() >= 3 ? triangulatePolygon(polygon) : std::vector<std::uint32_t>{};
    Corners corners{&t, {}};
    for (std::size_t row = 0; row < soup.size(); ++row) {
      if (rowObject[row] != o) continue;
      const TriangleOrigin origin = origins.find(soup.index[row]).value();
      if (origin.polygon != t.polygon) continue;
      for (std::size_t c = 0; c < 3; ++c)
        if (tris[3 * origin.triangleInPolygon + c] == t.vertex) corners.corners.push_back(3 * row + c);
    }
    vertices_.push_back(std::move(corners));
  }
  // Each row's chain: the transform tracks that move it, in the order they apply (its
  // triangle's first, then its objects' in file order). Rows moved alike share a chain, so a
  // time's matrices are multiplied once per chain, not once per corner.
  rowChain_.assign(movesByTransform() ? soup.size() : 0, 0);
  chains_.assign(1, {});
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> extended;
  auto addToChain = [&](std::size_t row, std::uint32_t group) {
    const auto [it, fresh] = extended.try_emplace({rowChain_[row], group}, std::uint32_t(chains_.size()));
    if (fresh) {
      std::vector<std::uint32_t> chain = chains_[rowChain_[row]];
      chain.push_back(group);
      chains_.push_back(std::move(chain));
    }
    rowChain_[row] = it->second;
  };
  for (const TriangleTrack& t : a.triangles) {
    const auto it = std::lower_bound(soup.index.begin(), soup.index.end(), t.triangle);
    if (it == soup.index.end() || *it != t.triangle)
      throw AnimationError(t.place + ": triangle " + std::to_string(t.triangle) +
                           (t.triangle < soup.input ? " was dropped when the scene loaded (zero area or not finite)"
                                                    : " is not in the scene (it has " + std::to_string(soup.input) +
                                                          " triangles)"));
    const std::size_t row = std::size_t(it - soup.index.begin());
    groups_.push_back({&t.motion, t.motion.pivot.value_or(centreOf(soup, {row}))});
    addToChain(row, std::uint32_t(groups_.size() - 1));
  }
  for (const ObjectTrack& t : a.objects) {
    const std::vector<std::size_t> objects = objectsOf(t.object, scene, t.place);
    std::vector<bool> moving(scene.objects.size(), false);
    for (std::size_t o : objects) moving[o] = true;
    std::vector<std::size_t> rows;
    for (std::size_t row = 0; row < soup.size(); ++row)
      if (moving[rowObject[row]]) rows.push_back(row);
    groups_.push_back({&t.motion, t.motion.pivot.value_or(centreOf(soup, rows))});
    for (std::size_t row : rows) addToChain(row, std::uint32_t(groups_.size() - 1));
  }
}

std::shared_ptr<const TriangleSoup> SceneAnimation::soupAt(double frame) const {
  if (!movesGeometry()) return rest_;
  auto soup = std::make_shared<TriangleSoup>(*rest_);
  soup->unshareCorners();  // its corners move apart
  // In double: each track's matrix, then each chain's product; each corner transformed once
  // by its chain's matrix and rounded to float32 once.
  std::vector<glm::dmat4> groupMatrix(groups_.size());
  for (std::size_t g = 0; g < groups_.size(); ++g) groupMatrix[g] = groups_[g].motion->at(frame, groups_[g].pivot);
  std::vector<glm::dmat4> chainMatrix(chains_.size(), glm::dmat4(1.0));
  for (std::size_t c = 1; c < chains_.size(); ++c)
    for (std::uint32_t g : chains_[c]) chainMatrix[c] = groupMatrix[g] * chainMatrix[c];
  const std::vector<glm::vec3>& rest = rest_->positions;
  for (std::size_t row = 0; row < rowChain_.size(); ++row) {
    const std::uint32_t c = rowChain_[row];
    if (c == 0) continue;
    for (std::size_t k = 3 * row; k < 3 * row + 3; ++k)
      soup->positions[k] = glm::vec3(chainMatrix[c] * glm::dvec4(glm::dvec3(rest[k]), 1.0));
  }
  // A keyed vertex: its offsets (summed, if several tracks key it) before its chain.
  std::map<std::size_t, glm::dvec3> offsets;
  for (const Corners& v : vertices_) {
    const glm::dvec3 offset = v.track->offset.at(frame, {0, 0, 0});
    for (std::size_t corner : v.corners) offsets.try_emplace(corner, 0.0).first->second += offset;
  }
  for (const auto& [corner, offset] : offsets) {
    const glm::dvec3 p = glm::dvec3(rest[corner]) + offset;
    const std::uint32_t c = rowChain_.empty() ? 0 : rowChain_[corner / 3];
    soup->positions[corner] = glm::vec3(chainMatrix[c] * glm::dvec4(p, 1.0));
  }
  return soup;
}

}  // namespace zbuf
