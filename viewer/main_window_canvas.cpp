// The viewer's window, its canvases as a user handles them: a step of the mouse's navigation
// (navigation_controller.h) set and drawn, Fit view, the zoom (canvas_grid.h), and "Next
// difference" through the comparison's pixels by class.
#include <algorithm>
#include <cmath>

#include <QScrollBar>

#include "renderer/session/navigation.h"
#include "viewer/main_window.h"

namespace zbuf::viewer {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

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

void MainWindow::setCanvasZoom(double scale) { grid_->setZoom(scale); }

double MainWindow::canvasZoom() const { return grid_->zoom(); }

bool MainWindow::nextDifference() {
  if (!shown_ || !shown_->comparison) {
    bar_->showDifference("Turn on Compare with OpenGL first");
    return false;
  }
  const std::vector<PixelClass>& classes = shown_->comparison->comparison.classes;
  const int w = shown_->result.width;
  const std::optional<QPoint> marked = grid_->marked();
  const auto step = zbuf::viewer::nextDifference(
      classes, bar_->differenceClass(),
      marked ? std::optional(std::size_t(marked->y()) * std::size_t(w) + std::size_t(marked->x())) : std::nullopt);
  if (!step) {
    bar_->showDifference("No " + bar_->differenceClassName() + " pixels in this frame");
    grid_->mark(std::nullopt);
    return false;
  }
  const std::size_t found = step->pixel;
  const QPoint pixel(int(found % std::size_t(w)), int(found / std::size_t(w)));
  grid_->mark(pixel);
  grid_->centreOn(pixel);
  showPixel(pixel.x(), pixel.y());
  bar_->showDifference(QString("%1 of %2 %3 pixels: (%4, %5) from the top, %6")
                           .arg(step->rank)
                           .arg(step->count)
                           .arg(bar_->differenceClassName())
                           .arg(pixel.x())
                           .arg(pixel.y())
                           .arg(q(toString(classes[found]))));
  return true;
}

}  // namespace zbuf::viewer
