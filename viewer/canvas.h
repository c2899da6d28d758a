// A canvas of the viewer: shows one picture at a zoom (fit to the pane, 1:1, 2x, 4x, 8x; the
// pixels drawn nearest-neighbour, so a pixel on screen is a pixel of the render) and reports
// the mouse in the picture's pixels: hovering, clicks, the left button's drags for the tools,
// and the navigation buttons and the wheel in screen pixels. A magnifier and a marked pixel
// may be drawn over it.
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
  // Screen pixels per picture pixel (> 0); the widget is the picture's size times it.
  void setZoom(double scale);
  double zoom() const { return zoom_; }
  // Drawn over the picture in picture pixels (the 3D widgets of the selected node); empty: nothing.
  void setOverlay(std::function<void(QPainter&)> paint);
  // The paint tool's brush, outlined at the mouse while it is over the canvas; 0: none.
  void setBrushRadius(double radius);
  // A box of 8x pixels around the mouse, beside it, while it is over the canvas.
  void setMagnifier(bool on);
  // A picture pixel outlined (the difference "Next difference" went to); nullopt: none.
  void setMarker(std::optional<QPoint> pixel);

 signals:
  // Picture pixel: column x, row y from the top.
  void hovered(int x, int y);
  void clicked(int x, int y);
  // The left button's press, moves while it is down, and release, in picture coordinates
  // (one unit per pixel, y down, whatever the zoom), for the tools' drags.
  void pressed(QPointF position, Qt::KeyboardModifiers modifiers);
  void dragged(QPointF position, Qt::KeyboardModifiers modifiers);
  void released(QPointF position);
  // Any button's press, the mouse's moves while buttons are down, and the release, in
  // screen pixels (navigation: how far the mouse went, whatever the zoom).
  void buttonPressed(Qt::MouseButton button, QPointF screen, Qt::KeyboardModifiers modifiers);
  void buttonMoved(Qt::MouseButtons buttons, QPointF screen, Qt::KeyboardModifiers modifiers);
  void buttonReleased(Qt::MouseButton button, QPointF screen);
  // The wheel, in notches (positive: away from the user), with the keys held.
  void wheelTurned(double notches, Qt::KeyboardModifiers modifiers);
  // A key pressed while the canvas has focus (the drag constraints X, Y, Z, N).
  void keyPressed(int key);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  bool pixelAt(const QPointF& position, int& x, int& y) const;
  QPointF toPicture(const QPointF& position) const { return position / zoom_; }
  void resizeToPicture();

  QString title_;
  QImage image_;
  double zoom_ = 1;
  std::function<void(QPainter&)> overlay_;
  bool dragging_ = false;
  bool magnifier_ = false;
  double brushRadius_ = 0;
  std::optional<QPoint> marker_;
  std::optional<QPointF> mouse_;  // where the mouse is over the canvas, in widget pixels
};

// RGB8, top row first, as a QImage (deep copy).
QImage toQImage(int width, int height, const std::vector<std::uint8_t>& rgb);

}  // namespace zbuf::viewer
