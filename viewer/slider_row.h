// One of the viewer's sliders: its name, a track (viewer/slider_mapping.h) and the value as
// an editable number. It only reports what the user did; the window decides what the value
// means and puts the state's value back (setValue), so the state stays the one truth.
#pragma once

#include <functional>
#include <map>
#include <vector>

#include <QLabel>
#include <QLayout>
#include <QLineEdit>
#include <QSlider>
#include <QWidget>

#include "renderer/session/viewing_state.h"
#include "viewer/slider_mapping.h"

namespace zbuf::viewer {

class SliderRow : public QWidget {
  Q_OBJECT
 public:
  SliderRow(const QString& name, const QString& label, const QString& tip, QWidget* parent = nullptr);

  void setMapping(const SliderMapping& mapping);
  const SliderMapping& mapping() const { return mapping_; }
  // Shows the value without reporting it.
  void setValue(double value);
  double value() const { return value_; }
  QSlider* slider() const { return slider_; }
  QLineEdit* field() const { return field_; }

 signals:
  // The user moved the handle or finished typing a number.
  void edited(double value);
  // The user typed something that is not a number.
  void invalid(const QString& text);

 private:
  SliderMapping mapping_;
  double value_ = 0;
  QString shown_;  // the field's text as last set: unchanged text is no edit
  QSlider* slider_;
  QLineEdit* field_;
};

// Rows of sliders made and added to `layout` in order, by name (a row's objectName is
// "slider-NAME"). A row's edit goes to `edited` with its name; text typed in it that is not a
// number goes to `notANumber` as the message to show ("d1: 'x' is not a number").
struct SliderSpec {
  QString name, label, tip;
};
std::map<QString, SliderRow*> addSliderRows(QLayout* layout, QWidget* parent, const std::vector<SliderSpec>& rows,
                                            const std::function<void(const QString& name, double value)>& edited,
                                            const std::function<void(const QString& message)>& notANumber);

// How far the tracks that follow the scene reach (the translations, the lens): the diagonal
// of its bounds, two radii of its bounding sphere; d1 when it has no finite bounds.
double sceneReach(const ViewingState& state);

}  // namespace zbuf::viewer
