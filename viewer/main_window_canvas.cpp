// The viewer's window, its canvases as a user handles them: a step of the mouse's navigation
// (navigation_controller.h) set and drawn, Fit view, the zoom that every canvas shares with its
// scrolling, and "Next difference" through the comparison's pixels by class.
#include <algorithm>
#include <cmath>

#include <QScrollBar>

#include "renderer/session/navigation.h"
#include "viewer/main_window.h"

namespace zbuf::viewer {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

// The difference classes "Next difference" steps through, after its first choice, all real
// errors; the box names them as the harness does (toString).
constexpr PixelClass kDifferenceClasses[] = {PixelClass::Edge,  PixelClass::Tie,   PixelClass::Missing, PixelClass::Extra,
                                             PixelClass::Wrong, PixelClass::Depth, PixelClass::Gap};

bool wanted(PixelClass c, int choice) {
  if (choice <= 0) return isRealError(c);
  return std::size_t(choice - 1) < std::size(kDifferenceClasses) && c == kDifferenceClasses[choice - 1];
}

}  // namespace

QStringList MainWindow::differenceChoices() {
  QStringList choices{"real errors"};
  for (const PixelClass c : kDifferenceClasses) choices << toString(c);
  return choices;
}

void MainWindow::navigate(const ViewParams& view) {
  try {
    state_.setView(view);
    showError({});
  } catch (const ViewError& e) {
    showError(q(e.what()) + " - the view is as it was");
    return;
  }
  syncWidgets(false);
  showCommandLine();
  redraw();  // the picture follows the mouse; the newest request wins
}

void MainWindow::fitView() {
  const auto fitted = zbuf::fitView(state_.view(), state_.camera(), state_.scene()->soup.bounds);
  if (!fitted) {
    showError(state_.view().projection.kind == Projection::ClipSpace
                  ? "Fit view: the clip-space projection has no view to fit (its scene is clip coordinates)"
                  : "Fit view: the scene has no finite vertex to fit");
    return;
  }
  navigate(*fitted);
}

void MainWindow::setCanvasZoom(double scale) {
  zoomScale_ = scale;
  applyZoom();
}

double MainWindow::canvasZoom() const { return canvas("color")->zoom(); }

void MainWindow::applyZoom() {
  double s = zoomScale_;
  if (!(s > 0)) {
    // Fit: the colour picture whole in its pane (never magnified past 8x).
    const QImage& image = canvas("color")->image();
    const QSize pane = colorArea_->viewport()->size() - QSize(2, 2);
    s = image.isNull() ? 1.0
                       : std::clamp(std::min(double(pane.width()) / image.width(), double(pane.height()) / image.height()),
                                    1.0 / 64, 8.0);
    if (s >= 1) s = std::floor(s);  // enlarged by whole pixels only: every pixel the same block
  }
  for (const auto& [name, c] : canvases_) c->setZoom(s);
  bar_->showZoomScale(s);
}

void MainWindow::syncScrolling(QScrollArea* from) {
  if (syncingScroll_) return;
  syncingScroll_ = true;
  for (QScrollArea* a : areas_) {
    if (a == from) continue;
    a->horizontalScrollBar()->setValue(from->horizontalScrollBar()->value());
    a->verticalScrollBar()->setValue(from->verticalScrollBar()->value());
  }
  syncingScroll_ = false;
}

void MainWindow::centreOn(QPoint pixel) {
  const double s = canvasZoom();
  for (QScrollArea* a : areas_) {
    const QSize pane = a->viewport()->size();
    a->horizontalScrollBar()->setValue(int(std::lround((pixel.x() + 0.5) * s - pane.width() / 2.0)));
    a->verticalScrollBar()->setValue(int(std::lround((pixel.y() + 0.5) * s - pane.height() / 2.0)));
  }
}

void MainWindow::markPixel(std::optional<QPoint> pixel) {
  marked_ = pixel;
  for (const auto& [name, c] : canvases_)
    if (!name.startsWith("edit")) c->setMarker(pixel);
}

bool MainWindow::nextDifference() {
  if (!shown_ || !shown_->comparison) {
    bar_->showDifference("Turn on Compare with OpenGL first");
    return false;
  }
  const std::vector<PixelClass>& classes = shown_->comparison->comparison.classes;
  const int w = shown_->result.width;
  const int choice = bar_->differenceClass();
  const std::size_t n = classes.size();
  std::size_t count = 0, rank = 0;
  const std::size_t start = marked_ ? std::size_t(marked_->y()) * std::size_t(w) + std::size_t(marked_->x()) + 1 : 0;
  std::optional<std::size_t> found, first;
  for (std::size_t i = 0; i < n; ++i) {
    if (!wanted(classes[i], choice)) continue;
    ++count;
    if (!first) first = i;
    if (!found && i >= start) found = i, rank = count;
  }
  if (!found && first) found = first, rank = 1;  // past the last: around to the first
  if (!found) {
    bar_->showDifference("No " + bar_->differenceClassName() + " pixels in this frame");
    markPixel(std::nullopt);
    return false;
  }
  const QPoint pixel(int(*found % std::size_t(w)), int(*found / std::size_t(w)));
  markPixel(pixel);
  centreOn(pixel);
  showPixel(pixel.x(), pixel.y());
  bar_->showDifference(QString("%1 of %2 %3 pixels: (%4, %5) from the top, %6")
                           .arg(rank)
                           .arg(count)
                           .arg(bar_->differenceClassName())
                           .arg(pixel.x())
                           .arg(pixel.y())
                           .arg(q(toString(classes[*found]))));
  return true;
}

}  // namespace zbuf::viewer
