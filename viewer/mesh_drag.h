// The vertex and paint tools' mouse on the colour canvas or an edit view (docs/editing.md):
// a press picks the vertex nearest the mouse, or the triangle under it, and a drag moves them
// in the canvas's plane; or a press starts a stroke and each move dabs the brush along the
// mouse's path. In: the mouse and the frame the press was on (its job, triangle ids and
// depth); out: HierarchyEditor steps, and what to tell the user. The picking and the brush
// are session/mesh_editing.h's.
#pragma once

#include <vector>

#include <QPointF>
#include <QString>

#include "renderer/session/hierarchy_editor.h"
#include "renderer/session/mesh_editing.h"
#include "viewer/hierarchy_tools.h"
#include "viewer/render_worker.h"

namespace zbuf::viewer {

class MeshDrag {
 public:
  struct Step {
    bool changed = false;  // the editor's graph changed: the scene is to follow
    QString status;        // what to tell the user (empty: nothing new)
  };
  // A press of `tool` (vertex or paint) at `position` on a canvas showing `frame`; `apart`
  // moves only the vertex picked, not the others at its position. A paint press dabs at once.
  // `scene` is the scene as it is now.
  Step press(HierarchyEditor& editor, Tool tool, const Frame& frame, QPointF position, bool apart,
             const Brush& brush, const LoadedScene& scene);
  // The mouse at `position`: the vertices moved by its offset from the press, or the brush
  // dabbed along the way from the last position, a quarter of its radius apart.
  Step move(HierarchyEditor& editor, QPointF position, const Brush& brush, const LoadedScene& scene);
  // The one undoable step of the drag or stroke.
  Step release(HierarchyEditor& editor);

  bool active() const { return active_; }

 private:
  bool dab(HierarchyEditor& editor, QPointF position, const Brush& brush, const LoadedScene& scene);

  bool active_ = false;
  Tool tool_ = Tool::Select;
  QPointF press_, last_;
  // Of the frame the drag started on: its job, and for the brush its ids and depth. Not the
  // frame itself: it would hold its scene for the whole drag, and the edited scene could not
  // patch that one (session/edited_scene.h).
  RenderJob job_;
  std::vector<std::uint32_t> triangleIds_;
  std::vector<float> depth_;
  glm::dvec3 pWindow_{0};  // the picked vertex (or the pixel) where it started
};

}  // namespace zbuf::viewer
