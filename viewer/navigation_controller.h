// The mouse's navigation on the canvases, as users of MeshLab or f3d expect it: a drag turns
// the view about the frustum centre (rx and ry, or Shoemake's arcball), a middle drag moves it
// (tx, ty), the wheel moves d1 (or zooms a parallel volume), Ctrl+wheel steps the canvases'
// zoom. In: the canvases' mouse events and the viewing state's view; out: each step as slider
// values (renderer/session/navigation.h), which the window sets and draws, so the command
// line, the camera file and the keyframes hold exactly what the mouse did.
#pragma once

#include <functional>
#include <map>

#include <QObject>
#include <QPointF>
#include <QScrollArea>

#include "renderer/session/viewing_state.h"
#include "viewer/canvas.h"

namespace zbuf::viewer {

class NavigationController : public QObject {
  Q_OBJECT
 public:
  explicit NavigationController(const ViewingState& state, QObject* parent = nullptr);

  // Navigates with the mouse on `canvas`, shown in `area` (the arcball's ball sits in the
  // middle of the pane's visible part).
  void attach(Canvas* canvas, QScrollArea* area);
  // Whether the left button turns the view (the select tool), or belongs to a tool that needs
  // it, when the right button turns the view instead. Asked at each press.
  void setLeftButtonNavigates(std::function<bool()> ask) { leftNavigates_ = std::move(ask); }
  void setTrackball(bool on) { trackball_ = on; }

 signals:
  void navigated(const zbuf::ViewParams& view);  // one step of a drag or the wheel
  // A left click that did not turn the view, at picture pixel (x, y) from the top left: the
  // select tool's click.
  void clicked(int x, int y);
  void zoomStepped(int delta);  // Ctrl+wheel: the canvases' zoom, a step up or down

 private:
  struct Drag {
    enum Mode { None, Orbit, Pan } mode = None;
    Qt::MouseButton button = Qt::NoButton;
    Canvas* canvas = nullptr;
    QPointF press, last;  // screen pixels
    bool moved = false;   // past the click's slop: a drag, not a click
  };
  void moved(Qt::MouseButtons buttons, QPointF p);

  const ViewingState& state_;
  std::function<bool()> leftNavigates_;
  bool trackball_ = false;
  Drag drag_;
  std::map<const Canvas*, QScrollArea*> areas_;
};

}  // namespace zbuf::viewer
