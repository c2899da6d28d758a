// The Render tab: the canvas size and the samples per pixel (contract section 6) with size
// presets, and the switches: auto-redraw, progressive passes, the colour mode, the shading,
// the depth format, the frustum rule (contract 4.3) and the comparison with OpenGL and its
// driver. In: the viewing state it sets; out: the state's values after each change, and what
// the window reads when it asks for a frame (auto-redraw, progressive, compare).
#pragma once

#include <functional>
#include <map>

#include <QCheckBox>
#include <QComboBox>
#include <QSize>
#include <QWidget>

#include "renderer/session/viewing_state.h"
#include "viewer/slider_row.h"

namespace zbuf::viewer {

class RenderPanel : public QWidget {
  Q_OBJECT
 public:
  // The switches start as the command line set them; `driver` is OSMesa's (llvmpipe, softpipe).
  RenderPanel(ViewingState& state, bool autoRedraw, bool progressive, const QString& driver,
              QWidget* parent = nullptr);

  // Shows the state's canvas, samples and modes; with `recentre`, the tracks laid out again.
  void showState(bool recentre);
  // What "fit the window" sizes the canvas to: the colour canvas's pane.
  void setPaneSize(std::function<QSize()> paneSize) { paneSize_ = std::move(paneSize); }

  bool autoRedraw() const { return autoRedraw_->isChecked(); }
  bool progressive() const { return progressive_->isChecked(); }
  // The comparison asked for, and possible (this build has OSMesa).
  bool compare() const { return compare_->isChecked() && compare_->isEnabled(); }
  void setCompare(bool on) { compare_->setChecked(on); }
  void toggleCompare() { compare_->toggle(); }
  // The driver box back to `driver`, without a signal (OSMesa keeps the one it chose first).
  void showDriver(const QString& driver);

 signals:
  void edited();                         // the state changed
  void refused(const QString& why);      // the state refused a change and is as it was
  void notANumber(const QString& what);  // a typed value that is not a number
  void compareToggled(bool on);
  void driverChosen(const QString& driver);

 private:
  void setSlider(const QString& name, double value);
  void setSize(QSize size);

  ViewingState& state_;
  std::function<QSize()> paneSize_;
  std::map<QString, SliderRow*> sliders_;
  QComboBox *sizePreset_ = nullptr, *colorMode_ = nullptr, *shading_ = nullptr, *depthFormat_ = nullptr,
            *driver_ = nullptr;
  QCheckBox *autoRedraw_ = nullptr, *progressive_ = nullptr, *clip_ = nullptr, *compare_ = nullptr;
};

}  // namespace zbuf::viewer
