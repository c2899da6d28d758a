// The selected node's 3D widget dragged on the colour canvas (docs/hierarchy.md): an arrow of
// the move tool, a ring of the rotate tool, or the trackball. In: the mouse on the canvas, the
// frame's job (the widget's projection) and the widget as the press found it; out: the node's
// transform at each step, previewed in the hierarchy editor, and one undoable step at the
// release.
#pragma once

#include <optional>

#include <QPointF>

#include "renderer/render/render_job.h"
#include "renderer/session/hierarchy_editor.h"
#include "viewer/hierarchy_tools.h"

namespace zbuf::viewer {

class GizmoDrag {
 public:
  // Grabs the widget of the editor's selected node when `position` is on it for `tool`
  // (`constraint`: the trackball's axis, or -1); false, and nothing begun, when it misses.
  bool press(HierarchyEditor& editor, Tool tool, int constraint, QPointF position, const RenderJob& job,
             const Gizmo& gizmo);
  // The node turned or moved for the mouse at `position` (snapped in 15-degree or 0.05 steps
  // with `snap`), previewed in the editor; false when the step changes nothing.
  bool move(HierarchyEditor& editor, QPointF position, bool snap);
  // The one undoable step, from the press to the last move.
  void release(HierarchyEditor& editor);

  bool active() const { return active_; }
  const Gizmo& gizmo() const { return gizmo_; }
  int axis() const { return axis_; }

 private:
  bool active_ = false;
  Tool tool_ = Tool::Select;
  int axis_ = -1;
  QPointF press_;
  RenderJob job_;
  Gizmo gizmo_;
};

}  // namespace zbuf::viewer
