// The canvases. See canvas_grid.h.
#include "viewer/canvas_grid.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QScrollBar>
#include <QVBoxLayout>

namespace zbuf::viewer {

CanvasGrid::CanvasGrid(QWidget* parent) : QWidget(parent) {
  setObjectName("canvasGrid");
  auto* grid = new QGridLayout(this);
  for (const auto& [name, title, row, col] : std::vector<std::tuple<QString, QString, int, int>>{
           {"color", "zbuf: colour", 0, 0},
           {"depth", "zbuf: depth buffer (near white, far grey, background blue)", 0, 1},
           {"gl", "OpenGL (OSMesa)", 1, 0},
           {"mask", "difference: grey match, blue edge, green tie, red missing, magenta extra, orange wrong, yellow depth",
            1, 1},
           {"edit1", "edit view", 2, 0},
           {"edit2", "edit view", 2, 1}}) {
    auto* box = new QWidget(this);
    auto* boxLayout = new QVBoxLayout(box);
    boxLayout->setContentsMargins(0, 0, 0, 0);
    auto* label = new QLabel(title, box);
    label->setObjectName("title-" + name);
    // One line, whatever the pane's width: a wrapped title would make this pane shorter than
    // its neighbour's. The whole title is the tooltip.
    label->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    label->setToolTip(title);
    boxLayout->addWidget(label);
    auto* area = new QScrollArea(box);
    area->setObjectName("area-" + name);
    area->setAlignment(Qt::AlignCenter);
    auto* c = new Canvas(name, title, area);
    area->setWidget(c);
    area->setMinimumSize(200, 120);
    boxLayout->addWidget(area, 1);
    grid->addWidget(box, row, col);
    canvases_[name] = c;
    areas_[name] = area;
    boxes_[name] = box;
    for (QScrollBar* b : {area->horizontalScrollBar(), area->verticalScrollBar()})
      connect(b, &QScrollBar::valueChanged, this, [this, area] { syncScrolling(area); });
    if (name != "color" && name != "depth") box->setVisible(false);
  }
  grid->setColumnStretch(0, 1);
  grid->setColumnStretch(1, 1);
  areas_["color"]->viewport()->installEventFilter(this);  // fit follows the pane's size
}

Canvas* CanvasGrid::canvas(const QString& name) const {
  const auto it = canvases_.find(name);
  return it == canvases_.end() ? nullptr : it->second;
}

QScrollArea* CanvasGrid::area(const QString& name) const {
  const auto it = areas_.find(name);
  return it == areas_.end() ? nullptr : it->second;
}

QSize CanvasGrid::paneSize() const { return areas_.at("color")->viewport()->size(); }

void CanvasGrid::showComparison(bool on) {
  boxes_.at("gl")->setVisible(on);
  boxes_.at("mask")->setVisible(on);
}

void CanvasGrid::showEditView(int view, bool on) { boxes_.at(QString("edit%1").arg(view))->setVisible(on); }

bool CanvasGrid::eventFilter(QObject* watched, QEvent* event) {
  if (watched == areas_.at("color")->viewport() && event->type() == QEvent::Resize && !(zoomScale_ > 0)) applyZoom();
  return QWidget::eventFilter(watched, event);
}

void CanvasGrid::setZoom(double scale) {
  zoomScale_ = scale;
  applyZoom();
}

double CanvasGrid::zoom() const { return canvases_.at("color")->zoom(); }

void CanvasGrid::applyZoom() {
  double s = zoomScale_;
  if (!(s > 0)) {
    // Fit: the colour picture whole in its pane (never magnified past 8x).
    const QImage& image = canvases_.at("color")->image();
    const QSize pane = paneSize() - QSize(2, 2);
    s = image.isNull() ? 1.0
                       : std::clamp(std::min(double(pane.width()) / image.width(), double(pane.height()) / image.height()),
                                    1.0 / 64, 8.0);
    if (s >= 1) s = std::floor(s);  // enlarged by whole pixels only: every pixel the same block
  }
  for (const auto& [name, c] : canvases_) c->setZoom(s);
  emit zoomApplied(s);
}

void CanvasGrid::syncScrolling(QScrollArea* from) {
  if (syncing_) return;
  syncing_ = true;
  for (const auto& [name, a] : areas_) {
    if (a == from) continue;
    a->horizontalScrollBar()->setValue(from->horizontalScrollBar()->value());
    a->verticalScrollBar()->setValue(from->verticalScrollBar()->value());
  }
  syncing_ = false;
}

void CanvasGrid::centreOn(QPoint pixel) {
  const double s = zoom();
  for (const auto& [name, a] : areas_) {
    const QSize pane = a->viewport()->size();
    a->horizontalScrollBar()->setValue(int(std::lround((pixel.x() + 0.5) * s - pane.width() / 2.0)));
    a->verticalScrollBar()->setValue(int(std::lround((pixel.y() + 0.5) * s - pane.height() / 2.0)));
  }
}

void CanvasGrid::mark(std::optional<QPoint> pixel) {
  marked_ = pixel;
  for (const auto& [name, c] : canvases_)
    if (!name.startsWith("edit")) c->setMarker(pixel);
}

void CanvasGrid::setMagnifier(bool on) {
  for (const auto& [name, c] : canvases_) c->setMagnifier(on);
}

}  // namespace zbuf::viewer
