// The Render tab. See render_panel.h.
#include "viewer/render_panel.h"

#include <algorithm>

#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "renderer/scene/triangle_colors.h"
#include "viewer/name_list.h"
#include "viewer/render_worker.h"

namespace zbuf::viewer {
namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

RenderPanel::RenderPanel(ViewingState& state, bool autoRedraw, bool progressive, const QString& driver,
                         QWidget* parent)
    : QWidget(parent), state_(state) {
  setObjectName("renderPanel");
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(0, 0, 0, 0);

  auto* canvasBox = new QGroupBox("Canvas and samples", this);
  auto* canvasColumn = new QVBoxLayout(canvasBox);
  const auto slid = [this](const QString& name, double v) { setSlider(name, v); };
  const auto typo = [this](const QString& message) { emit notANumber(message); };
  sliders_ = addSliderRows(canvasColumn, canvasBox, {
      {"width", "width", "Canvas width in pixels"},
      {"height", "height", "Canvas height in pixels"},
      {"samples", "samples/pixel", "Samples per pixel: shifted passes, box-filtered (contract section 6)"}}, slid, typo);
  sizePreset_ = new QComboBox(canvasBox);
  sizePreset_->setObjectName("sizePreset");
  sizePreset_->addItems({"size preset...", "100 x 100", "300 x 300", "512 x 512", "1024 x 1024", "fit the window"});
  connect(sizePreset_, &QComboBox::activated, this, [this](int index) {
    QSize size;
    switch (index) {
      case 1: size = {100, 100}; break;
      case 2: size = {300, 300}; break;
      case 3: size = {512, 512}; break;
      case 4: size = {1024, 1024}; break;
      case 5: size = paneSize_ ? paneSize_() : QSize(); break;
      default: return;
    }
    sizePreset_->setCurrentIndex(0);
    setSize(size);
  });
  canvasColumn->addWidget(sizePreset_);
  column->addWidget(canvasBox);

  auto* switches = new QGroupBox("Switches", this);
  auto* form = new QFormLayout(switches);
  autoRedraw_ = new QCheckBox("redraw on every change while a redraw takes under 50 ms", switches);
  autoRedraw_->setToolTip("Off, or a redraw slower than 50 ms: a change marks the picture out of date (in the status "
                          "bar) until Redraw. The mouse's navigation always redraws. --auto-redraw: on every change, "
                          "however slow");
  autoRedraw_->setObjectName("autoRedraw");
  autoRedraw_->setChecked(autoRedraw);
  form->addRow("Auto-redraw", autoRedraw_);
  progressive_ = new QCheckBox("show each supersampling pass", switches);
  progressive_->setObjectName("progressive");
  progressive_->setChecked(progressive);
  form->addRow("Progressive", progressive_);
  colorMode_ = new QComboBox(switches);
  colorMode_->setObjectName("colorMode");
  colorMode_->addItems(namesOf(kColorModeNames));
  form->addRow("Colours", colorMode_);
  shading_ = new QComboBox(switches);
  shading_->setObjectName("shading");
  shading_->addItems(namesOf(kShadingNames));
  shading_->setToolTip("--shading: flat, one colour per triangle (the contract's), or smooth, the vertices' colours "
                       "interpolated as GL_SMOOTH (material and shaded colours; docs/shading.md)");
  form->addRow("Shading", shading_);
  depthFormat_ = new QComboBox(switches);
  depthFormat_->setObjectName("depthFormat");
  depthFormat_->addItems(namesOf(kDepthFormatNames));
  form->addRow("Depth format", depthFormat_);
  clip_ = new QCheckBox("clip as OpenGL does (else discard)", switches);
  clip_->setObjectName("clip");
  clip_->setToolTip("Contract 4.3: --frustum clip cuts triangles at the frustum's planes; discard (the handout's "
                    "rule) drops any triangle with a vertex on or outside it");
  form->addRow("Frustum", clip_);
  compare_ = new QCheckBox("Compare with OpenGL", switches);
  compare_->setObjectName("compare");
  compare_->setEnabled(RenderWorker::referenceAvailable());
  if (!RenderWorker::referenceAvailable()) compare_->setToolTip("built without OSMesa");
  driver_ = new QComboBox(switches);
  driver_->setObjectName("driver");
  driver_->addItems(namesOf(kReferenceDriverNames));
  driver_->setCurrentText(driver);
  driver_->setToolTip("OSMesa picks its driver once per process: to change it, restart with --driver");
  auto* compareRow = new QHBoxLayout;
  compareRow->addWidget(compare_);
  compareRow->addWidget(driver_);
  form->addRow("OpenGL", compareRow);
  column->addWidget(switches);

  connect(clip_, &QCheckBox::toggled, this, [this](bool on) {
    state_.setFrustumMode(on ? FrustumMode::Clip : FrustumMode::Discard);
    emit edited();
  });
  connect(colorMode_, &QComboBox::currentTextChanged, this, [this](const QString& t) {
    if (auto m = parseColorMode(t.toStdString())) state_.setColorMode(*m);
    emit edited();
  });
  connect(shading_, &QComboBox::currentTextChanged, this, [this](const QString& t) {
    if (auto s = parseShading(t.toStdString())) state_.setShading(*s);
    emit edited();
  });
  connect(depthFormat_, &QComboBox::currentTextChanged, this, [this](const QString& t) {
    if (auto f = parseDepthFormat(t.toStdString())) state_.setDepthFormat(*f);
    emit edited();
  });
  connect(compare_, &QCheckBox::toggled, this, &RenderPanel::compareToggled);
  connect(driver_, &QComboBox::currentTextChanged, this, &RenderPanel::driverChosen);
}

void RenderPanel::showDriver(const QString& driver) {
  QSignalBlocker block(driver_);
  driver_->setCurrentText(driver);
}

void RenderPanel::setSlider(const QString& name, double value) {
  try {
    if (name == "samples") {
      state_.setSamples(int(value));
    } else {
      ViewParams v = state_.view();
      (name == "width" ? v.width : v.height) = int(value);
      state_.setView(v);
    }
  } catch (const ViewError& e) {
    emit refused(q(e.what()) + " - the view is as it was");
    return;
  }
  emit edited();
}

void RenderPanel::setSize(QSize size) {
  try {
    state_.setCanvasSize(std::max(1, size.width()), std::max(1, size.height()));
  } catch (const ViewError& e) {
    emit refused(q(e.what()));
    return;
  }
  emit edited();
}

void RenderPanel::showState(bool recentre) {
  const ViewParams& v = state_.view();
  if (recentre) {
    SliderMapping size = SliderMapping::linear(100, 4096);
    size.integer = true;
    sliders_["width"]->setMapping(size);
    sliders_["height"]->setMapping(size);
    SliderMapping samples = SliderMapping::linear(1, 66);
    samples.integer = true;
    sliders_["samples"]->setMapping(samples);
  }
  sliders_["width"]->setValue(double(v.width));
  sliders_["height"]->setValue(double(v.height));
  sliders_["samples"]->setValue(double(state_.samples()));
  QSignalBlocker a(clip_), b(colorMode_), c(shading_), d(depthFormat_);
  clip_->setChecked(state_.frustumMode() == FrustumMode::Clip);
  colorMode_->setCurrentText(q(std::string(toString(state_.colorMode()))));
  shading_->setCurrentText(q(std::string(toString(state_.shading()))));
  depthFormat_->setCurrentText(q(std::string(toString(state_.depthFormat()))));
}

}  // namespace zbuf::viewer
