// The View tab: the handout's sliders (d1, d2, fov, the rotations and translations about the
// frustum centre; contract section 2), Fit view, and the projection with its parameters and
// presets (contract 2b). In: the viewing state it sets; out: the state's view as it is after
// each change, and signals that say whether the state took the change.
#pragma once

#include <map>

#include <QComboBox>
#include <QWidget>

#include "renderer/session/viewing_state.h"
#include "viewer/slider_row.h"

namespace zbuf::viewer {

class ViewPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ViewPanel(ViewingState& state, QWidget* parent = nullptr);

  // Shows the state's view. With `recentre`, the tracks are laid out around it again (a new
  // scene, or the view reset): the translations span the scene's size.
  void showState(bool recentre);

 signals:
  void edited();                         // the state's view changed
  void refused(const QString& why);      // the state refused a change and is as it was
  void notANumber(const QString& what);  // a typed value that is not a number
  void fitRequested();

 private:
  void setSlider(const QString& name, double value);
  void setProjection(const ProjectionParams& projection);

  ViewingState& state_;
  std::map<QString, SliderRow*> sliders_;
  QComboBox *projection_ = nullptr, *preset_ = nullptr, *face_ = nullptr;
};

}  // namespace zbuf::viewer
