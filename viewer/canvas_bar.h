// The bar above the canvases: the zoom every canvas shares (fit, 1:1, 2x, 4x, 8x), the
// magnifier, the trackball way of turning the view, and the comparison's "Next difference"
// by class (docs/viewer.md). It only says what the user chose; the window zooms, turns and
// steps, and shows here where it got to.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QWidget>

#include "harness/compare.h"

namespace zbuf::viewer {

// The choices of "Next difference": 0, every real error; then one class each, named as the
// harness names them.
QStringList differenceChoices();
// Among the comparison's pixel classes (raster order), the next pixel of choice `choice` after
// pixel `after` (without one: the first), around to the first past the last: its index, its
// rank among them (from 1) and how many there are; nullopt when there is none.
struct DifferenceStep {
  std::size_t pixel = 0, rank = 0, count = 0;
};
std::optional<DifferenceStep> nextDifference(const std::vector<PixelClass>& classes, int choice,
                                             std::optional<std::size_t> after);

class CanvasBar : public QWidget {
  Q_OBJECT
 public:
  // `differenceClasses`: the box's choices, the first one every real error.
  CanvasBar(const QStringList& differenceClasses, QWidget* parent = nullptr);

  int zoomIndex() const { return zoom_->currentIndex(); }
  void setZoomIndex(int index) { zoom_->setCurrentIndex(index); }
  // One step through the zoom's choices, up or down, staying within them.
  void stepZoom(int delta);
  void showZoomScale(double scale);  // what fit gives, as a percentage
  bool trackball() const { return trackball_->isChecked(); }
  int differenceClass() const { return differenceClass_->currentIndex(); }
  QString differenceClassName() const { return differenceClass_->currentText(); }
  // Whether the frame shown has a comparison to step through.
  void setComparing(bool on);
  void showDifference(const QString& text) { difference_->setText(text); }

 signals:
  void zoomChosen(int index);
  void magnifierToggled(bool on);
  void trackballToggled(bool on);
  void nextDifferenceRequested();
  void differenceClassChanged();

 private:
  QComboBox *zoom_ = nullptr, *differenceClass_ = nullptr;
  QLabel *zoomScale_ = nullptr, *difference_ = nullptr;
  QCheckBox *magnifier_ = nullptr, *trackball_ = nullptr;
  QPushButton* nextDifference_ = nullptr;
};

}  // namespace zbuf::viewer
