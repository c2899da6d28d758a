// Stage: scene. See scene_graph.h.
#include "renderer/scene/scene_graph.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "renderer/scene/composer.h"

namespace zbuf {

glm::dmat4 NodeTransform::matrix() const {
  return glm::translate(glm::dmat4(1.0), translation) * glm::mat4_cast(rotation) * glm::scale(glm::dmat4(1.0), scale);
}

std::vector<int> SceneGraph::children(int node) const {
  std::vector<int> out;
  for (int i = node + 1; i < int(nodes.size()); ++i)
    if (nodes[std::size_t(i)].parent == node) out.push_back(i);
  return out;
}

glm::dmat4 SceneGraph::worldFromNode(int node) const {
  glm::dmat4 m(1.0);
  for (int n = node; n >= 0; n = nodes[std::size_t(n)].parent) m = nodes[std::size_t(n)].transform.matrix() * m;
  return m;
}

void SceneGraph::validate() const {
  if (nodes.empty()) throw std::invalid_argument("a scene graph needs a root node");
  if (nodes[0].parent != -1) throw std::invalid_argument("node 0 must be the root");
  // Pre-order: each node's parent comes before it and is on the path from the root to the
  // node before it (the stack of open nodes).
  std::vector<int> open{0};
  for (int i = 1; i < int(nodes.size()); ++i) {
    const int p = nodes[std::size_t(i)].parent;
    while (!open.empty() && open.back() != p) open.pop_back();
    if (open.empty())
      throw std::invalid_argument("node " + std::to_string(i) + " ('" + nodes[std::size_t(i)].name +
                                  "') is not in depth-first order after its parent");
    open.push_back(i);
  }
}

namespace {

Object transformed(const Object& object, const glm::dmat4& m, bool mirrored) {
  Object out = object;
  const glm::dmat3 linear(m);
  if (auto* sphere = std::get_if<Sphere>(&out.shape)) {
    // The tessellation is linear in the sphere's frame, so mapping the origin and the scaled
    // axes maps every vertex: a mirrored or sheared frame is still the right ellipsoid.
    const glm::dvec3 o = glm::dvec3(m * glm::dvec4(glm::dvec3(sphere->origin), 1.0));
    const glm::dvec3 ax = linear * (glm::dvec3(sphere->xaxis) * double(sphere->xlength));
    const glm::dvec3 ay = linear * (glm::dvec3(sphere->yaxis) * double(sphere->ylength));
    const glm::dvec3 az = linear * (glm::dvec3(sphere->zaxis) * double(sphere->zlength));
    sphere->origin = glm::vec3(o);
    sphere->xlength = float(glm::length(ax)), sphere->ylength = float(glm::length(ay)), sphere->zlength = float(glm::length(az));
    if (sphere->xlength > 0) sphere->xaxis = glm::vec3(ax / glm::length(ax));
    if (sphere->ylength > 0) sphere->yaxis = glm::vec3(ay / glm::length(ay));
    if (sphere->zlength > 0) sphere->zaxis = glm::vec3(az / glm::length(az));
    return out;
  }
  PolySet& ps = std::get<PolySet>(out.shape);
  for (glm::vec3& p : ps.positions) p = flattenedPosition(m, p);
  const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(linear));
  for (glm::vec3& n : ps.normals) {
    const glm::dvec3 t = normalMatrix * glm::dvec3(n);
    const double len = glm::length(t);
    n = len > 0 ? glm::vec3(t / len) : n;
  }
  if (mirrored) {
    auto reverse = [&](auto& values) {
      if (values.size() != ps.positions.size()) return;
      for (std::size_t p = 0; p < ps.polygonCount(); ++p)
        std::reverse(values.begin() + ps.polygonStart[p], values.begin() + ps.polygonStart[p + 1]);
    };
    reverse(ps.normals);
    reverse(ps.materialIndices);
    reverse(ps.texCoords);
    reverse(ps.positions);  // last: the others compare their size with it
  }
  return out;
}

}  // namespace

FlatScene flatten(const SceneGraph& graph) {
  graph.validate();
  FlatScene flat;
  flat.scene.lights = graph.lights;
  flat.scene.camera = graph.camera;
  const std::vector<NodePlacement> placements = nodePlacements(graph);
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
    const NodePlacement& at = placements[i];
    for (const Object& o : graph.nodes[i].geometry) {
      flat.scene.objects.push_back(at.identity ? o : transformed(o, at.worldFromNode, at.mirrored));
      flat.objectNode.push_back(int(i));
    }
  }
  return flat;
}

std::vector<NodePlacement> nodePlacements(const SceneGraph& graph) {
  std::vector<NodePlacement> out(graph.nodes.size());
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
    const SceneNode& node = graph.nodes[i];
    NodePlacement& at = out[i];
    at.worldFromNode = node.parent < 0 ? node.transform.matrix()
                                       : out[std::size_t(node.parent)].worldFromNode * node.transform.matrix();
    at.mirrored = glm::determinant(glm::dmat3(at.worldFromNode)) < 0;
    at.identity = at.worldFromNode == glm::dmat4(1.0);
  }
  return out;
}

glm::vec3 flattenedPosition(const glm::dmat4& worldFromNode, const glm::vec3& pNode) {
  return glm::vec3(worldFromNode * glm::dvec4(glm::dvec3(pNode), 1.0));
}

std::uint32_t flattenedVertex(const PolySet& ps, std::size_t polygon, std::uint32_t vertex, bool mirrored) {
  if (!mirrored) return vertex;
  return ps.polygonStart[polygon] + (ps.polygonStart[polygon + 1] - 1 - vertex);
}

SceneGraph graphFromScene(const Scene& scene) {
  SceneGraph g;
  g.lights = scene.lights;
  g.camera = scene.camera;
  g.nodes.push_back(SceneNode{"scene", {}, -1, {}});
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    g.nodes.push_back(SceneNode{o.name.value_or("object " + std::to_string(i)), {}, 0, {o}});
  }
  return g;
}

// zbuf-graph 1 \n <nodes> \n then per node: <name bytes> <name> <parent> <objects>
// t.x t.y t.z r.w r.x r.y r.z s.x s.y s.z \n, then the geometry, lights and camera as one
// Composer binary file (objects in node order).
std::string serializeSceneGraph(const SceneGraph& graph) {
  std::string out = "zbuf-graph 1\n" + std::to_string(graph.nodes.size()) + "\n";
  Scene all;
  all.lights = graph.lights;
  all.camera = graph.camera;
  char number[32];
  auto put = [&](double v) {
    std::snprintf(number, sizeof number, " %.17g", v);
    out += number;
  };
  for (const SceneNode& n : graph.nodes) {
    // Appended piece by piece: gcc 12 warns (-Wrestrict, a false positive) on one long chain of +.
    out += std::to_string(n.name.size());
    out += ' ';
    out += n.name;
    out += ' ';
    out += std::to_string(n.parent);
    out += ' ';
    out += std::to_string(n.geometry.size());
    const NodeTransform& t = n.transform;
    for (double v : {t.translation.x, t.translation.y, t.translation.z, t.rotation.w, t.rotation.x, t.rotation.y,
                     t.rotation.z, t.scale.x, t.scale.y, t.scale.z})
      put(v);
    out += "\n";
    all.objects.insert(all.objects.end(), n.geometry.begin(), n.geometry.end());
  }
  return out + writeComposerBinary(all);
}

namespace {
[[noreturn]] void malformed(const std::string& name, const std::string& what) {
  throw std::runtime_error(name + ": malformed scene graph (" + what + ")");
}
}  // namespace

SceneGraph parseSceneGraph(std::string_view bytes, const std::string& name) {
  std::size_t pos = 0;
  auto fail = [&](const std::string& what) { malformed(name, what); };
  auto skipSpace = [&] {
    while (pos < bytes.size() && (bytes[pos] == ' ' || bytes[pos] == '\n')) ++pos;
  };
  auto integer = [&]() -> long long {
    skipSpace();
    long long v = 0;
    const auto [end, ec] = std::from_chars(bytes.data() + pos, bytes.data() + bytes.size(), v);
    if (ec != std::errc()) malformed(name, "expected an integer at byte " + std::to_string(pos));
    pos = std::size_t(end - bytes.data());
    return v;
  };
  auto real = [&]() -> double {
    skipSpace();
    const std::size_t start = pos;
    while (pos < bytes.size() && bytes[pos] != ' ' && bytes[pos] != '\n') ++pos;
    const std::string text(bytes.substr(start, pos - start));
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0') malformed(name, "expected a number at byte " + std::to_string(start));
    return v;
  };
  if (!bytes.starts_with("zbuf-graph 1\n")) fail("no header");
  pos = 13;
  const long long count = integer();
  if (count < 1 || count > 10000000) fail("node count");
  SceneGraph g;
  std::vector<std::size_t> objects;
  for (long long i = 0; i < count; ++i) {
    const long long length = integer();
    if (length < 0 || pos + 1 + std::size_t(length) > bytes.size()) fail("node name");
    SceneNode n;
    n.name = std::string(bytes.substr(pos + 1, std::size_t(length)));
    pos += 1 + std::size_t(length);
    n.parent = int(integer());
    const long long k = integer();
    if (k < 0) fail("object count");
    objects.push_back(std::size_t(k));
    NodeTransform& t = n.transform;
    t.translation = {real(), real(), real()};
    t.rotation.w = real(), t.rotation.x = real(), t.rotation.y = real(), t.rotation.z = real();
    t.scale = {real(), real(), real()};
    g.nodes.push_back(std::move(n));
  }
  if (pos >= bytes.size() || bytes[pos] != '\n') fail("no geometry");
  const Scene all = parseComposer(bytes.substr(pos + 1), name).scene;
  g.lights = all.lights;
  g.camera = all.camera;
  std::size_t next = 0;
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    if (next + objects[i] > all.objects.size()) fail("fewer objects than the nodes hold");
    g.nodes[i].geometry.assign(all.objects.begin() + std::ptrdiff_t(next), all.objects.begin() + std::ptrdiff_t(next + objects[i]));
    next += objects[i];
  }
  try {
    g.validate();
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  return g;
}

}  // namespace zbuf
