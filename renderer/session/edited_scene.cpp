// Stage: session. See edited_scene.h.
#include "renderer/session/edited_scene.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <tuple>
#include <utility>
#include <variant>

#include "renderer/scene/triangulate.h"

namespace zbuf {
namespace {

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Calls f on every vertex TriangleSoup::bounds takes in, as triangulate() makes it: every
// finite vertex of every polygon of at least 3 vertices (each is a corner of one of its
// triangles, dropped or not) and of the spheres.
template <class F>
void forBoundedVertices(const Scene& scene, const TessellationOptions& options, F&& f) {
  for (const Object& o : scene.objects) {
    if (const Sphere* sphere = std::get_if<Sphere>(&o.shape)) {
      for (const glm::vec3& p : tessellateSphere(*sphere, options.sphereSlices, options.sphereStacks))
        if (finite(p)) f(p);
      continue;
    }
    const PolySet& ps = std::get<PolySet>(o.shape);
    for (std::size_t p = 0; p < ps.polygonCount(); ++p) {
      if (ps.polygonStart[p + 1] - ps.polygonStart[p] < 3) continue;
      for (std::uint32_t i = ps.polygonStart[p]; i < ps.polygonStart[p + 1]; ++i)
        if (finite(ps.positions[i])) f(ps.positions[i]);
    }
  }
}

bool sameBits(const glm::vec3& a, const glm::vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

void EditedScene::clear() { buffers_.clear(); }

std::shared_ptr<const LoadedScene> EditedScene::update(const LoadedScene& base, const HierarchyEditor& editor) {
  if (buffers_.empty() || editor.lineage() != lineage_) return rebuild(base, editor, RebuildReason::FirstScene);
  if (!(base.settings == settings_)) return rebuild(base, editor, RebuildReason::Settings);
  // A scene nobody else holds that the editor's history no longer reaches is let go of: the
  // steps since it are forgotten, and a copy of a fresher one costs less than a rebuild.
  auto unheld = [](const Buffer& b) { return b.scene.use_count() == 1 && b.graph.use_count() == 2; };
  std::erase_if(buffers_, [&](const Buffer& b) { return unheld(b) && !editor.remembersSince(b.revision); });
  if (buffers_.empty()) return rebuild(base, editor, RebuildReason::TooFarBehind);
  // The freshest scene nobody else holds. use_count is read relaxed; the fence pairs with the
  // last other holder's release of it, so that whatever that holder (a render thread) did
  // with the scene happens before the patch below writes to it.
  std::size_t pick = buffers_.size(), freshest = 0;
  for (std::size_t i = 0; i < buffers_.size(); ++i) {
    const Buffer& b = buffers_[i];
    if (b.revision > buffers_[freshest].revision) freshest = i;
    if (unheld(b) && (pick == buffers_.size() || b.revision > buffers_[pick].revision)) pick = i;
  }
  // Nothing changed since the freshest: it is the scene now (held or not, nothing writes to it).
  if (buffers_[freshest].revision == editor.revision() && buffers_[freshest].scene->source == base.source)
    return buffers_[freshest].scene;
  if (pick < buffers_.size()) {
    std::atomic_thread_fence(std::memory_order_acquire);
    ++counts_.patched;
  } else {
    // Every scene is still held: copy the freshest (it is only read, here and by its holders).
    const Buffer& from = buffers_[freshest];
    Buffer copy;
    copy.graph = std::make_shared<SceneGraph>(*from.graph);
    copy.scene = std::make_shared<LoadedScene>(*from.scene);
    copy.scene->graph = copy.graph;
    copy.revision = from.revision;
    copy.cornersAt = from.cornersAt;
    copy.emptySlots = from.emptySlots;
    copy.onFace = from.onFace;
    buffers_.push_back(std::move(copy));
    pick = buffers_.size() - 1;
    ++counts_.copied;
  }
  Buffer& b = buffers_[pick];
  if (!editor.remembersSince(b.revision)) return rebuild(base, editor, RebuildReason::TooFarBehind);
  const std::optional<std::vector<VertexRef>> changed = editor.verticesChangedSince(b.revision);
  if (!changed) return rebuild(base, editor, RebuildReason::Restructured);
  if (const std::optional<RebuildReason> why = patch(b, editor.graph(), *changed)) return rebuild(base, editor, *why);
  b.revision = editor.revision();
  b.scene->source = base.source;
  std::shared_ptr<const LoadedScene> out = b.scene;
  // Over the limit: let go of the stalest that nobody else holds.
  while (buffers_.size() > kMaxPooled) {
    std::size_t stalest = buffers_.size();
    for (std::size_t i = 0; i < buffers_.size(); ++i)
      if (unheld(buffers_[i]) && (stalest == buffers_.size() || buffers_[i].revision < buffers_[stalest].revision))
        stalest = i;
    if (stalest == buffers_.size()) break;
    buffers_.erase(buffers_.begin() + std::ptrdiff_t(stalest));
  }
  return out;
}

std::shared_ptr<const LoadedScene> EditedScene::rebuild(const LoadedScene& base, const HierarchyEditor& editor,
                                                        RebuildReason why) {
  buffers_.clear();
  Buffer b;
  b.graph = std::make_shared<SceneGraph>(editor.graph());
  b.scene = sceneFromGraph(base, std::shared_ptr<const SceneGraph>(b.graph));  // throws before anything is kept
  b.revision = editor.revision();
  countCorners(b);
  countOnFaces(b);
  lineage_ = editor.lineage();
  settings_ = base.settings;
  placements_ = nodePlacements(*b.graph);
  firstFlatObject_.assign(b.graph->nodes.size(), 0);
  std::size_t objects = 0;
  for (std::size_t n = 0; n < b.graph->nodes.size(); ++n) {
    firstFlatObject_[n] = objects;
    objects += b.graph->nodes[n].geometry.size();
  }
  ++counts_.rebuilt[std::size_t(why)];
  buffers_.push_back(std::move(b));
  return buffers_.back().scene;
}

void EditedScene::countCorners(Buffer& b) {
  const TriangleSoup& soup = b.scene->soup;
  b.cornersAt.clear();
  b.emptySlots = 0;
  if (!soup.hasSharedCorners()) return;
  b.cornersAt.assign(soup.sharedPositions.size(), 0);
  for (const std::uint32_t slot : soup.sharedCorners) ++b.cornersAt[slot];
  b.emptySlots = std::size_t(std::count(b.cornersAt.begin(), b.cornersAt.end(), 0u));
}

void EditedScene::countOnFaces(Buffer& b) {
  const LoadedScene& scene = *b.scene;
  const Bounds3& box = scene.soup.bounds;
  b.onFace.fill(0);
  forBoundedVertices(scene.scene, scene.settings.tessellation(), [&](const glm::vec3& p) {
    for (int k = 0; k < 3; ++k) {
      b.onFace[std::size_t(2 * k)] += double(p[k]) == box.lo[k];
      b.onFace[std::size_t(2 * k + 1)] += double(p[k]) == box.hi[k];
    }
  });
}

void EditedScene::rescanBounds(Buffer& b) {
  LoadedScene& scene = *b.scene;
  Bounds3 box;
  forBoundedVertices(scene.scene, scene.settings.tessellation(), [&](const glm::vec3& p) { box.add(p); });
  scene.soup.bounds = box;
  countOnFaces(b);
}

std::optional<RebuildReason> EditedScene::patch(Buffer& b, const SceneGraph& graph,
                                                const std::vector<VertexRef>& changed) {
  LoadedScene& scene = *b.scene;
  TriangleSoup& soup = scene.soup;
  // The polygons that hold a changed vertex, as (flat object, node, object in node, polygon).
  std::vector<std::tuple<std::size_t, int, int, std::size_t>> polygons;
  for (const VertexRef& v : changed) {
    const PolySet* theirs = polySetOf(graph, v);
    PolySet* mine = polySetOf(*b.graph, v);
    if (!theirs || !mine || mine->positions.size() != theirs->positions.size()) return RebuildReason::Restructured;
    const std::size_t flatIndex = firstFlatObject_[std::size_t(v.node)] + std::size_t(v.object);
    if (flatIndex >= scene.scene.objects.size()) return RebuildReason::Restructured;
    mine->positions[v.vertex] = theirs->positions[v.vertex];
    // A repainted vertex's material is its own (HierarchyEditor gives every vertex of a painted
    // object one), so no other vertex's colour changes with it.
    const Object& theirObject = graph.nodes[std::size_t(v.node)].geometry[std::size_t(v.object)];
    Object& myObject = b.graph->nodes[std::size_t(v.node)].geometry[std::size_t(v.object)];
    if (v.vertex < theirObject.materials.size() && myObject.materials.size() == theirObject.materials.size() &&
        !(myObject.materials[v.vertex] == theirObject.materials[v.vertex])) {
      const bool own = theirs->materialBinding == MaterialBinding::PerVertex &&
                       theirs->materialIndices.size() == theirs->positions.size() &&
                       theirs->materialIndices[v.vertex] == std::int64_t(v.vertex);
      if (!own) return RebuildReason::Restructured;
      myObject.materials[v.vertex] = theirObject.materials[v.vertex];
      scene.scene.objects[flatIndex].materials[v.vertex] = theirObject.materials[v.vertex];
    }
    const auto after = std::upper_bound(theirs->polygonStart.begin(), theirs->polygonStart.end(), v.vertex);
    polygons.emplace_back(flatIndex, v.node, v.object, std::size_t(after - theirs->polygonStart.begin()) - 1);
  }
  std::sort(polygons.begin(), polygons.end());
  polygons.erase(std::unique(polygons.begin(), polygons.end()), polygons.end());

  // The bounds: each face knows how many vertices lie on it (Buffer::onFace), so a vertex that
  // leaves a face shrinks the box only when it was the face's last.
  Bounds3& box = soup.bounds;
  std::vector<glm::vec3> arrived;
  std::vector<std::pair<std::uint32_t, glm::vec3>> movedCorners;  // (corner, its new position)
  std::vector<PolygonTriangle> triangles;
  for (const auto& [flatIndex, node, object, polygon] : polygons) {
    const PolySet& theirs = std::get<PolySet>(graph.nodes[std::size_t(node)].geometry[std::size_t(object)].shape);
    Object& flatObject = scene.scene.objects[flatIndex];
    PolySet& flat = std::get<PolySet>(flatObject.shape);
    const NodePlacement& at = placements_[std::size_t(node)];
    const std::uint32_t first = theirs.polygonStart[polygon], last = theirs.polygonStart[polygon + 1];
    const bool inSoup = last - first >= 3;
    for (std::uint32_t i = first; i < last; ++i) {
      glm::vec3& pWorld = flat.positions[flattenedVertex(theirs, polygon, i, at.mirrored)];
      const glm::vec3 now = at.identity ? theirs.positions[i] : flattenedPosition(at.worldFromNode, theirs.positions[i]);
      if (inSoup && finite(pWorld))
        for (int k = 0; k < 3; ++k) {
          b.onFace[std::size_t(2 * k)] -= double(pWorld[k]) == box.lo[k];
          b.onFace[std::size_t(2 * k + 1)] -= double(pWorld[k]) == box.hi[k];
        }
      if (inSoup && finite(now)) arrived.push_back(now);
      pWorld = now;
    }
    if (!inSoup) continue;
    const std::optional<std::uint64_t> firstTriangle = scene.origins.firstTriangle(flatIndex, polygon);
    if (!firstTriangle) return RebuildReason::Restructured;
    polygonTriangles(flatObject, polygon, triangles);
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      const PolygonTriangle& tri = triangles[t];
      const std::uint64_t index = *firstTriangle + t;
      const auto at = std::lower_bound(soup.index.begin(), soup.index.end(), index);
      const bool kept = at != soup.index.end() && *at == index;
      if (kept == tri.degenerate) return RebuildReason::Degeneracy;
      if (!kept) continue;
      const std::size_t slot = std::size_t(at - soup.index.begin());
      soup.materialRgb[slot] = tri.rgb;
      if ((tri.hasVertexRgb && soup.vertexRgb.empty()) || (tri.hasVertexNormals && soup.vertexNormals.empty()))
        return RebuildReason::Restructured;  // the soup would have started its per-vertex arrays
      for (int k = 0; k < 3; ++k) {
        const std::size_t corner = 3 * slot + std::size_t(k);
        if (!sameBits(soup.positions[corner], tri.corners[k])) movedCorners.emplace_back(std::uint32_t(corner), tri.corners[k]);
        soup.positions[corner] = tri.corners[k];
        if (!soup.vertexRgb.empty()) soup.vertexRgb[corner] = tri.hasVertexRgb ? tri.vertexRgb[k] : tri.rgb;
        if (!soup.vertexNormals.empty())
          soup.vertexNormals[corner] = tri.hasVertexNormals ? tri.vertexNormals[k]
                                                            : faceNormal(tri.corners[0], tri.corners[1], tri.corners[2]);
      }
    }
  }
  counts_.polygons += polygons.size();
  for (const glm::vec3& p : arrived)
    for (int k = 0; k < 3; ++k) {
      std::uint64_t& onLo = b.onFace[std::size_t(2 * k)];
      std::uint64_t& onHi = b.onFace[std::size_t(2 * k + 1)];
      if (double(p[k]) < box.lo[k]) box.lo[k] = p[k], onLo = 0;
      if (double(p[k]) > box.hi[k]) box.hi[k] = p[k], onHi = 0;
      onLo += double(p[k]) == box.lo[k];
      onHi += double(p[k]) == box.hi[k];
    }
  if (std::find(b.onFace.begin(), b.onFace.end(), 0u) != b.onFace.end()) {
    rescanBounds(b);
    ++counts_.boundsRescans;
  }

  // The shared form (TriangleSoup::sharedCorners): a position all of whose corners moved to
  // one new place moves with them; corners that moved apart from the others at their position
  // (a vertex dragged alone) take a new one.
  if (soup.hasSharedCorners() && !movedCorners.empty()) {
    std::sort(movedCorners.begin(), movedCorners.end(), [&](const auto& a, const auto& c) {
      return std::pair(soup.sharedCorners[a.first], a.first) < std::pair(soup.sharedCorners[c.first], c.first);
    });
    std::map<std::array<std::uint32_t, 3>, std::uint32_t> added;  // position bits -> new slot
    for (std::size_t g = 0; g < movedCorners.size();) {
      const std::uint32_t slot = soup.sharedCorners[movedCorners[g].first];
      std::size_t end = g;
      bool together = true;
      while (end < movedCorners.size() && soup.sharedCorners[movedCorners[end].first] == slot) {
        together = together && sameBits(movedCorners[end].second, movedCorners[g].second);
        ++end;
      }
      if (together && b.cornersAt[slot] == end - g) {
        soup.sharedPositions[slot] = movedCorners[g].second;
      } else {
        for (std::size_t c = g; c < end; ++c) {
          std::array<std::uint32_t, 3> bits;
          std::memcpy(bits.data(), &movedCorners[c].second, sizeof bits);
          auto [it, isNew] = added.try_emplace(bits, std::uint32_t(soup.sharedPositions.size()));
          if (isNew) {
            soup.sharedPositions.push_back(movedCorners[c].second);
            b.cornersAt.push_back(0);
          }
          soup.sharedCorners[movedCorners[c].first] = it->second;
          ++b.cornersAt[it->second];
          if (--b.cornersAt[slot] == 0) ++b.emptySlots;
        }
      }
      g = end;
    }
    // Unused positions still go through the vertex stage each pass: share afresh when they
    // are many (after many vertices were dragged apart).
    if (b.emptySlots > soup.sharedPositions.size() / 8 + 64) {
      soup.shareCorners();
      countCorners(b);
    }
  }
  return std::nullopt;
}

}  // namespace zbuf
