// Stage: session. See mesh_editing.h.
#include "renderer/session/mesh_editing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <tuple>
#include <utility>
#include <variant>

#include <glm/matrix.hpp>

#include "renderer/scene/triangulate.h"

namespace zbuf {

namespace {

// Vertices "at exactly the same position": the same bits, with -0 taken as 0.
using PositionKey = std::array<std::uint32_t, 3>;
PositionKey positionKey(const glm::vec3& p) {
  const glm::vec3 q = p + glm::vec3(0);
  PositionKey b;
  std::memcpy(b.data(), &q, sizeof b);
  return b;
}

}  // namespace

const PolySet* polySetOf(const SceneGraph& graph, const VertexRef& v) {
  if (v.node < 0 || std::size_t(v.node) >= graph.nodes.size()) return nullptr;
  const std::vector<Object>& geometry = graph.nodes[std::size_t(v.node)].geometry;
  if (v.object < 0 || std::size_t(v.object) >= geometry.size()) return nullptr;
  const PolySet* ps = std::get_if<PolySet>(&geometry[std::size_t(v.object)].shape);
  return ps && v.vertex < ps->positions.size() ? ps : nullptr;
}

PolySet* polySetOf(SceneGraph& graph, const VertexRef& v) {
  return const_cast<PolySet*>(polySetOf(std::as_const(graph), v));
}

glm::dvec3 worldPosition(const SceneGraph& graph, const VertexRef& v) {
  const PolySet* ps = polySetOf(graph, v);
  if (!ps) return glm::dvec3(std::nan(""));
  return glm::dvec3(graph.worldFromNode(v.node) * glm::dvec4(glm::dvec3(ps->positions[v.vertex]), 1.0));
}

std::optional<std::array<VertexRef, 3>> triangleVertices(const LoadedScene& scene, const SceneGraph& graph,
                                                         std::uint32_t triangle) {
  const std::optional<TriangleOrigin> origin = scene.origins.find(triangle);
  if (!origin || origin->sphere || origin->object >= scene.scene.objects.size()) return std::nullopt;
  const PolySet* flat = std::get_if<PolySet>(&scene.scene.objects[origin->object].shape);
  if (!flat || origin->polygon >= flat->polygonCount()) return std::nullopt;
  // A flat source's hierarchy is graphFromScene's: object i is node i + 1's only object.
  // Otherwise the flattened objects come node by node, in each node's order.
  int node = int(origin->object) + 1, object = 0;
  if (!scene.objectNode.empty()) {
    node = scene.objectNode[origin->object];
    for (std::size_t j = origin->object; j > 0 && scene.objectNode[j - 1] == node; --j) ++object;
  }
  if (node < 0 || std::size_t(node) >= graph.nodes.size()) return std::nullopt;
  // The frame's own polygon decides the triangulation (so the ids name what was drawn); a
  // node that mirrors had each polygon's vertices reversed by flatten().
  const std::uint32_t first = flat->polygonStart[origin->polygon], last = flat->polygonStart[origin->polygon + 1];
  const std::vector<glm::vec3> polygon(flat->positions.begin() + first, flat->positions.begin() + last);
  const std::vector<std::uint32_t> tris = triangulatePolygon(polygon);
  const std::size_t t = 3 * std::size_t(origin->triangleInPolygon);
  if (t + 2 >= tris.size()) return std::nullopt;
  const bool mirrored = glm::determinant(glm::dmat3(graph.worldFromNode(node))) < 0;
  std::array<VertexRef, 3> out;
  for (int k = 0; k < 3; ++k) {
    const std::uint32_t i = tris[t + std::size_t(k)];
    out[std::size_t(k)] = {node, object, first + (mirrored ? last - first - 1 - i : i)};
    if (!polySetOf(graph, out[std::size_t(k)])) return std::nullopt;
  }
  return out;
}

std::vector<VertexRef> sharedVertices(const SceneGraph& graph, const std::vector<VertexRef>& vs, bool apart) {
  std::set<VertexRef> out;
  // Per object, the positions asked for, then one pass over the object's vertices.
  std::map<std::pair<int, int>, std::vector<glm::vec3>> wanted;
  for (const VertexRef& v : vs) {
    const PolySet* ps = polySetOf(graph, v);
    if (!ps) continue;
    out.insert(v);
    if (!apart) wanted[{v.node, v.object}].push_back(ps->positions[v.vertex]);
  }
  for (auto& [key, positions] : wanted) {
    std::set<PositionKey> keys;
    for (const glm::vec3& p : positions) keys.insert(positionKey(p));
    const PolySet& ps = *polySetOf(graph, {key.first, key.second, 0});
    for (std::uint32_t i = 0; i < ps.positions.size(); ++i)
      if (keys.count(positionKey(ps.positions[i]))) out.insert({key.first, key.second, i});
  }
  return {out.begin(), out.end()};
}

std::vector<VertexRef> sharedVertices(const SceneGraph& graph, const VertexRef& v, bool apart) {
  return sharedVertices(graph, std::vector<VertexRef>{v}, apart);
}

std::optional<glm::dvec3> windowPoint(const RenderJob& job, const glm::dvec3& pWorld) {
  const glm::dvec4 pClip = job.clipFromEye * job.eyeFromWorld * glm::dvec4(pWorld, 1.0);
  if (!(pClip.w > 1e-12) || !std::isfinite(pClip.x + pClip.y + pClip.z)) return std::nullopt;
  const glm::dvec3 pNdc = glm::dvec3(pClip) / pClip.w;
  return glm::dvec3((pNdc.x + 1) / 2 * job.width, (1 - pNdc.y) / 2 * job.height, (pNdc.z + 1) / 2);
}

std::optional<glm::dvec3> worldPoint(const RenderJob& job, const glm::dvec3& pWindow) {
  const glm::dmat4 clipFromWorld = job.clipFromEye * job.eyeFromWorld;
  const double det = glm::determinant(clipFromWorld);
  if (!(std::abs(det) > 0) || !std::isfinite(det) || job.width <= 0 || job.height <= 0) return std::nullopt;
  const glm::dvec4 pNdc(2 * pWindow.x / job.width - 1, 1 - 2 * pWindow.y / job.height, 2 * pWindow.z - 1, 1);
  const glm::dvec4 p = glm::inverse(clipFromWorld) * pNdc;
  if (!(std::abs(p.w) > 0)) return std::nullopt;
  return glm::dvec3(p) / p.w;
}

namespace {

bool framed(const FrameBuffers& f) {
  return f.job && f.triangleIds && f.depth && f.scene && f.job->width > 0 && f.job->height > 0 &&
         f.triangleIds->size() == std::size_t(f.job->width) * std::size_t(f.job->height) &&
         f.depth->size() == f.triangleIds->size();
}

// The distinct triangles drawn at the pixels whose centres lie within `radius` of (x, y).
std::vector<std::uint32_t> trianglesNear(const FrameBuffers& f, double x, double y, double radius) {
  std::vector<std::uint32_t> ids;
  const int w = f.job->width, h = f.job->height;
  const int x0 = std::max(0, int(std::floor(x - radius))), x1 = std::min(w - 1, int(std::floor(x + radius)));
  const int y0 = std::max(0, int(std::floor(y - radius))), y1 = std::min(h - 1, int(std::floor(y + radius)));
  for (int j = y0; j <= y1; ++j)
    for (int i = x0; i <= x1; ++i) {
      const double dx = i + 0.5 - x, dy = j + 0.5 - y;
      if (dx * dx + dy * dy > radius * radius + 0.5) continue;  // + half a pixel: the centre pixel always counts
      if (const std::uint32_t id = (*f.triangleIds)[std::size_t(j) * std::size_t(w) + std::size_t(i)]) ids.push_back(id - 1);
    }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

}  // namespace

std::optional<std::uint32_t> triangleAt(const FrameBuffers& frame, int x, int y) {
  if (!framed(frame) || x < 0 || y < 0 || x >= frame.job->width || y >= frame.job->height) return std::nullopt;
  const std::uint32_t id = (*frame.triangleIds)[std::size_t(y) * std::size_t(frame.job->width) + std::size_t(x)];
  if (id == 0) return std::nullopt;
  return id - 1;
}

bool vertexVisible(const FrameBuffers& frame, const glm::dvec3& pWindow) {
  if (!framed(frame) || !std::isfinite(pWindow.x + pWindow.y + pWindow.z)) return false;
  const int w = frame.job->width, h = frame.job->height;
  const double fx = std::floor(pWindow.x), fy = std::floor(pWindow.y);
  if (fx < -1 || fy < -1 || fx > w || fy > h) return false;
  const int px = int(fx), py = int(fy);
  for (int j = std::max(0, py - 1); j <= std::min(h - 1, py + 1); ++j)
    for (int i = std::max(0, px - 1); i <= std::min(w - 1, px + 1); ++i)
      if ((*frame.depth)[std::size_t(j) * std::size_t(w) + std::size_t(i)] + kVisibleDepthSlack >= pWindow.z) return true;
  return false;
}

std::optional<VertexRef> pickVertex(const FrameBuffers& frame, const SceneGraph& graph, double x, double y,
                                    double radius) {
  if (!framed(frame)) return std::nullopt;
  std::optional<VertexRef> best;
  double bestDistance = radius, bestDepth = 2;
  for (const std::uint32_t t : trianglesNear(frame, x, y, radius)) {
    const auto vertices = triangleVertices(*frame.scene, graph, t);
    if (!vertices) continue;
    for (const VertexRef& v : *vertices) {
      const auto pWindow = windowPoint(*frame.job, worldPosition(graph, v));
      if (!pWindow || !vertexVisible(frame, *pWindow)) continue;
      const double d = std::hypot(pWindow->x - x, pWindow->y - y);
      // Nearest on the canvas; of vertices at the same place, the nearest the eye.
      if (d <= radius && (!best || d < bestDistance || (d == bestDistance && pWindow->z < bestDepth))) {
        best = v;
        bestDistance = d;
        bestDepth = pWindow->z;
      }
    }
  }
  if (best) return best;
  // No drawn triangle has a vertex there: geometry seen edge-on (a flat mesh in a side view
  // covers no pixel) or facing away. Every vertex of the graph is a candidate, still only where
  // nothing drawn hides it.
  for (std::size_t n = 0; n < graph.nodes.size(); ++n) {
    const glm::dmat4 world = graph.worldFromNode(int(n));
    for (std::size_t j = 0; j < graph.nodes[n].geometry.size(); ++j) {
      const PolySet* ps = std::get_if<PolySet>(&graph.nodes[n].geometry[j].shape);
      if (!ps) continue;
      for (std::uint32_t i = 0; i < ps->positions.size(); ++i) {
        const auto pWindow = windowPoint(*frame.job, glm::dvec3(world * glm::dvec4(glm::dvec3(ps->positions[i]), 1.0)));
        if (!pWindow) continue;
        const double d = std::hypot(pWindow->x - x, pWindow->y - y);
        if (d > radius || (best && (d > bestDistance || (d == bestDistance && pWindow->z >= bestDepth)))) continue;
        if (!vertexVisible(frame, *pWindow)) continue;
        best = VertexRef{int(n), int(j), i};
        bestDistance = d;
        bestDepth = pWindow->z;
      }
    }
  }
  return best;
}

double brushFalloff(double distance, double radius, double hardness) {
  if (!(radius > 0)) return distance == 0 ? 1 : 0;
  const double t = distance / radius, h = std::clamp(hardness, 0.0, 1.0);
  if (!(t <= 1)) return 0;
  if (t <= h) return 1;
  const double s = (t - h) / (1 - h);
  return 1 - s * s * (3 - 2 * s);  // smoothstep from the hard core to the rim
}

std::vector<PaintedVertex> brushFootprint(const FrameBuffers& frame, const SceneGraph& graph, double x, double y,
                                          const Brush& brush) {
  std::vector<PaintedVertex> out;
  if (!framed(frame) || !(brush.radius > 0)) return out;
  const int px = int(std::floor(x)), py = int(std::floor(y));
  if (!triangleAt(frame, px, py)) return out;
  // The ball: centred where the surface under the cursor is, as wide as the brush there.
  const double z = (*frame.depth)[std::size_t(py) * std::size_t(frame.job->width) + std::size_t(px)];
  const auto centre = worldPoint(*frame.job, {x, y, z});
  const auto beside = worldPoint(*frame.job, {x + 1, y, z});
  if (!centre || !beside) return out;
  const double ballRadius = brush.radius * glm::length(*beside - *centre);
  if (!(ballRadius > 0) || !std::isfinite(ballRadius)) return out;

  std::map<VertexRef, float> strength;
  std::set<VertexRef> seen;
  for (const std::uint32_t t : trianglesNear(frame, x, y, brush.radius)) {
    const auto vertices = triangleVertices(*frame.scene, graph, t);
    if (!vertices) continue;
    for (const VertexRef& v : *vertices) {
      if (!seen.insert(v).second) continue;
      const glm::dvec3 pWorld = worldPosition(graph, v);
      const auto pWindow = windowPoint(*frame.job, pWorld);
      if (!pWindow || !vertexVisible(frame, *pWindow)) continue;
      const double s = brushFalloff(glm::length(pWorld - *centre), ballRadius, brush.hardness);
      if (s > 0) strength[v] = float(s);
    }
  }
  // The mesh's other vertices at a painted position (the same corner of other polygons, seen
  // or not) take the strongest strength given there.
  std::vector<VertexRef> painted;
  for (const auto& [v, s] : strength) painted.push_back(v);
  using Place = std::tuple<int, int, PositionKey>;  // node, object, position
  auto placeOf = [&](const VertexRef& v) { return Place{v.node, v.object, positionKey(polySetOf(graph, v)->positions[v.vertex])}; };
  std::map<Place, float> atPosition;
  for (const auto& [v, s] : strength) {
    float& best = atPosition[placeOf(v)];
    best = std::max(best, s);
  }
  for (const VertexRef& v : sharedVertices(graph, painted)) out.push_back({v, atPosition[placeOf(v)]});
  return out;
}

EditViewSetup editViewSetup(EditView which, const Bounds3& bounds, int width, int height) {
  glm::dvec3 lo(-1), hi(1);
  if (!bounds.empty() && std::isfinite(glm::length(bounds.hi - bounds.lo))) lo = bounds.lo, hi = bounds.hi;
  const glm::dvec3 centre = (lo + hi) / 2.0, half = (hi - lo) / 2.0;
  double radius = glm::length(half);
  if (!(radius > 1e-6)) radius = 1;
  glm::dvec3 toEye(0, 0, 1), up(0, 1, 0);
  double across = 0, upward = 0;  // the box's half extents along the canvas's x and y
  switch (which) {
    case EditView::Front: toEye = {0, 0, 1}, up = {0, 1, 0}, across = half.x, upward = half.y; break;
    case EditView::Side: toEye = {1, 0, 0}, up = {0, 1, 0}, across = half.z, upward = half.y; break;
    case EditView::Top: toEye = {0, 1, 0}, up = {0, 0, -1}, across = half.x, upward = half.z; break;
  }
  const double distance = 2 * radius + 1;
  EditViewSetup s;
  s.camera.position = glm::vec3(centre + distance * toEye);
  s.camera.viewDirection = glm::vec3(-toEye);
  s.camera.orthoUp = glm::vec3(up);
  s.camera.focalDistance = float(distance);
  s.view.d1 = double(s.camera.focalDistance);
  s.view.d2 = std::min(2.2 * radius, 1.9 * s.view.d1);
  const double aspect = double(std::max(width, 1)) / double(std::max(height, 1));
  double halfHeight = 1.15 * std::max(upward, across / aspect);
  if (!(halfHeight > 1e-6)) halfHeight = 1.15 * radius;
  s.view.fov = 2 * std::atan(halfHeight / s.view.d1) * 180 / 3.14159265358979323846;
  s.camera.verticalFov = float(s.view.fov * 3.14159265358979323846 / 180);
  s.view.width = width;
  s.view.height = height;
  s.view.projection.kind = Projection::Orthographic;
  return s;
}

glm::dvec3 planeOffset(const RenderJob& job, const glm::dvec3& pWindow, double dx, double dy) {
  const auto a = worldPoint(job, pWindow), b = worldPoint(job, pWindow + glm::dvec3(dx, dy, 0));
  if (!a || !b) return glm::dvec3(0);
  return *b - *a;
}

std::vector<std::uint32_t> degenerateTriangles(const LoadedScene& scene) {
  std::vector<std::uint32_t> out;
  const std::vector<std::uint32_t>& kept = scene.soup.index;  // increasing: triangulate's order
  std::size_t k = 0;
  for (std::uint64_t i = 0; i < scene.origins.triangles(); ++i) {
    if (k < kept.size() && kept[k] == i) {
      ++k;
      continue;
    }
    out.push_back(std::uint32_t(i));
  }
  return out;
}

Scene sceneForSaving(const SceneGraph& graph) {
  Scene scene = flatten(graph).scene;
  for (Object& o : scene.objects) {
    PolySet* ps = std::get_if<PolySet>(&o.shape);
    if (!ps || ps->materialBinding != MaterialBinding::PerVertex || ps->materialIndices.size() != ps->positions.size())
      continue;
    auto key = [](const Material& m) {
      return std::array<float, 14>{m.diffColor.r, m.diffColor.g, m.diffColor.b, m.ambColor.r, m.ambColor.g,
                                   m.ambColor.b, m.specColor.r, m.specColor.g, m.specColor.b, m.emisColor.r,
                                   m.emisColor.g, m.emisColor.b, m.shininess, m.ktran};
    };
    std::map<std::array<float, 14>, std::int64_t> index;
    std::vector<Material> kept;
    for (std::int64_t& i : ps->materialIndices) {
      const Material m = o.material(i);
      auto [it, inserted] = index.try_emplace(key(m), std::int64_t(kept.size()));
      if (inserted) kept.push_back(m);
      i = it->second;
    }
    o.materials = std::move(kept);
  }
  return scene;
}

}  // namespace zbuf
