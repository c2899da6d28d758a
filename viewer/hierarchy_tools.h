// The viewer's hierarchy tools (docs/hierarchy.md): the panel (the node tree, exact numbers
// for the selected node's translation, rotation and scale, the tool, undo and redo, save),
// and the 3D widgets drawn over the colour canvas for the selected node: arrows along its
// axes (move), rings about them (rotate) and a virtual trackball. A thin layer like the rest
// of the viewer: the edits themselves are session/hierarchy_editor.h's, the rotations
// math/trackball.h's.
#pragma once

#include <optional>

#include <QComboBox>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLabel>
#include <QPainter>
#include <QPointF>
#include <QPushButton>
#include <QTreeWidget>

#include <glm/vec3.hpp>

#include "renderer/math/name_table.h"
#include "renderer/render/render_job.h"
#include "renderer/session/hierarchy_editor.h"

namespace zbuf::viewer {

// Vertex and Paint edit the geometry (viewer/edit_tools.h), on the colour canvas and the edit views.
enum class Tool { Select, Move, Rotate, Trackball, Vertex, Paint };
inline constexpr NameTable<Tool, 6> kToolNames{{{{"select", Tool::Select},
                                                 {"move", Tool::Move},
                                                 {"rotate", Tool::Rotate},
                                                 {"trackball", Tool::Trackball},
                                                 {"vertex", Tool::Vertex},
                                                 {"paint", Tool::Paint}}}};

// Where a world point lands on a canvas drawn by `job` (x right, y down, in pixels), or
// nullopt when it is behind the eye.
std::optional<QPointF> canvasPoint(const RenderJob& job, const glm::dvec3& pWorld);

// The selected node's widget in world space: its origin, its three axes (the node's own,
// or the world's), and the length the arrows and rings are drawn at.
struct Gizmo {
  glm::dvec3 origin{0};
  glm::dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  double length = 1;
};
Gizmo gizmoFor(const SceneGraph& graph, int node, bool worldFrame, double length);

// The handle under the mouse (axis 0, 1, 2), or -1: an arrow's shaft, or a ring, within
// `tolerance` pixels.
int arrowAt(const RenderJob& job, const Gizmo& g, QPointF mouse, double tolerance);
int ringAt(const RenderJob& job, const Gizmo& g, QPointF mouse, double tolerance);
// The trackball's radius on the canvas, in pixels.
constexpr double kTrackballRadius = 90;

void paintGizmo(QPainter& painter, const RenderJob& job, const Gizmo& g, Tool tool, int activeAxis);

class HierarchyPanel : public QGroupBox {
  Q_OBJECT
 public:
  explicit HierarchyPanel(QWidget* parent = nullptr);

  // The tree rebuilt for a new graph (or cleared, with `why` shown, when there is none).
  void setGraph(const SceneGraph* graph, const QString& why = {});
  // The selection and the selected node's numbers, as the editor has them.
  void showState(const HierarchyEditor& editor);

  Tool tool() const;
  void setTool(Tool tool);
  bool worldFrame() const;
  bool snap() const;
  int constraint() const;  // -1 none, or the axis 0, 1, 2 a trackball drag keeps to
  void setConstraint(int axis);

 signals:
  void nodeSelected(int node);
  void transformEdited(int node, zbuf::NodeTransform transform);
  void undoRequested();
  void redoRequested();
  void saveRequested();
  void toolChanged();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void fieldsEdited(int field);

  QTreeWidget* tree_ = nullptr;
  QComboBox *tool_ = nullptr, *frame_ = nullptr, *constraint_ = nullptr;
  QCheckBox* snap_ = nullptr;
  QDoubleSpinBox* fields_[9] = {};  // tx ty tz, rx ry rz (degrees), sx sy sz
  QPushButton *undo_ = nullptr, *redo_ = nullptr, *save_ = nullptr;
  QLabel* status_ = nullptr;
  int node_ = -1;
  NodeTransform shown_;
  bool updating_ = false;
};

}  // namespace zbuf::viewer
