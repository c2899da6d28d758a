// The Animation tab. See timeline_panel.h.
#include "viewer/timeline_panel.h"

#include <cmath>

#include <QGroupBox>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace zbuf::viewer {

TimelinePanel::TimelinePanel(ViewingState& state, QWidget* parent) : QWidget(parent), state_(state) {
  setObjectName("timelinePanel");
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(0, 0, 0, 0);
  auto* box = new QGroupBox("Depth of field, motion blur, animation", this);
  auto* boxColumn = new QVBoxLayout(box);
  const auto slid = [this](const QString& name, double v) { setSlider(name, v); };
  const auto typo = [this](const QString& message) { emit notANumber(message); };
  sliders_ = addSliderRows(boxColumn, box, {
      {"aperture", "aperture", "Depth of field: the lens radius in world units (0: a pinhole, everything sharp); "
                               "one lens point per sample pass"},
      {"focus", "focus", "Depth of field: the distance from the eye of the plane that stays sharp"},
      {"shutter", "shutter", "Motion blur: how long the shutter stays open from the frame's time, in frames; "
                             "one time per sample pass (needs keyframes or --motion)"}}, slid, typo);
  auto* buttons = new QHBoxLayout;
  prevFrame_ = new QPushButton("<", box);
  prevFrame_->setObjectName("prevFrame");
  prevFrame_->setToolTip("The frame before (Ctrl+Left)");
  play_ = new QPushButton("Play", box);
  play_->setObjectName("play");
  play_->setCheckable(true);
  play_->setToolTip("Play the keyframed animation, each frame drawn before the next (Ctrl+P)");
  nextFrame_ = new QPushButton(">", box);
  nextFrame_->setObjectName("nextFrame");
  nextFrame_->setToolTip("The frame after (Ctrl+Right)");
  timeline_ = new QSlider(Qt::Horizontal, box);
  timeline_->setObjectName("timeline");
  timeline_->setToolTip("The frame drawn");
  clearKeys_ = new QPushButton("Clear keys", box);
  clearKeys_->setObjectName("clearKeys");
  clearKeys_->setToolTip("Forget the keyframes: nothing moves");
  for (QWidget* w : std::initializer_list<QWidget*>{prevFrame_, play_, nextFrame_, clearKeys_}) buttons->addWidget(w);
  boxColumn->addWidget(timeline_);
  boxColumn->addLayout(buttons);
  frameLabel_ = new QLabel(box);
  frameLabel_->setObjectName("frame");
  frameLabel_->setWordWrap(true);
  boxColumn->addWidget(frameLabel_);
  column->addWidget(box);
  connect(prevFrame_, &QPushButton::clicked, this, [this] { emit stepRequested(-1); });
  connect(nextFrame_, &QPushButton::clicked, this, [this] { emit stepRequested(1); });
  connect(play_, &QPushButton::toggled, this, &TimelinePanel::playToggled);
  connect(clearKeys_, &QPushButton::clicked, this, &TimelinePanel::clearRequested);
  connect(timeline_, &QSlider::valueChanged, this, &TimelinePanel::frameChosen);
}

void TimelinePanel::setSlider(const QString& name, double value) {
  try {
    if (name == "shutter") {
      state_.setShutter(value);
    } else {
      DepthOfField dof = state_.depthOfField();
      (name == "aperture" ? dof.aperture : dof.focus) = value;
      state_.setDepthOfField(dof);
    }
  } catch (const ViewError& e) {
    emit refused(QString::fromStdString(e.what()) + " - the view is as it was");
    return;
  }
  emit edited();
}

void TimelinePanel::showState(bool recentre, std::pair<int, int> range) {
  const ViewParams& v = state_.view();
  if (recentre) {
    const double reach = sceneReach(state_);
    // The lens up to a quarter of the scene's size; the focus about the frustum centre,
    // where it starts (a lens of radius 0 until the aperture moves).
    sliders_["aperture"]->setMapping(SliderMapping::linear(0, reach / 4));
    sliders_["focus"]->setMapping(SliderMapping::logarithmic(v.d1, 10));
    sliders_["shutter"]->setMapping(SliderMapping::linear(0, 1));
  }
  sliders_["aperture"]->setValue(state_.depthOfField().aperture);
  sliders_["focus"]->setValue(state_.depthOfField().focus);
  sliders_["shutter"]->setValue(state_.shutter());
  const bool animated = bool(state_.animation());
  {
    QSignalBlocker block(timeline_);
    timeline_->setRange(range.first, range.second);
    timeline_->setValue(int(std::lround(state_.frame())));
  }
  for (QWidget* w : std::initializer_list<QWidget*>{timeline_, play_, prevFrame_, nextFrame_, clearKeys_})
    w->setEnabled(animated);
  sliders_["shutter"]->setEnabled(animated);
  sliders_["focus"]->setEnabled(state_.depthOfField().enabled());
}

void TimelinePanel::showFrameText(const QString& text) { frameLabel_->setText(text); }

void TimelinePanel::showPlaying(bool on) {
  QSignalBlocker block(play_);
  play_->setChecked(on);
  play_->setText(on ? "Pause" : "Play");
}

}  // namespace zbuf::viewer
