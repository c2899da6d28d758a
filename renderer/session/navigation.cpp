// Stage: session. See navigation.h.
#include "renderer/session/navigation.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/euler_angles.hpp>

namespace zbuf {
namespace {

// R = Rz(rz) Ry(ry) Rx(rx), the contract's order, as a 3x3 matrix.
glm::dmat3 rotationOf(const ViewParams& v) {
  return glm::dmat3(glm::eulerAngleZ(glm::radians(v.rz)) * glm::eulerAngleY(glm::radians(v.ry)) *
                    glm::eulerAngleX(glm::radians(v.rx)));
}

double wrapDegrees(double a) {
  a = std::remainder(a, 360.0);
  return a == -180 ? 180 : a;
}

}  // namespace

ViewParams orbitView(const ViewParams& view, double degreesX, double degreesY) {
  return turnView(view, glm::dmat3(glm::eulerAngleY(glm::radians(degreesY)) * glm::eulerAngleX(glm::radians(degreesX))));
}

ViewParams turnView(const ViewParams& view, const glm::dmat3& turn) {
  const glm::dmat3 r = turn * rotationOf(view);
  // R = Rz Ry Rx: glm's ZYX decomposition of the same product gives (rz, ry, rx).
  double z = 0, y = 0, x = 0;
  glm::extractEulerAngleZYX(glm::dmat4(r), z, y, x);
  // (x, y, z) and (x + 180, 180 - y, z + 180) are the same rotation; the one nearer the
  // sliders' values keeps them from jumping (a turn of ry past 90 would flip rx and rz).
  const glm::dvec3 a(wrapDegrees(glm::degrees(x)), wrapDegrees(glm::degrees(y)), wrapDegrees(glm::degrees(z)));
  const glm::dvec3 b(wrapDegrees(a.x + 180), wrapDegrees(180 - a.y), wrapDegrees(a.z + 180));
  auto distance = [&view](const glm::dvec3& e) {
    return std::abs(wrapDegrees(e.x - view.rx)) + std::abs(wrapDegrees(e.y - view.ry)) + std::abs(wrapDegrees(e.z - view.rz));
  };
  const glm::dvec3 euler = distance(b) < distance(a) ? b : a;
  ViewParams out = view;
  out.rx = euler.x;
  out.ry = euler.y;
  out.rz = euler.z;
  const glm::dvec3 t = turn * glm::dvec3(view.tx, view.ty, view.tz);
  out.tx = t.x, out.ty = t.y, out.tz = t.z;
  return out;
}

ViewParams panView(const ViewParams& view, double dxPixels, double dyPixels) {
  const double perPixel = 2 * view.d1 * std::tan(glm::radians(view.fov) / 2) / std::max(1, view.height);
  ViewParams out = view;
  out.tx += dxPixels * perPixel;
  out.ty -= dyPixels * perPixel;  // canvas y runs down, eye y up
  return out;
}

ViewParams dollyView(const ViewParams& view, double notches) {
  ViewParams out = view;
  out.d1 = view.d1 * std::pow(0.9, notches);
  if (view.projection.kind == Projection::Perspective && out.d2 >= 2 * out.d1 * (1 - 1e-3))
    out.d2 = 2 * out.d1 * (1 - 1e-3);
  return out;
}

std::optional<ViewParams> fitView(const ViewParams& view, const std::optional<Camera>& camera, const Bounds3& bounds) {
  if (bounds.empty() || view.projection.kind == Projection::ClipSpace) return std::nullopt;  // clip space: no view to fit
  const glm::dvec3 centre = (bounds.lo + bounds.hi) / 2.0;
  double radius = glm::length(bounds.hi - bounds.lo) / 2;
  if (!std::isfinite(radius) || !std::isfinite(centre.x + centre.y + centre.z)) return std::nullopt;
  radius = std::max(radius, 1e-6 * std::max(1.0, glm::length(centre)));  // a single point still has a view
  ViewParams out = view;
  if (!(out.fov >= 5 && out.fov <= 150)) out.fov = 45;
  const bool parallel = out.projection.kind != Projection::Perspective;
  // An oblique projection moves a point d behind the centre plane by L d on the canvas.
  const double reach = radius * (out.projection.kind == Projection::Oblique ? 1 + std::abs(out.projection.length) : 1);
  const double aspect = double(std::max(1, out.width)) / double(std::max(1, out.height));
  const double halfV = glm::radians(out.fov) / 2;
  const double halfNarrow = aspect >= 1 ? halfV : std::atan(std::tan(halfV) * aspect);
  out.d1 = 1.05 * (parallel ? reach / std::tan(halfNarrow) : reach / std::sin(halfNarrow));
  out.d2 = 2.02 * radius;
  if (!parallel) out.d2 = std::min(out.d2, 2 * out.d1 * (1 - 1e-3));
  // Where the centre lands with no translation: V0 c = (0, 0, -d1) + R Q A c; t = -(R Q A c).
  ViewParams untranslated = out;
  untranslated.tx = untranslated.ty = untranslated.tz = 0;
  const glm::dvec4 pEye = makeViewMatrices(untranslated, camera).eyeFromWorld * glm::dvec4(centre, 1);
  out.tx = -pEye.x;
  out.ty = -pEye.y;
  out.tz = -(pEye.z + out.d1);
  return out;
}

}  // namespace zbuf
