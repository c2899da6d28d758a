// Stage: session. The transformation hierarchy a front end edits (scene/scene_graph.h): the
// selected node, changes to node transforms as undoable steps, and the world-frame algebra
// the 3D widgets need (a drag along an axis, a rotation about one, the trackball). Front ends
// show what it returns and hand the flattened scene (sceneFromGraph) to the viewing state;
// the renderer never sees the hierarchy.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "renderer/scene/scene_graph.h"
#include "renderer/session/viewing_state.h"

namespace zbuf {

// A loaded scene rebuilt from an edited graph: flattened, triangulated and indexed as
// loadSceneSource does, with the base's source name and settings. Throws SceneError for a
// graph over the triangle budget.
std::shared_ptr<const LoadedScene> sceneFromGraph(const LoadedScene& base, const SceneGraph& graph);

class HierarchyEditor {
 public:
  HierarchyEditor() = default;
  explicit HierarchyEditor(SceneGraph graph);

  bool empty() const { return graph_.nodes.empty(); }
  const SceneGraph& graph() const { return graph_; }
  // Changes with every edit, undo and redo (a front end re-flattens when it changes).
  std::uint64_t revision() const { return revision_; }

  int selected() const { return selected_; }  // -1: none
  void select(int node);                      // -1 or a node index; others are ignored

  // One undoable step: the node's transform becomes t (rotation renormalized). False, and no
  // step, when nothing changes or the node does not exist.
  bool setTransform(int node, const NodeTransform& t);

  // A widget drag: previews change the node without a step; commit makes the one step from
  // the transform at beginDrag to the last preview, cancel restores it.
  void beginDrag(int node);
  bool dragging() const { return dragNode_ >= 0; }
  const NodeTransform& dragStart() const { return dragStart_; }
  void preview(const NodeTransform& t);
  void commitDrag();
  void cancelDrag();

  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  bool undo();
  bool redo();

  // The rotation part of the node's parent's world transform (the product of its ancestors'
  // rotations; exact when their scales are uniform).
  glm::dquat parentWorldRotation(int node) const;
  // `start` turned by a world-space rotation, or moved by a world-space offset, expressed in
  // the node's parent frame.
  NodeTransform rotatedInWorld(int node, const NodeTransform& start, const glm::dquat& delta) const;
  NodeTransform translatedInWorld(int node, const NodeTransform& start, const glm::dvec3& worldOffset) const;

 private:
  struct Step {
    int node;
    NodeTransform before, after;
  };
  void apply(int node, const NodeTransform& t);

  SceneGraph graph_;
  int selected_ = -1;
  std::uint64_t revision_ = 0;
  std::vector<Step> undo_, redo_;
  int dragNode_ = -1;
  NodeTransform dragStart_;
};

}  // namespace zbuf
