// A canvas of the viewer: shows one picture at one screen pixel per image pixel (so a
// pixel under the mouse is a pixel of the render) and reports the pixel under the mouse.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include <QImage>
#include <QWidget>

namespace zbuf::viewer {

class Canvas : public QWidget {
  Q_OBJECT
 public:
  Canvas(const QString& name, const QString& title, QWidget* parent = nullptr);

  void setImage(QImage image);
  const QImage& image() const { return image_; }
  const QString& title() const { return title_; }
  QSize sizeHint() const override;
  // Drawn over the picture (the 3D widgets of the selected node); empty: nothing.
  void setOverlay(std::function<void(QPainter&)> paint);
  // The paint tool's brush, outlined at the mouse while it is over the canvas; 0: none.
  void setBrushRadius(double radius);

 signals:
  // Raster pixel: column x, row y from the top.
  void hovered(int x, int y);
  void clicked(int x, int y);
  // The left button's press, moves while it is down, and release, in canvas coordinates
  // (one unit per pixel, y down), for the widgets' drags.
  void pressed(QPointF position, Qt::KeyboardModifiers modifiers);
  void dragged(QPointF position, Qt::KeyboardModifiers modifiers);
  void released(QPointF position);
  // A key pressed while the canvas has focus (the drag constraints X, Y, Z, N).
  void keyPressed(int key);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  bool pixelAt(const QPointF& position, int& x, int& y) const;

  QString title_;
  QImage image_;
  std::function<void(QPainter&)> overlay_;
  bool dragging_ = false;
  double brushRadius_ = 0;
  std::optional<QPointF> mouse_;  // where the mouse is over the canvas, for the brush outline
};

// RGB8, top row first, as a QImage (deep copy).
QImage toQImage(int width, int height, const std::vector<std::uint8_t>& rgb);

}  // namespace zbuf::viewer
