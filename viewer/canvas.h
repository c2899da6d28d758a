// A canvas of the viewer: shows one picture at one screen pixel per image pixel (so a
// pixel under the mouse is a pixel of the render) and reports the pixel under the mouse.
#pragma once

#include <cstdint>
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

 signals:
  // Raster pixel: column x, row y from the top.
  void hovered(int x, int y);
  void clicked(int x, int y);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  bool pixelAt(const QPointF& position, int& x, int& y) const;

  QString title_;
  QImage image_;
};

// RGB8, top row first, as a QImage (deep copy).
QImage toQImage(int width, int height, const std::vector<std::uint8_t>& rgb);

}  // namespace zbuf::viewer
