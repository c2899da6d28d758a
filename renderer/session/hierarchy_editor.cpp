// Stage: session. See hierarchy_editor.h.
#include "renderer/session/hierarchy_editor.h"

#include <utility>

#include <glm/matrix.hpp>

#include "renderer/math/trackball.h"
#include "renderer/scene/load_scene.h"

namespace zbuf {

std::shared_ptr<const LoadedScene> sceneFromGraph(const LoadedScene& base, const SceneGraph& graph) {
  auto loaded = std::make_shared<LoadedScene>();
  loaded->source = base.source;
  loaded->settings = base.settings;
  FlatScene flat = flatten(graph);
  loaded->scene = std::move(flat.scene);
  loaded->objectNode = std::move(flat.objectNode);
  try {
    loaded->soup = triangulate(loaded->scene, base.settings.tessellation());
  } catch (const TriangleBudgetError& e) {
    throw SceneError(base.source + ": " + e.what());
  }
  loaded->origins = TriangleOrigins(loaded->scene, base.settings.tessellation());
  loaded->graph = std::make_shared<const SceneGraph>(graph);
  return loaded;
}

HierarchyEditor::HierarchyEditor(SceneGraph graph) : graph_(std::move(graph)) { graph_.validate(); }

void HierarchyEditor::select(int node) {
  if (node >= -1 && node < int(graph_.nodes.size())) selected_ = node;
}

void HierarchyEditor::apply(int node, const NodeTransform& t) {
  graph_.nodes[std::size_t(node)].transform = t;
  ++revision_;
}

bool HierarchyEditor::setTransform(int node, const NodeTransform& t) {
  if (node < 0 || node >= int(graph_.nodes.size())) return false;
  NodeTransform next = t;
  next.rotation = glm::normalize(next.rotation);
  const NodeTransform before = graph_.nodes[std::size_t(node)].transform;
  if (next == before) return false;
  apply(node, next);
  undo_.push_back({node, before, next});
  redo_.clear();
  return true;
}

void HierarchyEditor::beginDrag(int node) {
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
  if (dragNode_ < 0) return;
  const int node = dragNode_;
  dragNode_ = -1;
  const NodeTransform now = graph_.nodes[std::size_t(node)].transform;
  if (now == dragStart_) return;
  undo_.push_back({node, dragStart_, now});
  redo_.clear();
}

void HierarchyEditor::cancelDrag() {
  if (dragNode_ < 0) return;
  apply(dragNode_, dragStart_);
  dragNode_ = -1;
}

bool HierarchyEditor::undo() {
  if (dragging()) cancelDrag();
  if (undo_.empty()) return false;
  const Step s = undo_.back();
  undo_.pop_back();
  apply(s.node, s.before);
  redo_.push_back(s);
  return true;
}

bool HierarchyEditor::redo() {
  if (dragging()) cancelDrag();
  if (redo_.empty()) return false;
  const Step s = redo_.back();
  redo_.pop_back();
  apply(s.node, s.after);
  undo_.push_back(s);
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
