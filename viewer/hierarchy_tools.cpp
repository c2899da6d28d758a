// The viewer's hierarchy tools. See hierarchy_tools.h.
#include "viewer/hierarchy_tools.h"
#include "viewer/name_list.h"

#include <cmath>
#include <numbers>

#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QVBoxLayout>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

namespace zbuf::viewer {

std::optional<QPointF> canvasPoint(const RenderJob& job, const glm::dvec3& pWorld) {
  const glm::dvec4 clip = job.clipFromEye * job.eyeFromWorld * glm::dvec4(pWorld, 1.0);
  if (!(clip.w > 1e-9)) return std::nullopt;
  const double x = clip.x / clip.w, y = clip.y / clip.w;
  return QPointF((x + 1) / 2 * job.width, (1 - y) / 2 * job.height);
}

Gizmo gizmoFor(const SceneGraph& graph, int node, bool worldFrame, double length) {
  Gizmo g;
  const glm::dmat4 m = graph.worldFromNode(node);
  g.origin = glm::dvec3(m[3]);
  if (!worldFrame)
    for (int a = 0; a < 3; ++a) {
      const glm::dvec3 axis(m[a]);
      const double n = glm::length(axis);
      if (n > 0) g.axes[a] = axis / n;
    }
  g.length = length;
  return g;
}

namespace {

double segmentDistance(QPointF q, QPointF a, QPointF b) {
  const QPointF ab = b - a;
  const double len2 = QPointF::dotProduct(ab, ab);
  const double t = len2 > 0 ? std::clamp(QPointF::dotProduct(q - a, ab) / len2, 0.0, 1.0) : 0.0;
  const QPointF d = q - (a + t * ab);
  return std::hypot(d.x(), d.y());
}

// A ring about axis a: the circle of radius length in the plane of the other two axes.
std::vector<QPointF> ringPoints(const RenderJob& job, const Gizmo& g, int a) {
  std::vector<QPointF> points;
  const glm::dvec3 u = g.axes[(a + 1) % 3], v = g.axes[(a + 2) % 3];
  for (int i = 0; i <= 48; ++i) {
    const double t = 2 * std::numbers::pi * i / 48;
    if (auto p = canvasPoint(job, g.origin + g.length * (std::cos(t) * u + std::sin(t) * v))) points.push_back(*p);
  }
  return points;
}

const QColor kAxisColours[3] = {QColor(230, 60, 60), QColor(60, 200, 60), QColor(70, 120, 255)};

}  // namespace

int arrowAt(const RenderJob& job, const Gizmo& g, QPointF mouse, double tolerance) {
  const auto o = canvasPoint(job, g.origin);
  if (!o) return -1;
  int best = -1;
  double bestDistance = tolerance;
  for (int a = 0; a < 3; ++a) {
    const auto tip = canvasPoint(job, g.origin + g.length * g.axes[a]);
    if (!tip) continue;
    const double d = segmentDistance(mouse, *o, *tip);
    if (d <= bestDistance) bestDistance = d, best = a;
  }
  return best;
}

int ringAt(const RenderJob& job, const Gizmo& g, QPointF mouse, double tolerance) {
  int best = -1;
  double bestDistance = tolerance;
  for (int a = 0; a < 3; ++a) {
    const std::vector<QPointF> ring = ringPoints(job, g, a);
    for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
      const double d = segmentDistance(mouse, ring[i], ring[i + 1]);
      if (d <= bestDistance) bestDistance = d, best = a;
    }
  }
  return best;
}

void paintGizmo(QPainter& painter, const RenderJob& job, const Gizmo& g, Tool tool, int activeAxis) {
  const auto o = canvasPoint(job, g.origin);
  if (!o) return;
  painter.setBrush(Qt::NoBrush);
  if (tool == Tool::Move || tool == Tool::Select) {
    for (int a = 0; a < 3; ++a) {
      const auto tip = canvasPoint(job, g.origin + g.length * g.axes[a]);
      if (!tip) continue;
      painter.setPen(QPen(kAxisColours[a], a == activeAxis ? 4 : 2));
      painter.drawLine(*o, *tip);
      if (tool == Tool::Move) painter.drawEllipse(*tip, 4, 4);
    }
  }
  if (tool == Tool::Rotate) {
    for (int a = 0; a < 3; ++a) {
      const std::vector<QPointF> ring = ringPoints(job, g, a);
      painter.setPen(QPen(kAxisColours[a], a == activeAxis ? 4 : 2));
      for (std::size_t i = 0; i + 1 < ring.size(); ++i) painter.drawLine(ring[i], ring[i + 1]);
    }
  }
  if (tool == Tool::Trackball) {
    painter.setPen(QPen(QColor(255, 255, 255, 180), 1.5, Qt::DashLine));
    painter.drawEllipse(*o, kTrackballRadius, kTrackballRadius);
    if (activeAxis >= 0) {
      const auto tip = canvasPoint(job, g.origin + g.length * g.axes[activeAxis]);
      if (tip) {
        painter.setPen(QPen(kAxisColours[activeAxis], 3));
        painter.drawLine(*o, *tip);
      }
    }
  }
  painter.setPen(QPen(Qt::white, 1));
  painter.setBrush(Qt::white);
  painter.drawEllipse(*o, 3, 3);
}

HierarchyPanel::HierarchyPanel(QWidget* parent) : QGroupBox("Hierarchy (docs/hierarchy.md)", parent) {
  setObjectName("hierarchy");
  auto* column = new QVBoxLayout(this);
  tree_ = new QTreeWidget(this);
  tree_->setObjectName("nodeTree");
  tree_->setHeaderLabels({"node", "objects"});
  tree_->setMinimumHeight(140);
  tree_->header()->setStretchLastSection(false);
  tree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  column->addWidget(tree_);
  connect(tree_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (updating_ || !item) return;
    emit nodeSelected(item->data(0, Qt::UserRole).toInt());
  });

  auto* tools = new QHBoxLayout;
  tool_ = new QComboBox(this);
  tool_->setObjectName("tool");
  tool_->addItems(namesOf(kToolNames));
  tool_->setToolTip("What a drag on the colour canvas does to the selected node: move it along an arrow, turn it "
                    "about a ring's axis, or turn it freely with the trackball (keys X, Y, Z keep a trackball drag "
                    "to that axis, N frees it). A click that misses the widget selects the node under the mouse. "
                    "vertex: drag the vertex nearest the mouse (or the triangle under it) in the canvas's plane, "
                    "on the colour canvas or an edit view; paint: paint vertex colours with the brush "
                    "(docs/editing.md).");
  frame_ = new QComboBox(this);
  frame_->setObjectName("frame");
  frame_->addItems({"local", "world"});
  frame_->setToolTip("The axes of the arrows and rings: the node's own, or the world's");
  constraint_ = new QComboBox(this);
  constraint_->setObjectName("constraint");
  constraint_->addItems({"free", "x", "y", "z"});
  constraint_->setToolTip("A trackball drag turns about this axis only (keys X, Y, Z, N on the canvas)");
  snap_ = new QCheckBox("snap", this);
  snap_->setObjectName("snap");
  snap_->setToolTip("Rotations in steps of 15 degrees, moves in steps of 0.05 (or hold Shift while dragging)");
  for (QWidget* w : std::initializer_list<QWidget*>{tool_, frame_, constraint_, snap_}) tools->addWidget(w);
  column->addLayout(tools);
  connect(tool_, &QComboBox::currentIndexChanged, this, [this] { emit toolChanged(); });
  connect(frame_, &QComboBox::currentIndexChanged, this, [this] { emit toolChanged(); });
  connect(constraint_, &QComboBox::currentIndexChanged, this, [this] { emit toolChanged(); });

  auto* form = new QFormLayout;
  const char* names[9] = {"tx", "ty", "tz", "rx", "ry", "rz", "sx", "sy", "sz"};
  for (int i = 0; i < 9; ++i) {
    auto* f = new QDoubleSpinBox(this);
    f->setObjectName(QString("node-") + names[i]);
    f->setDecimals(6);
    f->setRange(i >= 3 && i < 6 ? -180 : -1e6, i >= 3 && i < 6 ? 180 : 1e6);
    f->setSingleStep(i >= 3 && i < 6 ? 5 : 0.05);
    f->setKeyboardTracking(false);
    // Three to a row in the panel: their width is the row's share, not what six decimals of
    // a million ask for (that widened the whole panel past its pane and hid the sliders' fields).
    f->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    f->setMinimumWidth(60);
    fields_[i] = f;
    f->installEventFilter(this);
    connect(f, &QDoubleSpinBox::editingFinished, this, [this, i] { fieldsEdited(i); });
  }
  auto row = [&](const QString& label, int first) {
    auto* h = new QHBoxLayout;
    for (int i = first; i < first + 3; ++i) h->addWidget(fields_[i]);
    form->addRow(label, h);
  };
  row("translate", 0);
  row("rotate (deg)", 3);
  row("scale", 6);
  fields_[3]->setToolTip("Rotation as angles about x, y and z in degrees (glm's Euler convention); the node keeps a "
                         "quaternion, these are only its exact-number view");
  column->addLayout(form);

  auto* buttons = new QHBoxLayout;
  undo_ = new QPushButton("Undo", this);
  undo_->setObjectName("undo");
  redo_ = new QPushButton("Redo", this);
  redo_->setObjectName("redo");
  save_ = new QPushButton("Save hierarchy...", this);
  save_->setObjectName("saveHierarchy");
  save_->setToolTip("Write the edited hierarchy as glTF 2.0 (.gltf or .glb), which Blender and zbuf open");
  for (QPushButton* b : {undo_, redo_, save_}) buttons->addWidget(b);
  column->addLayout(buttons);
  connect(undo_, &QPushButton::clicked, this, &HierarchyPanel::undoRequested);
  connect(redo_, &QPushButton::clicked, this, &HierarchyPanel::redoRequested);
  connect(save_, &QPushButton::clicked, this, &HierarchyPanel::saveRequested);
  status_ = new QLabel(this);
  status_->setObjectName("hierarchyStatus");
  status_->setWordWrap(true);
  column->addWidget(status_);
}

// A number field claims Ctrl+Z for its own text, so the window's Undo never fired while one
// had focus. The field's own undo is only worth having while a number is being typed and not
// yet entered; otherwise the keys go on to the window's Undo and Redo (not claimed: the
// shortcut runs).
bool HierarchyPanel::eventFilter(QObject* watched, QEvent* event) {
  auto* box = qobject_cast<QDoubleSpinBox*>(watched);
  if (box && event->type() == QEvent::ShortcutOverride) {
    auto* key = static_cast<QKeyEvent*>(event);
    const bool undoKey = key->matches(QKeySequence::Undo) || key->matches(QKeySequence::Redo);
    const bool typing = box->cleanText() != box->textFromValue(box->value());
    if (undoKey && !typing) return true;
  }
  return QGroupBox::eventFilter(watched, event);
}

Tool HierarchyPanel::tool() const { return Tool(tool_->currentIndex()); }
void HierarchyPanel::setTool(Tool tool) { tool_->setCurrentIndex(int(tool)); }
bool HierarchyPanel::worldFrame() const { return frame_->currentIndex() == 1; }
bool HierarchyPanel::snap() const { return snap_->isChecked(); }
int HierarchyPanel::constraint() const { return constraint_->currentIndex() - 1; }
void HierarchyPanel::setConstraint(int axis) { constraint_->setCurrentIndex(axis + 1); }

void HierarchyPanel::setGraph(const SceneGraph* graph, const QString& why) {
  updating_ = true;
  tree_->clear();
  node_ = -1;
  std::vector<QTreeWidgetItem*> items;
  if (graph)
    for (std::size_t i = 0; i < graph->nodes.size(); ++i) {
      const SceneNode& n = graph->nodes[i];
      auto* item = n.parent < 0 ? new QTreeWidgetItem(tree_) : new QTreeWidgetItem(items[std::size_t(n.parent)]);
      item->setText(0, QString::fromStdString(n.name));
      item->setText(1, QString::number(n.geometry.size()));
      item->setData(0, Qt::UserRole, int(i));
      items.push_back(item);
    }
  tree_->expandAll();
  updating_ = false;
  setEnabled(graph != nullptr);
  status_->setText(graph ? QString("%1 nodes").arg(graph->nodes.size()) : why);
}

void HierarchyPanel::showState(const HierarchyEditor& editor) {
  updating_ = true;
  node_ = editor.selected();
  QTreeWidgetItem* current = nullptr;
  for (QTreeWidgetItemIterator it(tree_); *it; ++it)
    if ((*it)->data(0, Qt::UserRole).toInt() == node_) current = *it;
  tree_->setCurrentItem(current);
  const bool has = node_ >= 0 && node_ < int(editor.graph().nodes.size());
  for (QDoubleSpinBox* f : fields_) f->setEnabled(has);
  if (has) {
    const NodeTransform& t = editor.graph().nodes[std::size_t(node_)].transform;
    shown_ = t;
    const glm::dvec3 euler = glm::degrees(glm::eulerAngles(t.rotation));
    const double values[9] = {t.translation.x, t.translation.y, t.translation.z, euler.x, euler.y,
                              euler.z,         t.scale.x,       t.scale.y,       t.scale.z};
    for (int i = 0; i < 9; ++i) fields_[i]->setValue(values[i]);
  }
  undo_->setEnabled(editor.canUndo());
  redo_->setEnabled(editor.canRedo());
  if (has)
    status_->setText(QString("%1 nodes; selected %2 '%3'")
                         .arg(editor.graph().nodes.size())
                         .arg(node_)
                         .arg(QString::fromStdString(editor.graph().nodes[std::size_t(node_)].name)));
  updating_ = false;
}

// Only what was typed changes: the rest keeps the node's exact values (the fields show
// them rounded to six decimals; the rotation is not re-derived from its rounded angles when
// a translation is typed).
void HierarchyPanel::fieldsEdited(int field) {
  if (updating_ || node_ < 0) return;
  NodeTransform t = shown_;
  // A translation or scale component alone; the rotation from its three angles (they are
  // one rotation together).
  const int group = field / 3, component = field % 3;
  if (group == 0) t.translation[component] = fields_[field]->value();
  if (group == 1)
    t.rotation = glm::dquat(glm::radians(glm::dvec3(fields_[3]->value(), fields_[4]->value(), fields_[5]->value())));
  if (group == 2) t.scale[component] = fields_[field]->value();
  if (t == shown_) return;
  emit transformEdited(node_, t);
}

}  // namespace zbuf::viewer
