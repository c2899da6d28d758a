// The Animation tab: depth of field (the aperture and the focus), motion blur (the shutter)
// and the timeline of a keyframed animation (docs/blur.md, docs/animation.md). In: the viewing
// state it sets; out: the state's lens, shutter and frame, and what the user asks of the
// timeline (a frame, a step, play or pause, clear), which the window's player carries out.
#pragma once

#include <map>
#include <utility>

#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QWidget>

#include "renderer/session/viewing_state.h"
#include "viewer/slider_row.h"

namespace zbuf::viewer {

class TimelinePanel : public QWidget {
  Q_OBJECT
 public:
  explicit TimelinePanel(ViewingState& state, QWidget* parent = nullptr);

  // Shows the state's lens, shutter and frame on the timeline of frames `range` (first, last);
  // with `recentre`, the tracks laid out for the scene's size.
  void showState(bool recentre, std::pair<int, int> range);
  void showFrameText(const QString& text);
  void showPlaying(bool on);  // the button, without a signal
  void togglePlay() { play_->toggle(); }

 signals:
  void edited();                         // the lens or the shutter changed
  void refused(const QString& why);      // the state refused a change and is as it was
  void notANumber(const QString& what);  // a typed value that is not a number
  void frameChosen(int frame);
  void stepRequested(int delta);
  void playToggled(bool on);
  void clearRequested();

 private:
  void setSlider(const QString& name, double value);

  ViewingState& state_;
  std::map<QString, SliderRow*> sliders_;
  QSlider* timeline_ = nullptr;
  QPushButton *play_ = nullptr, *prevFrame_ = nullptr, *nextFrame_ = nullptr, *clearKeys_ = nullptr;
  QLabel* frameLabel_ = nullptr;
};

}  // namespace zbuf::viewer
