// Under the canvases, in a pane of fixed height: what the frame counted (the contract's
// counts), the comparison with OpenGL by pixel class, and the pixel under the mouse (its
// triangle, colour and depth). Their texts change with every frame and never move a canvas.
#pragma once

#include <QLabel>
#include <QScrollArea>

namespace zbuf::viewer {

class InspectorPanel : public QScrollArea {
  Q_OBJECT
 public:
  explicit InspectorPanel(QWidget* parent = nullptr);

  void showCounts(const QString& text) { counts_->setText(text); }
  void showComparison(const QString& text) { comparison_->setText(text); }
  void showPixel(const QString& text) { pixel_->setText(text); }
  QString pixelText() const { return pixel_->text(); }

 private:
  QLabel *counts_ = nullptr, *comparison_ = nullptr, *pixel_ = nullptr;
};

}  // namespace zbuf::viewer
