// The bar above the canvases: the zoom every canvas shares (fit, 1:1, 2x, 4x, 8x), the
// magnifier, the trackball way of turning the view, and the comparison's "Next difference"
// by class (docs/viewer.md). It only says what the user chose; the window zooms, turns and
// steps, and shows here where it got to.
#pragma once

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QWidget>

namespace zbuf::viewer {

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
