// Stage: session. See hierarchy_editor.h.
#include "renderer/session/hierarchy_editor.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <utility>
#include <variant>

#include <glm/matrix.hpp>

#include "renderer/math/trackball.h"
#include "renderer/scene/load_scene.h"

namespace zbuf {

std::shared_ptr<LoadedScene> sceneFromGraph(const LoadedScene& base, std::shared_ptr<const SceneGraph> graph) {
  auto loaded = std::make_shared<LoadedScene>();
  loaded->source = base.source;
  loaded->settings = base.settings;
  FlatScene flat = flatten(*graph);
  loaded->scene = std::move(flat.scene);
  loaded->objectNode = std::move(flat.objectNode);
  try {
    loaded->soup = triangulate(loaded->scene, base.settings.tessellation());
  } catch (const TriangleBudgetError& e) {
    throw SceneError(base.source + ": " + e.what());
  }
  loaded->origins = TriangleOrigins(loaded->scene, base.settings.tessellation());
  loaded->graph = std::move(graph);
  return loaded;
}

std::shared_ptr<LoadedScene> sceneFromGraph(const LoadedScene& base, const SceneGraph& graph) {
  return sceneFromGraph(base, std::make_shared<const SceneGraph>(graph));
}

namespace {

std::uint64_t newLineage() {
  static std::atomic<std::uint64_t> next{1};
  return next++;
}

// The journal's reach: a drag moves a few vertices per step and a dab a few hundred, so this
// keeps thousands of steps; a front end that fell further behind rebuilds.
constexpr std::size_t kJournalVertices = std::size_t(1) << 20;
constexpr std::size_t kJournalChanges = 4096;

}  // namespace

HierarchyEditor::HierarchyEditor() : lineage_(newLineage()) {}

HierarchyEditor::HierarchyEditor(SceneGraph graph) : graph_(std::move(graph)), lineage_(newLineage()) {
  graph_.validate();
}

void HierarchyEditor::changed(bool structural, std::vector<VertexRef> vertices) {
  ++revision_;
  if (structural) vertices.clear();
  journalVertices_ += vertices.size();
  journal_.push_back({revision_, structural, std::move(vertices)});
  while (journal_.size() > kJournalChanges || (journalVertices_ > kJournalVertices && journal_.size() > 1)) {
    journalFrom_ = journal_.front().revision;
    journalVertices_ -= journal_.front().vertices.size();
    journal_.pop_front();
  }
}

std::optional<std::vector<VertexRef>> HierarchyEditor::verticesChangedSince(std::uint64_t since) const {
  if (!remembersSince(since)) return std::nullopt;
  std::vector<VertexRef> out;
  for (auto it = journal_.rbegin(); it != journal_.rend() && it->revision > since; ++it) {
    if (it->structural) return std::nullopt;
    out.insert(out.end(), it->vertices.begin(), it->vertices.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void HierarchyEditor::select(int node) {
  if (node >= -1 && node < int(graph_.nodes.size())) selected_ = node;
}

void HierarchyEditor::apply(int node, const NodeTransform& t) {
  graph_.nodes[std::size_t(node)].transform = t;
  changed(true);
}

bool HierarchyEditor::setTransform(int node, const NodeTransform& t) {
  if (node < 0 || node >= int(graph_.nodes.size())) return false;
  NodeTransform next = t;
  next.rotation = glm::normalize(next.rotation);
  const NodeTransform before = graph_.nodes[std::size_t(node)].transform;
  if (next == before) return false;
  apply(node, next);
  Step s;
  s.node = node;
  s.before = before;
  s.after = next;
  push(std::move(s));
  return true;
}

void HierarchyEditor::push(Step s) {
  undo_.push_back(std::move(s));
  redo_.clear();
}

void HierarchyEditor::beginDrag(int node) {
  if (dragging()) cancelDrag();
  if (node < 0 || node >= int(graph_.nodes.size())) return;
  dragNode_ = node;
  dragStart_ = graph_.nodes[std::size_t(node)].transform;
}

void HierarchyEditor::preview(const NodeTransform& t) {
  if (dragNode_ < 0) return;
  NodeTransform next = t;
  next.rotation = glm::normalize(next.rotation);
  apply(dragNode_, next);
}

void HierarchyEditor::commitDrag() {
  if (dragNode_ >= 0) {
    const int node = dragNode_;
    dragNode_ = -1;
    const NodeTransform now = graph_.nodes[std::size_t(node)].transform;
    if (now == dragStart_) return;
    Step s;
    s.node = node;
    s.before = dragStart_;
    s.after = now;
    push(std::move(s));
  } else if (!dragVertices_.empty()) {
    Step s;
    for (VertexChange c : dragVertices_) {
      c.after = polySetOf(graph_, c.vertex)->positions[c.vertex.vertex];
      if (c.after != c.before) s.moves.push_back(c);
    }
    dragVertices_.clear();
    lastEditSize_ = s.moves.size();
    if (!s.moves.empty()) push(std::move(s));
  } else if (stroke_) {
    Step s;
    s.materialsBefore = std::move(stroke_->materialsBefore);
    for (const Materials& m : s.materialsBefore) s.materialsAfter.push_back(materialsOf(m.node, m.object));
    for (const auto& [v, painted] : stroke_->painted) {
      const glm::vec3 now = vertexColor(v);
      if (now != painted.first) s.colors.push_back({v, painted.first, now});
    }
    stroke_.reset();
    lastEditSize_ = s.colors.size();
    if (!s.colors.empty() || !s.materialsBefore.empty()) push(std::move(s));
  }
}

void HierarchyEditor::cancelDrag() {
  if (dragNode_ >= 0) {
    apply(dragNode_, dragStart_);
    dragNode_ = -1;
  } else if (!dragVertices_.empty()) {
    std::vector<VertexRef> moved;
    for (const VertexChange& c : dragVertices_) {
      polySetOf(graph_, c.vertex)->positions[c.vertex.vertex] = c.before;
      moved.push_back(c.vertex);
    }
    dragVertices_.clear();
    changed(false, std::move(moved));
  } else if (stroke_) {
    std::vector<VertexRef> painted;
    for (const auto& [v, was] : stroke_->painted) {
      vertexColor(v) = was.first;
      painted.push_back(v);
    }
    for (const Materials& m : stroke_->materialsBefore) setMaterials(m);
    const bool rebound = !stroke_->materialsBefore.empty();
    stroke_.reset();
    changed(rebound, std::move(painted));
  }
}

bool HierarchyEditor::beginVertexDrag(const std::vector<VertexRef>& vertices) {
  if (dragging()) cancelDrag();
  for (const VertexRef& v : vertices)
    if (const PolySet* ps = polySetOf(graph_, v)) dragVertices_.push_back({v, ps->positions[v.vertex], {}});
  return !dragVertices_.empty();
}

void HierarchyEditor::previewVertexOffset(const glm::dvec3& worldOffset) {
  if (dragVertices_.empty()) return;
  int node = -1;
  glm::dvec3 local(0);
  std::vector<VertexRef> moved;
  moved.reserve(dragVertices_.size());
  for (const VertexChange& c : dragVertices_) {
    moved.push_back(c.vertex);
    if (c.vertex.node != node) {
      node = c.vertex.node;
      // The offset in the node's frame: through the inverse of its world transform's linear part
      // (a singular one, a node scaled to nothing, leaves its vertices where they are).
      const glm::dmat3 linear(graph_.worldFromNode(node));
      const double det = glm::determinant(linear);
      local = det != 0 && std::isfinite(det) ? glm::inverse(linear) * worldOffset : glm::dvec3(0);
    }
    polySetOf(graph_, c.vertex)->positions[c.vertex.vertex] = glm::vec3(glm::dvec3(c.before) + local);
  }
  lastEditSize_ = dragVertices_.size();
  changed(false, std::move(moved));
}

glm::vec3& HierarchyEditor::vertexColor(const VertexRef& v) {
  return graph_.nodes[std::size_t(v.node)].geometry[std::size_t(v.object)].materials[v.vertex].diffColor;
}

HierarchyEditor::Materials HierarchyEditor::materialsOf(int node, int object) const {
  const Object& o = graph_.nodes[std::size_t(node)].geometry[std::size_t(object)];
  const PolySet& ps = std::get<PolySet>(o.shape);
  return {node, object, ps.materialBinding, o.materials, ps.materialIndices};
}

void HierarchyEditor::setMaterials(const Materials& m) {
  Object& o = graph_.nodes[std::size_t(m.node)].geometry[std::size_t(m.object)];
  PolySet& ps = std::get<PolySet>(o.shape);
  ps.materialBinding = m.binding;
  o.materials = m.materials;
  ps.materialIndices = m.indices;
}

void HierarchyEditor::beginStroke(const glm::vec3& color) {
  if (dragging()) cancelDrag();
  stroke_ = Stroke{color, {}, {}, {}};
  lastEditSize_ = 0;
}

void HierarchyEditor::paint(const std::vector<PaintedVertex>& dabs) {
  if (!stroke_) return;
  bool rebound = false;
  std::vector<VertexRef> painted;
  for (const PaintedVertex& d : dabs) {
    const VertexRef& v = d.vertex;
    if (!polySetOf(graph_, v) || !(d.strength > 0)) continue;
    Object& o = graph_.nodes[std::size_t(v.node)].geometry[std::size_t(v.object)];
    PolySet& ps = std::get<PolySet>(o.shape);
    const std::size_t n = ps.positions.size();
    const bool ownMaterials = stroke_->ready.count({v.node, v.object}) ||
                              (ps.materialBinding == MaterialBinding::PerVertex && o.materials.size() == n &&
                               ps.materialIndices.size() == n && [&] {
                                 for (std::size_t i = 0; i < n; ++i)
                                   if (ps.materialIndices[i] != std::int64_t(i)) return false;
                                 return true;
                               }());
    if (!ownMaterials) {
      // One material per vertex, each the one it had.
      stroke_->materialsBefore.push_back(materialsOf(v.node, v.object));
      const bool perVertex = ps.materialBinding == MaterialBinding::PerVertex && ps.materialIndices.size() == n;
      std::vector<Material> own(n);
      for (std::size_t i = 0; i < n; ++i) own[i] = o.material(perVertex ? ps.materialIndices[i] : 0);
      o.materials = std::move(own);
      ps.materialBinding = MaterialBinding::PerVertex;
      ps.materialIndices.resize(n);
      for (std::size_t i = 0; i < n; ++i) ps.materialIndices[i] = std::int64_t(i);
      rebound = true;
    }
    stroke_->ready.insert({v.node, v.object});
    glm::vec3& colour = vertexColor(v);
    auto [it, inserted] = stroke_->painted.try_emplace(v, colour, 0.0f);
    if (d.strength <= it->second.second) continue;
    it->second.second = std::min(d.strength, 1.0f);
    colour = it->second.first + (stroke_->color - it->second.first) * it->second.second;
    painted.push_back(v);
  }
  lastEditSize_ = stroke_->painted.size();
  if (rebound || !painted.empty()) changed(rebound, std::move(painted));
}

void HierarchyEditor::applyStep(const Step& s, bool forward) {
  if (s.node >= 0) {
    apply(s.node, forward ? s.after : s.before);
    return;
  }
  std::vector<VertexRef> touched;
  for (const VertexChange& c : s.moves) {
    polySetOf(graph_, c.vertex)->positions[c.vertex.vertex] = forward ? c.after : c.before;
    touched.push_back(c.vertex);
  }
  // Materials are restored before the colours that index them going forward, after them going back.
  if (forward)
    for (const Materials& m : s.materialsAfter) setMaterials(m);
  for (const VertexChange& c : s.colors) {
    vertexColor(c.vertex) = forward ? c.after : c.before;
    touched.push_back(c.vertex);
  }
  if (!forward)
    for (const Materials& m : s.materialsBefore) setMaterials(m);
  lastEditSize_ = s.moves.size() + s.colors.size();
  changed(!s.materialsBefore.empty() || !s.materialsAfter.empty(), std::move(touched));
}

bool HierarchyEditor::undo() {
  if (dragging()) cancelDrag();
  if (undo_.empty()) return false;
  Step s = std::move(undo_.back());
  undo_.pop_back();
  applyStep(s, false);
  redo_.push_back(std::move(s));
  return true;
}

bool HierarchyEditor::redo() {
  if (dragging()) cancelDrag();
  if (redo_.empty()) return false;
  Step s = std::move(redo_.back());
  redo_.pop_back();
  applyStep(s, true);
  undo_.push_back(std::move(s));
  return true;
}

glm::dquat HierarchyEditor::parentWorldRotation(int node) const {
  glm::dquat r(1, 0, 0, 0);
  for (int n = graph_.nodes[std::size_t(node)].parent; n >= 0; n = graph_.nodes[std::size_t(n)].parent)
    r = graph_.nodes[std::size_t(n)].transform.rotation * r;
  return glm::normalize(r);
}

NodeTransform HierarchyEditor::rotatedInWorld(int node, const NodeTransform& start, const glm::dquat& delta) const {
  NodeTransform t = start;
  t.rotation = applyWorldRotation(start.rotation, parentWorldRotation(node), delta);
  return t;
}

NodeTransform HierarchyEditor::translatedInWorld(int node, const NodeTransform& start,
                                                 const glm::dvec3& worldOffset) const {
  NodeTransform t = start;
  const int parent = graph_.nodes[std::size_t(node)].parent;
  // The offset in the parent's frame: through the inverse of its world transform's linear part.
  const glm::dmat3 parentLinear = parent < 0 ? glm::dmat3(1.0) : glm::dmat3(graph_.worldFromNode(parent));
  t.translation += glm::inverse(parentLinear) * worldOffset;
  return t;
}

}  // namespace zbuf
