// A canvas of the viewer. See canvas.h.
#include "viewer/canvas.h"

#include <cstring>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPen>

namespace zbuf::viewer {

Canvas::Canvas(const QString& name, const QString& title, QWidget* parent) : QWidget(parent), title_(title) {
  setObjectName("canvas-" + name);
  setMouseTracking(true);
  setFocusPolicy(Qt::ClickFocus);  // for the keys that constrain a drag (viewer/hierarchy_tools.h)
  setToolTip(title);
}

void Canvas::setImage(QImage image) {
  image_ = std::move(image);
  setFixedSize(image_.isNull() ? QSize(100, 100) : image_.size());
  update();
}

QSize Canvas::sizeHint() const { return image_.isNull() ? QSize(100, 100) : image_.size(); }

void Canvas::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  if (image_.isNull()) {
    painter.fillRect(rect(), Qt::black);
    return;
  }
  painter.drawImage(0, 0, image_);
  if (overlay_) {
    painter.setRenderHint(QPainter::Antialiasing);
    overlay_(painter);
  }
  if (brushRadius_ > 0 && mouse_) {
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(QColor(0, 0, 0, 160), 3));
    painter.drawEllipse(*mouse_, brushRadius_, brushRadius_);
    painter.setPen(QPen(Qt::white, 1));
    painter.drawEllipse(*mouse_, brushRadius_, brushRadius_);
  }
}

void Canvas::setBrushRadius(double radius) {
  brushRadius_ = radius;
  update();
}

void Canvas::leaveEvent(QEvent* event) {
  mouse_.reset();
  if (brushRadius_ > 0) update();
  QWidget::leaveEvent(event);
}

void Canvas::setOverlay(std::function<void(QPainter&)> paint) {
  overlay_ = std::move(paint);
  update();
}

bool Canvas::pixelAt(const QPointF& position, int& x, int& y) const {
  x = int(position.x());
  y = int(position.y());
  return !image_.isNull() && x >= 0 && y >= 0 && x < image_.width() && y < image_.height();
}

void Canvas::mouseMoveEvent(QMouseEvent* event) {
  mouse_ = event->position();
  if (brushRadius_ > 0) update();
  int x, y;
  if (pixelAt(event->position(), x, y)) emit hovered(x, y);
  if (dragging_ && (event->buttons() & Qt::LeftButton)) emit dragged(event->position(), event->modifiers());
}

void Canvas::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  dragging_ = true;
  emit pressed(event->position(), event->modifiers());
  int x, y;
  if (pixelAt(event->position(), x, y)) emit clicked(x, y);
}

void Canvas::keyPressEvent(QKeyEvent* event) {
  emit keyPressed(event->key());
  QWidget::keyPressEvent(event);
}

void Canvas::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || !dragging_) return;
  dragging_ = false;
  emit released(event->position());
}

QImage toQImage(int width, int height, const std::vector<std::uint8_t>& rgb) {
  QImage image(width, height, QImage::Format_RGB888);
  if (rgb.size() < std::size_t(width) * std::size_t(height) * 3) {
    image.fill(Qt::black);
    return image;
  }
  for (int row = 0; row < height; ++row)
    std::memcpy(image.scanLine(row), rgb.data() + std::size_t(row) * std::size_t(width) * 3, std::size_t(width) * 3);
  return image;
}

}  // namespace zbuf::viewer
