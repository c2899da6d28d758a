// A canvas of the viewer. See canvas.h.
#include "viewer/canvas.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPen>
#include <QWheelEvent>

namespace zbuf::viewer {

namespace {
constexpr int kMagnified = 8;       // screen pixels per picture pixel in the magnifier
constexpr int kMagnifierPixels = 21;  // picture pixels across it (odd: the mouse's is the middle one)
}  // namespace

Canvas::Canvas(const QString& name, const QString& title, QWidget* parent) : QWidget(parent), title_(title) {
  setObjectName("canvas-" + name);
  setMouseTracking(true);
  setFocusPolicy(Qt::ClickFocus);  // for the keys that constrain a drag (viewer/hierarchy_tools.h)
  setToolTip(title);
}

void Canvas::setImage(QImage image) {
  image_ = std::move(image);
  resizeToPicture();
  update();
}

void Canvas::setZoom(double scale) {
  if (!(scale > 0) || scale == zoom_) return;
  zoom_ = scale;
  resizeToPicture();
  update();
}

void Canvas::resizeToPicture() {
  setFixedSize(image_.isNull() ? QSize(100, 100)
                               : QSize(std::max(1, int(std::lround(image_.width() * zoom_))),
                                       std::max(1, int(std::lround(image_.height() * zoom_)))));
}

QSize Canvas::sizeHint() const { return size(); }

void Canvas::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  if (image_.isNull()) {
    painter.fillRect(rect(), Qt::black);
    return;
  }
  painter.save();
  painter.scale(zoom_, zoom_);  // without SmoothPixmapTransform: nearest-neighbour pixels
  painter.drawImage(0, 0, image_);
  if (overlay_) {
    painter.setRenderHint(QPainter::Antialiasing);
    overlay_(painter);
  }
  if (marker_) {
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(Qt::black, 0));  // cosmetic: one screen pixel at any zoom
    painter.drawRect(QRectF(marker_->x() - 1.5, marker_->y() - 1.5, 4, 4));
    painter.setPen(QPen(Qt::white, 0));
    painter.drawRect(QRectF(marker_->x() - 0.5, marker_->y() - 0.5, 2, 2));
  }
  painter.restore();
  if (brushRadius_ > 0 && mouse_) {
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(QColor(0, 0, 0, 160), 3));
    painter.drawEllipse(*mouse_, brushRadius_ * zoom_, brushRadius_ * zoom_);
    painter.setPen(QPen(Qt::white, 1));
    painter.drawEllipse(*mouse_, brushRadius_ * zoom_, brushRadius_ * zoom_);
  }
  int x = 0, y = 0;
  if (magnifier_ && mouse_ && pixelAt(*mouse_, x, y)) {
    // Beside the mouse, on the side with room; inside the canvas always (on a canvas too small
    // for both, over the mouse rather than cut off).
    const int side = kMagnified * kMagnifierPixels;
    QPoint at = mouse_->toPoint() + QPoint(24, 24);
    if (at.x() + side > width()) at.setX(int(mouse_->x()) - 24 - side);
    if (at.y() + side > height()) at.setY(int(mouse_->y()) - 24 - side);
    at = QPoint(std::clamp(at.x(), 0, std::max(0, width() - side)), std::clamp(at.y(), 0, std::max(0, height() - side)));
    const QRect box(at, QSize(side, side));
    const QRect source(x - kMagnifierPixels / 2, y - kMagnifierPixels / 2, kMagnifierPixels, kMagnifierPixels);
    painter.fillRect(box, Qt::black);
    painter.drawImage(box, image_, source);  // scaled without smoothing: blocks of 8x8
    painter.setPen(QPen(Qt::white, 1));
    painter.drawRect(box.adjusted(0, 0, -1, -1));
    painter.setPen(QPen(Qt::yellow, 1));
    painter.drawRect(QRect(at + QPoint(kMagnifierPixels / 2 * kMagnified, kMagnifierPixels / 2 * kMagnified),
                           QSize(kMagnified - 1, kMagnified - 1)));
  }
}

void Canvas::setBrushRadius(double radius) {
  brushRadius_ = radius;
  update();
}

void Canvas::setMagnifier(bool on) {
  magnifier_ = on;
  update();
}

void Canvas::setMarker(std::optional<QPoint> pixel) {
  marker_ = pixel;
  update();
}

void Canvas::leaveEvent(QEvent* event) {
  mouse_.reset();
  if (brushRadius_ > 0 || magnifier_) update();
  QWidget::leaveEvent(event);
}

void Canvas::setOverlay(std::function<void(QPainter&)> paint) {
  overlay_ = std::move(paint);
  update();
}

bool Canvas::pixelAt(const QPointF& position, int& x, int& y) const {
  const QPointF p = toPicture(position);
  x = int(std::floor(p.x()));
  y = int(std::floor(p.y()));
  return !image_.isNull() && x >= 0 && y >= 0 && x < image_.width() && y < image_.height();
}

void Canvas::mouseMoveEvent(QMouseEvent* event) {
  mouse_ = event->position();
  if (brushRadius_ > 0 || magnifier_) update();
  int x, y;
  if (pixelAt(event->position(), x, y)) emit hovered(x, y);
  if (event->buttons() != Qt::NoButton) emit buttonMoved(event->buttons(), event->position(), event->modifiers());
  if (dragging_ && (event->buttons() & Qt::LeftButton)) emit dragged(toPicture(event->position()), event->modifiers());
}

void Canvas::mousePressEvent(QMouseEvent* event) {
  emit buttonPressed(event->button(), event->position(), event->modifiers());
  if (event->button() != Qt::LeftButton) return;
  dragging_ = true;
  emit pressed(toPicture(event->position()), event->modifiers());
  int x, y;
  if (pixelAt(event->position(), x, y)) emit clicked(x, y);
}

void Canvas::keyPressEvent(QKeyEvent* event) {
  emit keyPressed(event->key());
  QWidget::keyPressEvent(event);
}

void Canvas::mouseReleaseEvent(QMouseEvent* event) {
  emit buttonReleased(event->button(), event->position());
  if (event->button() != Qt::LeftButton || !dragging_) return;
  dragging_ = false;
  emit released(toPicture(event->position()));
}

void Canvas::wheelEvent(QWheelEvent* event) {
  const double notches = event->angleDelta().y() / 120.0;
  if (notches == 0) {
    event->ignore();
    return;
  }
  emit wheelTurned(notches, event->modifiers());
  event->accept();  // the pane does not scroll as well
}

QImage toQImage(int width, int height, const std::vector<std::uint8_t>& rgb) {
  // In the backing store's own format, so that painting copies it as it is. An RGB888 image
  // was converted again at every paint, by Qt's image thread pool, whose threads then took
  // the cores from the next Redraw's render threads (docs/viewer.md).
  QImage image(width, height, QImage::Format_RGB32);
  if (rgb.size() < std::size_t(width) * std::size_t(height) * 3) {
    image.fill(Qt::black);
    return image;
  }
  for (int row = 0; row < height; ++row) {
    const std::uint8_t* in = rgb.data() + std::size_t(row) * std::size_t(width) * 3;
    auto* out = reinterpret_cast<QRgb*>(image.scanLine(row));
    for (int i = 0; i < width; ++i, in += 3) out[i] = qRgb(in[0], in[1], in[2]);
  }
  return image;
}

}  // namespace zbuf::viewer
