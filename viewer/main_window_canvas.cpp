// The viewer's window, its canvases as a user handles them: the mouse navigation (turn, move,
// the wheel; renderer/session/navigation.h makes each step slider values, so the command
// line, the camera and the keyframes hold what the mouse did), Fit view, the zoom that every
// canvas shares with its scrolling, the magnifier, and "Next difference" through the
// comparison's pixels by class.
#include <algorithm>
#include <cmath>

#include <QScrollBar>

#include "renderer/math/trackball.h"
#include "renderer/session/navigation.h"
#include "viewer/main_window.h"

namespace zbuf::viewer {

namespace {

constexpr double kDegreesPerPixel = 0.4;  // a drag across a 450-pixel canvas turns 180 degrees
constexpr double kClickSlop = 3;          // screen pixels a click may wander and stay a click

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

void MainWindow::connectNavigation(Canvas* c) {
  connect(c, &Canvas::buttonPressed, this, [this, c](Qt::MouseButton b, QPointF p, Qt::KeyboardModifiers) {
    if (nav_.button != Qt::NoButton) return;
    Navigation n;
    n.button = b;
    n.canvas = c;
    n.press = n.last = p;
    const bool leftIsOurs = hierarchy_->tool() == Tool::Select;
    n.mode = b == Qt::MiddleButton ? Navigation::Pan
             : b == Qt::RightButton || (b == Qt::LeftButton && leftIsOurs) ? Navigation::Orbit
                                                                          : Navigation::None;
    nav_ = n;
  });
  connect(c, &Canvas::buttonMoved, this, [this](Qt::MouseButtons buttons, QPointF p, Qt::KeyboardModifiers) {
    if (nav_.mode == Navigation::None || !(buttons & nav_.button)) return;
    if (!nav_.moved && std::hypot(p.x() - nav_.press.x(), p.y() - nav_.press.y()) < kClickSlop) return;
    nav_.moved = true;
    const QPointF d = p - nav_.last;
    nav_.last = p;
    const ViewParams& v = state_.view();
    if (nav_.mode == Navigation::Orbit && trackball_->isChecked()) {
      // Shoemake's arcball about the canvas's middle, its radius nearly half the pane.
      QScrollArea* area = nullptr;
      for (QScrollArea* a : areas_)
        if (a->widget() == nav_.canvas) area = a;
      const QRectF pane = area ? QRectF(nav_.canvas->mapFrom(area->viewport(), QPoint(0, 0)), area->viewport()->size())
                               : QRectF(nav_.canvas->rect());
      const QPointF middle = pane.intersected(QRectF(nav_.canvas->rect())).center();
      const double radius = 0.45 * std::min(pane.width(), pane.height());
      auto ball = [&](QPointF q) { return glm::dvec2((q.x() - middle.x()) / radius, -(q.y() - middle.y()) / radius); };
      navigate(turnView(v, glm::mat3_cast(arcballRotation(ball(p - d), ball(p)))));
    } else if (nav_.mode == Navigation::Orbit) {
      navigate(orbitView(v, d.y() * kDegreesPerPixel, d.x() * kDegreesPerPixel));
    } else {
      navigate(panView(v, d.x() / nav_.canvas->zoom(), d.y() / nav_.canvas->zoom()));  // with the mouse at any zoom
    }
  });
  connect(c, &Canvas::buttonReleased, this, [this](Qt::MouseButton b, QPointF p) {
    if (b != nav_.button) return;
    const Navigation n = nav_;
    nav_ = {};
    // A left click that did not turn the view selects, as the select tool's click always has.
    if (b == Qt::LeftButton && n.mode == Navigation::Orbit && !n.moved)
      pickNode(int(std::floor(p.x() / n.canvas->zoom())), int(std::floor(p.y() / n.canvas->zoom())));
  });
  connect(c, &Canvas::wheelTurned, this, [this](double notches, Qt::KeyboardModifiers modifiers) {
    if (modifiers & Qt::ControlModifier) {
      // Ctrl+wheel: the canvas zoom, a step at a time (fit, 1:1, 2x, 4x, 8x).
      const int at = zoom_->currentIndex();
      zoom_->setCurrentIndex(std::clamp(at + (notches > 0 ? 1 : -1), 0, zoom_->count() - 1));
      return;
    }
    navigate(dollyView(state_.view(), notches));
  });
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
  zoomLabel_->setText(QString("%1%").arg(s * 100, 0, 'f', 0));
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
    differenceLabel_->setText("Turn on Compare with OpenGL first");
    return false;
  }
  const std::vector<PixelClass>& classes = shown_->comparison->comparison.classes;
  const int w = shown_->result.width;
  const int choice = differenceClass_->currentIndex();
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
    differenceLabel_->setText("No " + differenceClass_->currentText() + " pixels in this frame");
    markPixel(std::nullopt);
    return false;
  }
  const QPoint pixel(int(*found % std::size_t(w)), int(*found / std::size_t(w)));
  markPixel(pixel);
  centreOn(pixel);
  showPixel(pixel.x(), pixel.y());
  differenceLabel_->setText(QString("%1 of %2 %3 pixels: (%4, %5) from the top, %6")
                                .arg(rank)
                                .arg(count)
                                .arg(differenceClass_->currentText())
                                .arg(pixel.x())
                                .arg(pixel.y())
                                .arg(q(toString(classes[*found]))));
  return true;
}

}  // namespace zbuf::viewer
