// The widget's drag. See gizmo_drag.h.
#include "viewer/gizmo_drag.h"

#include <cmath>
#include <numbers>

#include <glm/gtc/quaternion.hpp>

#include "renderer/math/trackball.h"

namespace zbuf::viewer {

bool GizmoDrag::press(HierarchyEditor& editor, Tool tool, int constraint, QPointF position, const RenderJob& job,
                      const Gizmo& gizmo) {
  *this = {};
  tool_ = tool;
  press_ = position;
  job_ = job;
  gizmo_ = gizmo;
  if (tool == Tool::Move) axis_ = arrowAt(job, gizmo, position, 8);
  if (tool == Tool::Rotate) axis_ = ringAt(job, gizmo, position, 8);
  bool hit = axis_ >= 0;
  if (tool == Tool::Trackball) {
    const auto o = canvasPoint(job, gizmo.origin);
    hit = o && std::hypot(position.x() - o->x(), position.y() - o->y()) <= 1.25 * kTrackballRadius;
    axis_ = constraint;
  }
  if (!hit) {
    *this = {};
    return false;
  }
  active_ = true;
  editor.beginDrag(editor.selected());
  return true;
}

bool GizmoDrag::move(HierarchyEditor& editor, QPointF position, bool snap) {
  if (!active_) return false;
  const int node = editor.selected();
  const NodeTransform& start = editor.dragStart();
  const double angleStep = snap ? std::numbers::pi / 12 : 0;  // 15 degrees
  const Gizmo& g = gizmo_;
  const auto o = canvasPoint(job_, g.origin);
  if (!o) return false;
  NodeTransform next = start;
  if (tool_ == Tool::Move) {
    // The mouse's motion along the arrow on the canvas, in the arrow's world length.
    const auto tip = canvasPoint(job_, g.origin + g.length * g.axes[axis_]);
    if (!tip) return false;
    const QPointF along = *tip - *o;
    const double len2 = QPointF::dotProduct(along, along);
    if (len2 < 1) return false;
    double distance = QPointF::dotProduct(position - press_, along) / len2 * g.length;
    if (snap) distance = std::round(distance / 0.05) * 0.05;
    next = editor.translatedInWorld(node, start, distance * g.axes[axis_]);
  } else if (tool_ == Tool::Rotate) {
    // The mouse's turn about the widget's centre on the canvas (y down), signed by whether
    // the axis points at the viewer.
    const double a0 = std::atan2(-(press_.y() - o->y()), press_.x() - o->x());
    const double a1 = std::atan2(-(position.y() - o->y()), position.x() - o->x());
    const glm::dvec3 axisEye = glm::dmat3(job_.eyeFromWorld) * g.axes[axis_];
    double angle = (a1 - a0) * (axisEye.z >= 0 ? 1 : -1);
    angle = snapAngle(std::remainder(angle, 2 * std::numbers::pi), angleStep);
    next = editor.rotatedInWorld(node, start, glm::angleAxis(angle, g.axes[axis_]));
  } else {
    // The trackball in eye space, turned into a world rotation; kept to one axis on request.
    auto ball = [&](QPointF p) {
      return glm::dvec2((p.x() - o->x()) / kTrackballRadius, -(p.y() - o->y()) / kTrackballRadius);
    };
    const glm::dquat eye = arcballRotation(ball(press_), ball(position));
    const glm::dquat worldFromEye = glm::inverse(glm::quat_cast(glm::dmat3(job_.eyeFromWorld)));
    glm::dquat delta = glm::normalize(worldFromEye * eye * glm::inverse(worldFromEye));
    if (axis_ >= 0) {
      const glm::dvec3 axis = g.axes[axis_];
      delta = glm::angleAxis(snapAngle(twistAngle(twistAbout(delta, axis), axis), angleStep), axis);
    }
    next = editor.rotatedInWorld(node, start, delta);
  }
  editor.preview(next);
  return true;
}

void GizmoDrag::release(HierarchyEditor& editor) {
  if (!active_) return;
  editor.commitDrag();
  *this = {};
}

}  // namespace zbuf::viewer
