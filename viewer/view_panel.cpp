// The View tab. See view_panel.h.
#include "viewer/view_panel.h"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "renderer/session/render_options.h"
#include "viewer/name_list.h"

namespace zbuf::viewer {
namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

ViewPanel::ViewPanel(ViewingState& state, QWidget* parent) : QWidget(parent), state_(state) {
  setObjectName("viewPanel");
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(0, 0, 0, 0);

  auto* view = new QGroupBox("View (contract section 2)", this);
  auto* viewColumn = new QVBoxLayout(view);
  const auto slid = [this](const QString& name, double v) { setSlider(name, v); };
  const auto typo = [this](const QString& message) { emit notANumber(message); };
  sliders_ = addSliderRows(viewColumn, view, {
      {"d1", "d1", "Observer to the frustum centre (logarithmic track)"},
      {"d2", "d2", "Near plane to far plane, less than 2 d1 (logarithmic track)"},
      {"fov", "fov (deg)", "Full vertical field of view, degrees"},
      {"rx", "rotate x", "Rotation about x, degrees, about the frustum centre"},
      {"ry", "rotate y", "Rotation about y, degrees"},
      {"rz", "rotate z", "Rotation about z, degrees"},
      {"tx", "translate x", "Translation along x, after the rotations"},
      {"ty", "translate y", "Translation along y"},
      {"tz", "translate z", "Translation along z"}}, slid, typo);
  auto* fit = new QPushButton("Fit view (F)", view);
  fit->setObjectName("fitView");
  fit->setToolTip("d1, d2 and the translation chosen so that the whole scene is inside the view volume; "
                  "the rotations stay");
  connect(fit, &QPushButton::clicked, this, &ViewPanel::fitRequested);
  viewColumn->addWidget(fit);
  column->addWidget(view);

  auto* projectionBox = new QGroupBox("Projection (contract section 2b)", this);
  auto* projectionColumn = new QVBoxLayout(projectionBox);
  auto* projectionRow = new QHBoxLayout;
  projection_ = new QComboBox(projectionBox);
  projection_->setObjectName("projection");
  projection_->addItems(namesOf(kProjectionNames));
  preset_ = new QComboBox(projectionBox);
  preset_->setObjectName("projectionPreset");
  preset_->addItems({"preset...", "front", "side", "top", "isometric", "cavalier", "cabinet"});
  preset_->setToolTip("front: orthographic; side and top: axonometric (0, -90) and (90, 0), the model's zy "
                      "and xz faces; isometric; cavalier and cabinet: oblique on the xy face");
  face_ = new QComboBox(projectionBox);
  face_->setObjectName("face");
  face_->addItems(namesOf(kObliqueFaceNames));
  face_->setToolTip("Oblique: the model's face parallel to the picture plane");
  projectionRow->addWidget(projection_, 1);
  projectionRow->addWidget(preset_, 1);
  projectionRow->addWidget(new QLabel("face", projectionBox));
  projectionRow->addWidget(face_);
  projectionColumn->addLayout(projectionRow);
  sliders_.merge(addSliderRows(projectionColumn, projectionBox, {
      {"alpha", "axo. alpha", "Axonometric: Q = Rx(alpha) Ry(beta); the turn about x, degrees"},
      {"beta", "axo. beta", "Axonometric: the turn about y, degrees"},
      {"length", "oblique L", "Oblique: the foreshortening of receding lines (cavalier 1, cabinet 1/2)"},
      {"phi", "oblique phi", "Oblique: the angle of receding lines, degrees"}}, slid, typo));
  column->addWidget(projectionBox);

  connect(projection_, &QComboBox::currentTextChanged, this, [this](const QString& t) {
    ProjectionParams p = state_.view().projection;
    if (auto kind = parseProjection(t.toStdString())) p.kind = *kind;
    setProjection(p);
  });
  connect(face_, &QComboBox::currentTextChanged, this, [this](const QString& t) {
    ProjectionParams p = state_.view().projection;
    if (auto face = parseObliqueFace(t.toStdString())) p.face = *face;
    setProjection(p);
  });
  connect(preset_, &QComboBox::activated, this, [this](int index) {
    const QString preset = preset_->itemText(index);
    preset_->setCurrentIndex(0);
    ProjectionParams p = state_.view().projection;
    p.face = ObliqueFace::XY;
    if (preset == "front") p.kind = Projection::Orthographic;
    else if (preset == "side") p.kind = Projection::Axonometric, p.alpha = 0, p.beta = -90;
    else if (preset == "top") p.kind = Projection::Axonometric, p.alpha = 90, p.beta = 0;
    else if (preset == "isometric") p.kind = Projection::Axonometric, parseAxonometric("isometric", p);
    else if (preset == "cavalier" || preset == "cabinet") p.kind = Projection::Oblique, parseOblique(preset.toStdString(), p);
    else return;
    setProjection(p);
  });
}

void ViewPanel::setSlider(const QString& name, double value) {
  ViewParams v = state_.view();
  if (name == "d1") v.d1 = value;
  else if (name == "d2") v.d2 = value;
  else if (name == "fov") v.fov = value;
  else if (name == "rx") v.rx = value;
  else if (name == "ry") v.ry = value;
  else if (name == "rz") v.rz = value;
  else if (name == "tx") v.tx = value;
  else if (name == "ty") v.ty = value;
  else if (name == "tz") v.tz = value;
  else if (name == "alpha") v.projection.alpha = value;
  else if (name == "beta") v.projection.beta = value;
  else if (name == "length") v.projection.length = value;
  else if (name == "phi") v.projection.phi = value;
  try {
    state_.setView(v);
  } catch (const ViewError& e) {
    emit refused(q(e.what()) + " - the view is as it was");
    return;
  }
  emit edited();
}

void ViewPanel::setProjection(const ProjectionParams& projection) {
  try {
    state_.setProjection(projection);
  } catch (const ViewError& e) {
    emit refused(q(e.what()) + " - the view is as it was");
    return;
  }
  emit edited();
}

void ViewPanel::showState(bool recentre) {
  const ViewParams& v = state_.view();
  if (recentre) {
    const double reach = sceneReach(state_);
    sliders_["d1"]->setMapping(SliderMapping::logarithmic(v.d1, 50));
    sliders_["d2"]->setMapping(SliderMapping::logarithmic(v.d2, 50));
    sliders_["fov"]->setMapping(SliderMapping::linear(1, 179));
    for (const char* r : {"rx", "ry", "rz"}) sliders_[r]->setMapping(SliderMapping::linear(-180, 180));
    for (const char* t : {"tx", "ty", "tz"}) sliders_[t]->setMapping(SliderMapping::linear(-reach, reach));
    sliders_["alpha"]->setMapping(SliderMapping::linear(-90, 90));
    sliders_["beta"]->setMapping(SliderMapping::linear(-180, 180));
    sliders_["length"]->setMapping(SliderMapping::linear(0, 2));
    sliders_["phi"]->setMapping(SliderMapping::linear(0, 360));
  }
  const std::pair<const char*, double> values[] = {
      {"d1", v.d1}, {"d2", v.d2}, {"fov", v.fov}, {"rx", v.rx}, {"ry", v.ry}, {"rz", v.rz}, {"tx", v.tx},
      {"ty", v.ty}, {"tz", v.tz}, {"alpha", v.projection.alpha}, {"beta", v.projection.beta},
      {"length", v.projection.length}, {"phi", v.projection.phi}};
  for (const auto& [name, value] : values) sliders_[name]->setValue(value);
  QSignalBlocker a(projection_), b(face_);
  projection_->setCurrentText(q(std::string(toString(v.projection.kind))));
  face_->setCurrentText(q(std::string(toString(v.projection.face))));
  const bool axo = v.projection.kind == Projection::Axonometric, oblique = v.projection.kind == Projection::Oblique;
  sliders_["alpha"]->setEnabled(axo);
  sliders_["beta"]->setEnabled(axo);
  sliders_["length"]->setEnabled(oblique);
  sliders_["phi"]->setEnabled(oblique);
  face_->setEnabled(oblique);
}

}  // namespace zbuf::viewer
