// The viewer's geometry-editing panel (docs/editing.md): the two orthographic edit views and
// which two they are, whether a drag moves a mesh's shared vertices together or one apart,
// the brush (size, hardness, colour), saving the edited scene, and what the last edit did
// (vertices moved or painted, triangles squashed to zero area). A thin layer: the edits are
// session/mesh_editing.h's and HierarchyEditor's; MainWindow routes the canvases' mouse to them.
#pragma once

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>

#include <glm/common.hpp>

#include "renderer/session/mesh_editing.h"

namespace zbuf::viewer {

class EditPanel : public QGroupBox {
  Q_OBJECT
 public:
  explicit EditPanel(QWidget* parent = nullptr);

  bool viewsShown() const;
  void setViewsShown(bool on);
  EditView view(int i) const;  // i = 0, 1
  void setViews(EditView a, EditView b);
  bool apart() const;
  Brush brush() const;
  void setBrushColor(const glm::vec3& color);
  bool binary() const;
  void showStatus(const QString& text);
  QString status() const;

 signals:
  void viewsChanged();
  void saveRequested();
  void brushChanged();

 private:
  void showColor();

  QCheckBox *views_ = nullptr, *apart_ = nullptr, *binary_ = nullptr;
  QComboBox* view_[2] = {};
  QDoubleSpinBox *size_ = nullptr, *hardness_ = nullptr;
  QPushButton *color_ = nullptr, *save_ = nullptr;
  QLabel* status_ = nullptr;
  glm::vec3 brushColor_{0.9f, 0.15f, 0.1f};
};

}  // namespace zbuf::viewer
