// The viewer's geometry-editing panel. See edit_tools.h.
#include "viewer/edit_tools.h"
#include "viewer/name_list.h"

#include <algorithm>
#include <cmath>

#include <QColorDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QVBoxLayout>

namespace zbuf::viewer {

EditPanel::EditPanel(QWidget* parent) : QGroupBox("Editing and painting (docs/editing.md)", parent) {
  setObjectName("editing");
  auto* column = new QVBoxLayout(this);
  auto* viewsRow = new QHBoxLayout;
  views_ = new QCheckBox("two views", this);
  views_->setObjectName("editViews");
  views_->setToolTip("Two orthographic views of the scene under the canvases, drawn by the same renderer; with the "
                     "vertex tool a drag in either moves a vertex (or the triangle under the mouse) in its plane");
  viewsRow->addWidget(views_);
  for (int i = 0; i < 2; ++i) {
    view_[i] = new QComboBox(this);
    view_[i]->setObjectName(QString("editView%1").arg(i + 1));
    view_[i]->addItems(namesOf(kEditViewNames));
    view_[i]->setToolTip("front looks along -z, side along -x, top down -y");
    viewsRow->addWidget(view_[i]);
    connect(view_[i], &QComboBox::currentIndexChanged, this, [this] { emit viewsChanged(); });
  }
  view_[1]->setCurrentIndex(1);
  connect(views_, &QCheckBox::toggled, this, [this] { emit viewsChanged(); });
  column->addLayout(viewsRow);
  apart_ = new QCheckBox("move shared vertices apart", this);
  apart_->setObjectName("moveApart");
  apart_->setToolTip("A mesh's polygons meeting at a point each have a vertex there; they move together unless this "
                     "is on (or Alt is held as the drag starts)");
  column->addWidget(apart_);

  auto* form = new QFormLayout;
  auto* brushRow = new QHBoxLayout;
  size_ = new QDoubleSpinBox(this);
  size_->setObjectName("brushSize");
  size_->setRange(1, 200);
  size_->setValue(12);
  size_->setSuffix(" px");
  size_->setToolTip("The brush's radius on the canvas");
  hardness_ = new QDoubleSpinBox(this);
  hardness_->setObjectName("brushHardness");
  hardness_->setRange(0, 1);
  hardness_->setSingleStep(0.1);
  hardness_->setValue(0.5);
  hardness_->setToolTip("The part of the radius painted at full strength; beyond it the paint fades to the rim");
  color_ = new QPushButton(this);
  color_->setObjectName("brushColor");
  color_->setToolTip("The brush's colour");
  connect(color_, &QPushButton::clicked, this, [this] {
    const QColor c = QColorDialog::getColor(QColor::fromRgbF(brushColor_.r, brushColor_.g, brushColor_.b), this,
                                            "Brush colour");
    if (c.isValid()) setBrushColor({float(c.redF()), float(c.greenF()), float(c.blueF())});
  });
  for (QWidget* w : std::initializer_list<QWidget*>{size_, hardness_, color_}) brushRow->addWidget(w);
  connect(size_, &QDoubleSpinBox::valueChanged, this, [this] { emit brushChanged(); });
  form->addRow("brush", brushRow);
  column->addLayout(form);
  showColor();

  auto* saveRow = new QHBoxLayout;
  save_ = new QPushButton("Save scene...", this);
  save_->setObjectName("saveScene");
  save_->setToolTip("The edited scene: Composer (.sc, painted colours as per-vertex materials), glTF (.gltf, .glb) "
                    "or PLY with vertex colours (.ply)");
  binary_ = new QCheckBox("binary", this);
  binary_->setObjectName("saveBinary");
  binary_->setToolTip("Composer's binary encoding (version 2.1, little-endian 64-bit longs), or binary PLY");
  saveRow->addWidget(save_);
  saveRow->addWidget(binary_);
  column->addLayout(saveRow);
  connect(save_, &QPushButton::clicked, this, &EditPanel::saveRequested);
  status_ = new QLabel(this);
  status_->setObjectName("editStatus");
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  column->addWidget(status_);
}

bool EditPanel::viewsShown() const { return views_->isChecked(); }
void EditPanel::setViewsShown(bool on) { views_->setChecked(on); }
EditView EditPanel::view(int i) const { return EditView(view_[std::clamp(i, 0, 1)]->currentIndex()); }
void EditPanel::setViews(EditView a, EditView b) {
  view_[0]->setCurrentIndex(int(a));
  view_[1]->setCurrentIndex(int(b));
}
bool EditPanel::apart() const { return apart_->isChecked(); }
Brush EditPanel::brush() const { return Brush{size_->value(), brushColor_, hardness_->value()}; }
bool EditPanel::binary() const { return binary_->isChecked(); }
void EditPanel::showStatus(const QString& text) { status_->setText(text); }
QString EditPanel::status() const { return status_->text(); }

void EditPanel::setBrushColor(const glm::vec3& color) {
  brushColor_ = glm::clamp(color, glm::vec3(0), glm::vec3(1));
  showColor();
}

void EditPanel::showColor() {
  const QColor c = QColor::fromRgbF(brushColor_.r, brushColor_.g, brushColor_.b);
  color_->setText(c.name());
  color_->setStyleSheet(QString("background-color: %1; color: %2").arg(c.name(), c.lightness() > 128 ? "black" : "white"));
}

}  // namespace zbuf::viewer
