// Stage: session. The transformation hierarchy a front end edits (scene/scene_graph.h): the
// selected node, changes to node transforms as undoable steps, and the world-frame algebra
// the 3D widgets need (a drag along an axis, a rotation about one, the trackball), and the
// geometry's own edits (session/mesh_editing.h): vertices dragged, vertex colours painted,
// each drag or stroke one undoable step in the same history as the transforms. Front ends
// show what it returns and hand the flattened scene (sceneFromGraph) to the viewing state;
// the renderer never sees the hierarchy.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "renderer/scene/scene_graph.h"
#include "renderer/session/mesh_editing.h"
#include "renderer/session/viewing_state.h"

namespace zbuf {

// A loaded scene rebuilt from an edited graph: flattened, triangulated and indexed as
// loadSceneSource does, with the base's source name and settings. Throws SceneError for a
// graph over the triangle budget.
std::shared_ptr<LoadedScene> sceneFromGraph(const LoadedScene& base, const SceneGraph& graph);
// The same, keeping `graph` itself as the scene's hierarchy (no copy of it).
std::shared_ptr<LoadedScene> sceneFromGraph(const LoadedScene& base, std::shared_ptr<const SceneGraph> graph);

class HierarchyEditor {
 public:
  HierarchyEditor();
  explicit HierarchyEditor(SceneGraph graph);

  bool empty() const { return graph_.nodes.empty(); }
  const SceneGraph& graph() const { return graph_; }
  // Changes with every edit, undo and redo (a front end re-flattens when it changes).
  std::uint64_t revision() const { return revision_; }
  // What changed since revision `since`: the vertices whose positions or colours changed
  // (sorted, without repeats), or nullopt when something else changed as well (a node's
  // transform, the materials an object binds) or the history kept does not reach back that
  // far. A front end then patches only those vertices' polygons (session/edited_scene.h).
  std::optional<std::vector<VertexRef>> verticesChangedSince(std::uint64_t since) const;
  // Whether the history kept reaches back to revision `since`.
  bool remembersSince(std::uint64_t since) const { return since <= revision_ && since >= journalFrom_; }
  // Different for every editor made: revisions of one editor say nothing of another's graph.
  std::uint64_t lineage() const { return lineage_; }

  int selected() const { return selected_; }  // -1: none
  void select(int node);                      // -1 or a node index; others are ignored

  // One undoable step: the node's transform becomes t (rotation renormalized). False, and no
  // step, when nothing changes or the node does not exist.
  bool setTransform(int node, const NodeTransform& t);

  // A widget drag: previews change the node without a step; commit makes the one step from
  // the transform at beginDrag to the last preview, cancel restores it.
  void beginDrag(int node);
  bool dragging() const { return dragNode_ >= 0 || !dragVertices_.empty() || stroke_; }
  const NodeTransform& dragStart() const { return dragStart_; }
  void preview(const NodeTransform& t);
  // commitDrag and cancelDrag end vertex drags and paint strokes too.
  void commitDrag();
  void cancelDrag();

  // A vertex drag: the vertices that move (references the graph does not have are left out);
  // each preview puts them at their start positions plus a world-space offset (through the
  // inverse of each node's world transform). False when none of them exists.
  bool beginVertexDrag(const std::vector<VertexRef>& vertices);
  void previewVertexOffset(const glm::dvec3& worldOffset);
  // A paint stroke in one colour: each dab sets a painted vertex's diffuse colour to its colour
  // when the stroke began, blended toward the brush's by the greatest strength any dab of the
  // stroke gave it (so going over a spot again within a stroke does not build up). An object
  // painted for the first time gets one material per vertex (materialBinding PER_VERTEX),
  // each a copy of the material the vertex had. Spheres are not painted.
  void beginStroke(const glm::vec3& color);
  void paint(const std::vector<PaintedVertex>& dabs);
  // The vertices the step in progress or the last step changed (for a front end to say so).
  std::size_t lastEditSize() const { return lastEditSize_; }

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
  struct VertexChange {
    VertexRef vertex;
    glm::vec3 before, after;
  };
  // An object's materials as they were before a stroke gave it one per vertex, and after.
  struct Materials {
    int node = -1, object = -1;
    MaterialBinding binding = MaterialBinding::PerObject;
    std::vector<Material> materials;
    std::vector<std::int64_t> indices;
  };
  struct Step {
    int node = -1;  // a transform step when >= 0
    NodeTransform before, after;
    std::vector<VertexChange> moves;   // positions, local frame
    std::vector<VertexChange> colors;  // diffuse colours of the vertices' own materials
    std::vector<Materials> materialsBefore, materialsAfter;
  };
  void apply(int node, const NodeTransform& t);
  // The revision moves on: `vertices` changed, and with `structural` more than they did.
  void changed(bool structural, std::vector<VertexRef> vertices = {});
  void applyStep(const Step& s, bool forward);
  void push(Step s);
  Materials materialsOf(int node, int object) const;
  // The diffuse colour of the vertex's own material: only for a vertex of an object a stroke
  // has given one material per vertex.
  glm::vec3& vertexColor(const VertexRef& v);
  void setMaterials(const Materials& m);

  SceneGraph graph_;
  int selected_ = -1;
  std::uint64_t revision_ = 0;
  std::uint64_t lineage_ = 0;
  // What each recent revision changed, oldest first; revisions up to journalFrom_ are gone.
  struct Change {
    std::uint64_t revision = 0;
    bool structural = false;
    std::vector<VertexRef> vertices;
  };
  std::deque<Change> journal_;
  std::uint64_t journalFrom_ = 0;
  std::size_t journalVertices_ = 0;
  std::vector<Step> undo_, redo_;
  int dragNode_ = -1;
  NodeTransform dragStart_;
  // A vertex drag: the vertices, their local start positions, each node's local-from-world
  // linear part.
  std::vector<VertexChange> dragVertices_;
  // A stroke: its colour, per painted vertex its colour at the start and the greatest
  // strength so far, and the objects it gave per-vertex materials.
  struct Stroke {
    glm::vec3 color;
    std::map<VertexRef, std::pair<glm::vec3, float>> painted;
    std::vector<Materials> materialsBefore;
    std::set<std::pair<int, int>> ready;  // (node, object) known to have one material per vertex
  };
  std::optional<Stroke> stroke_;
  std::size_t lastEditSize_ = 0;
};

}  // namespace zbuf
