// The mouse's navigation. See navigation_controller.h.
#include "viewer/navigation_controller.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "renderer/math/trackball.h"
#include "renderer/session/navigation.h"

namespace zbuf::viewer {
namespace {

constexpr double kDegreesPerPixel = 0.4;  // a drag across a 450-pixel canvas turns 180 degrees
constexpr double kClickSlop = 3;          // screen pixels a click may wander and stay a click

}  // namespace

NavigationController::NavigationController(const ViewingState& state, QObject* parent)
    : QObject(parent), state_(state) {}

void NavigationController::attach(Canvas* c, QScrollArea* area) {
  areas_[c] = area;
  connect(c, &Canvas::buttonPressed, this, [this, c](Qt::MouseButton b, QPointF p, Qt::KeyboardModifiers) {
    if (drag_.button != Qt::NoButton) return;
    Drag d;
    d.button = b;
    d.canvas = c;
    d.press = d.last = p;
    const bool leftIsOurs = !leftNavigates_ || leftNavigates_();
    d.mode = b == Qt::MiddleButton                                      ? Drag::Pan
             : b == Qt::RightButton || (b == Qt::LeftButton && leftIsOurs) ? Drag::Orbit
                                                                          : Drag::None;
    drag_ = d;
  });
  connect(c, &Canvas::buttonMoved, this,
          [this](Qt::MouseButtons buttons, QPointF p, Qt::KeyboardModifiers) { moved(buttons, p); });
  connect(c, &Canvas::buttonReleased, this, [this](Qt::MouseButton b, QPointF p) {
    if (b != drag_.button) return;
    const Drag d = drag_;
    drag_ = {};
    // A left click that did not turn the view selects, as the select tool's click always has.
    if (b == Qt::LeftButton && d.mode == Drag::Orbit && !d.moved)
      emit clicked(int(std::floor(p.x() / d.canvas->zoom())), int(std::floor(p.y() / d.canvas->zoom())));
  });
  connect(c, &Canvas::wheelTurned, this, [this](double notches, Qt::KeyboardModifiers modifiers) {
    if (modifiers & Qt::ControlModifier) {
      emit zoomStepped(notches > 0 ? 1 : -1);
      return;
    }
    emit navigated(dollyView(state_.view(), notches));
  });
}

void NavigationController::moved(Qt::MouseButtons buttons, QPointF p) {
  if (drag_.mode == Drag::None || !(buttons & drag_.button)) return;
  if (!drag_.moved && std::hypot(p.x() - drag_.press.x(), p.y() - drag_.press.y()) < kClickSlop) return;
  drag_.moved = true;
  const QPointF d = p - drag_.last;
  drag_.last = p;
  const ViewParams& v = state_.view();
  if (drag_.mode == Drag::Orbit && trackball_) {
    // Shoemake's arcball about the middle of the canvas's visible part, its radius nearly half the pane.
    const QScrollArea* area = areas_[drag_.canvas];
    const QRectF pane = area ? QRectF(drag_.canvas->mapFrom(area->viewport(), QPoint(0, 0)), area->viewport()->size())
                             : QRectF(drag_.canvas->rect());
    const QPointF middle = pane.intersected(QRectF(drag_.canvas->rect())).center();
    const double radius = 0.45 * std::min(pane.width(), pane.height());
    auto ball = [&](QPointF q) { return glm::dvec2((q.x() - middle.x()) / radius, -(q.y() - middle.y()) / radius); };
    emit navigated(turnView(v, glm::mat3_cast(arcballRotation(ball(p - d), ball(p)))));
  } else if (drag_.mode == Drag::Orbit) {
    emit navigated(orbitView(v, d.y() * kDegreesPerPixel, d.x() * kDegreesPerPixel));
  } else {
    // With the mouse at any zoom: a canvas pixel is zoom screen pixels.
    emit navigated(panView(v, d.x() / drag_.canvas->zoom(), d.y() / drag_.canvas->zoom()));
  }
}

}  // namespace zbuf::viewer
