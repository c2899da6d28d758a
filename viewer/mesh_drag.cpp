// The vertex and paint tools' mouse. See mesh_drag.h.
#include "viewer/mesh_drag.h"

#include <algorithm>
#include <cmath>

namespace zbuf::viewer {
namespace {

constexpr double kPickRadius = 6;  // pixels

QString q(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

MeshDrag::Step MeshDrag::press(HierarchyEditor& editor, Tool tool, const Frame& frame, QPointF position, bool apart,
                               const Brush& brush, const LoadedScene& scene) {
  *this = {};
  if (tool != Tool::Vertex && tool != Tool::Paint) return {};
  if (editor.empty()) return {false, "Editing is off for this scene (it is too large to copy into an editable hierarchy)"};
  const std::vector<std::uint32_t>& ids = frame.triangleIds();
  if (ids.empty() || frame.result.depth.size() != ids.size()) return {};
  const FrameBuffers buffers{&frame.request.job, &ids, &frame.result.depth, frame.request.scene.get()};
  tool_ = tool;
  press_ = last_ = position;
  job_ = frame.request.job;
  Step out;
  if (tool == Tool::Vertex) {
    std::vector<VertexRef> moving;
    QString what;
    if (const auto v = pickVertex(buffers, editor.graph(), position.x(), position.y(), kPickRadius)) {
      moving = sharedVertices(editor.graph(), *v, apart);
      const auto w = windowPoint(job_, worldPosition(editor.graph(), *v));
      if (!w) return {};
      pWindow_ = *w;
      what = QString("vertex %1 of node '%2'").arg(v->vertex).arg(q(editor.graph().nodes[std::size_t(v->node)].name));
    } else if (const auto t = triangleAt(buffers, int(std::floor(position.x())), int(std::floor(position.y())))) {
      const auto vs = triangleVertices(*frame.request.scene, editor.graph(), *t);
      if (!vs) return {false, QString("Triangle %1 is part of a sphere, which has no vertices to move").arg(*t)};
      moving = sharedVertices(editor.graph(), std::vector<VertexRef>(vs->begin(), vs->end()), apart);
      const std::size_t k = std::size_t(std::floor(position.y())) * std::size_t(frame.result.width) +
                            std::size_t(std::floor(position.x()));
      pWindow_ = {position.x(), position.y(), frame.result.depth[k]};
      what = QString("triangle %1").arg(*t);
    }
    if (moving.empty() || !editor.beginVertexDrag(moving)) {
      *this = {};
      return {};
    }
    out.status = QString("Moving %1 (%2 vertices%3)").arg(what).arg(moving.size()).arg(apart ? ", apart" : "");
  } else {
    triangleIds_ = ids;
    depth_ = frame.result.depth;
    editor.beginStroke(brush.color);
  }
  active_ = true;
  if (tool == Tool::Paint) out.changed = dab(editor, position, brush, scene);
  return out;
}

bool MeshDrag::dab(HierarchyEditor& editor, QPointF position, const Brush& brush, const LoadedScene& scene) {
  // Dabs along the mouse's path, a quarter of the radius apart, so a fast stroke has no gaps.
  const QPointF from = last_;
  const double length = std::hypot(position.x() - from.x(), position.y() - from.y());
  const int steps = std::max(1, int(std::ceil(length / std::max(1.0, brush.radius / 4))));
  // The frame's ids and depth with the scene as it is now: a stroke moves no vertex, so the
  // triangles the ids name are where the frame drew them.
  const FrameBuffers buffers{&job_, &triangleIds_, &depth_, &scene};
  for (int k = 1; k <= steps; ++k) {
    const QPointF p = from + (position - from) * (double(k) / steps);
    editor.paint(brushFootprint(buffers, editor.graph(), p.x(), p.y(), brush));
  }
  last_ = position;
  return true;
}

MeshDrag::Step MeshDrag::move(HierarchyEditor& editor, QPointF position, const Brush& brush, const LoadedScene& scene) {
  if (!active_) return {};
  if (tool_ == Tool::Paint) return {dab(editor, position, brush, scene), {}};
  editor.previewVertexOffset(planeOffset(job_, pWindow_, position.x() - press_.x(), position.y() - press_.y()));
  last_ = position;
  return {true, {}};
}

MeshDrag::Step MeshDrag::release(HierarchyEditor& editor) {
  if (!active_) return {};
  const Tool tool = tool_;
  editor.commitDrag();
  *this = {};
  return {false, tool == Tool::Paint ? QString("Painted %1 vertices").arg(editor.lastEditSize())
                                     : QString("Moved %1 vertices").arg(editor.lastEditSize())};
}

}  // namespace zbuf::viewer
