// Under the canvases, in a pane of fixed height: what the frame counted (the contract's
// counts), the comparison with OpenGL by pixel class, and the pixel under the mouse (its
// triangle, colour and depth). Their texts change with every frame and never move a canvas.
#pragma once

#include <QLabel>
#include <QScrollArea>

#include "viewer/render_worker.h"

namespace zbuf::viewer {

class InspectorPanel : public QScrollArea {
  Q_OBJECT
 public:
  explicit InspectorPanel(QWidget* parent = nullptr);

  // The frame's counts (contract section 4) and, with the comparison, OpenGL's renderer and
  // the pixels by class with the verdict.
  void showFrame(const Frame& frame);
  // Pixel (x, y) of the frame (column, row from the top): its raster and GL coordinates, its
  // colour, the triangle that wrote it (index, object, polygon), its depth as z24 and f32,
  // and OpenGL's and the comparison's. False, and nothing shown, off the frame.
  bool showPixel(const Frame& frame, int x, int y);
  QString pixelText() const { return pixel_->text(); }

 private:
  QLabel *counts_ = nullptr, *comparison_ = nullptr, *pixel_ = nullptr;
};

}  // namespace zbuf::viewer
