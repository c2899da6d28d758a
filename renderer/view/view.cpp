// Stage: view. See view.h; the formulas are contract section 2, in double precision.
#include "renderer/view/view.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "renderer/math/decimal.h"
#include "renderer/math/transform.h"

namespace zbuf {
namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

void validate(const ViewParams& p) {
  const double all[] = {p.d1, p.d2, p.fov, p.rx, p.ry, p.rz, p.tx, p.ty, p.tz};
  for (double v : all)
    if (!std::isfinite(v)) throw ViewError("view parameters must be finite numbers");
  if (!(p.d1 > 0)) throw ViewError("d1 must be positive (d1 = " + num(p.d1) + ")");
  if (!(p.d2 > 0)) throw ViewError("d2 must be positive (d2 = " + num(p.d2) + ")");
  // A parallel volume may reach behind the observer (contract 2b); a frustum may not.
  if (!p.projection.parallel() && !(p.d1 - p.d2 / 2 > 0))
    throw ViewError("d2 must be less than 2*d1 (d1 = " + num(p.d1) + ", d2 = " + num(p.d2) + ")");
  const ProjectionParams& q = p.projection;
  for (double v : {q.alpha, q.beta, q.length, q.phi})
    if (!std::isfinite(v)) throw ViewError("projection parameters must be finite numbers");
  if (!(p.fov > 0 && p.fov < 180))
    throw ViewError("fov must be between 0 and 180 degrees, exclusive (fov = " + num(p.fov) + ")");
  if (p.width <= 0 || p.height <= 0)
    throw ViewError("the canvas must be at least 1x1 (it is " + std::to_string(p.width) + "x" +
                    std::to_string(p.height) + ")");
  // Sub-pixel coordinates are 8 fractional bits in 32-bit integers, and edge functions are
  // products of two of them in 64 bits: 16384 pixels leaves room for both.
  if (p.width > 16384 || p.height > 16384)
    throw ViewError("the canvas may be at most 16384 pixels on a side (it is " +
                    std::to_string(p.width) + "x" + std::to_string(p.height) + ")");
}

void validate(const DepthOfField& dof) {
  if (!std::isfinite(dof.aperture) || dof.aperture < 0)
    throw ViewError("--dof: the aperture must be zero or more (it is " + roundTripDecimal(dof.aperture) + ")");
  if (!std::isfinite(dof.focus) || dof.focus <= 0)
    throw ViewError("--dof: the focus distance must be positive (it is " + roundTripDecimal(dof.focus) + ")");
}

ViewMatrices makeViewMatrices(const ViewParams& p, const std::optional<Camera>& camera,
                              glm::dvec2 pixelShift, const std::optional<LensShift>& lens) {
  validate(p);
  if (lens && p.projection.kind != Projection::Perspective)
    throw ViewError("depth of field needs the perspective projection (the view is " +
                    std::string(toString(p.projection.kind)) + ")");
  const double n = p.d1 - p.d2 / 2, f = p.d1 + p.d2 / 2;
  const double tanHalf = std::tan(p.fov * (std::numbers::pi / 180.0) / 2);
  // Perspective: the window on the near plane. Parallel: the frustum's cross-section at the
  // centre plane, so that switching keeps the scene's size there.
  const double top = (p.projection.parallel() ? p.d1 : n) * tanHalf;
  const double right = top * (double(p.width) / p.height);
  Frustum fr{-right, right, -top, top, n, f};

  glm::dmat4 anchor(1.0);  // puts the pivot, the point the scene turns about, at the origin
  if (camera) {
    const glm::dvec3 eye = camera->position;
    const glm::dvec3 centre = eye + glm::dvec3(camera->viewDirection);
    anchor = translation({0, 0, camera->focalDistance}) *
             glm::lookAtRH(eye, centre, glm::dvec3(camera->orthoUp));
  }
  ViewMatrices m;
  if (p.projection.kind == Projection::ClipSpace) {
    m.eyeFromWorld = glm::dmat4(1.0);
    m.clipFromEye = translation({2 * pixelShift.x / p.width, 2 * pixelShift.y / p.height, 0});
    m.frustum = Frustum{-1, 1, -1, 1, 1, 3};  // unused: nothing but the clip-space planes applies
    return m;
  }
  m.eyeFromWorld = translation({p.tx, p.ty, p.tz}) * translation({0, 0, -p.d1}) *
                   rotationZ(p.rz) * rotationY(p.ry) * rotationX(p.rx) *
                   projectionOrientation(p.projection) * anchor;
  switch (p.projection.kind) {
    case Projection::Perspective:
      if (lens) {
        // accPerspective: the window slides so that the focal plane's picture stays put
        // while the eye moves by (eyedx, eyedy).
        const double dx = -(pixelShift.x * (fr.right - fr.left) / p.width + lens->eye.x * n / lens->focus);
        const double dy = -(pixelShift.y * (fr.top - fr.bottom) / p.height + lens->eye.y * n / lens->focus);
        m.clipFromEye = frustum(fr.left + dx, fr.right + dx, fr.bottom + dy, fr.top + dy, n, f);
        m.eyeFromWorld = translation({-lens->eye.x, -lens->eye.y, 0}) * m.eyeFromWorld;
      } else {
        m.clipFromEye = subpixelFrustum(fr.left, fr.right, fr.bottom, fr.top, n, f, pixelShift.x, pixelShift.y,
                                        p.width, p.height);
      }
      break;
    case Projection::Orthographic:
    case Projection::Axonometric:
      m.clipFromEye = subpixelOrtho(fr.left, fr.right, fr.bottom, fr.top, n, f, pixelShift.x, pixelShift.y,
                                    p.width, p.height);
      break;
    case Projection::Oblique:
      m.clipFromEye = subpixelOrtho(fr.left, fr.right, fr.bottom, fr.top, n, f, pixelShift.x, pixelShift.y,
                                    p.width, p.height) *
                      obliqueShear(p.projection.length, p.projection.phi, p.d1);
      break;
    case Projection::ClipSpace: break;  // returned above
  }
  m.frustum = fr;
  return m;
}

ViewParams viewForCamera(const Camera& camera, const Bounds3& bounds, ViewParams base) {
  ViewParams p = base;
  p.d1 = camera.focalDistance;
  p.fov = double(camera.verticalFov) * (180.0 / std::numbers::pi);
  p.rx = p.ry = p.rz = p.tx = p.ty = p.tz = 0;
  p.d2 = p.d1;
  if (!bounds.empty()) {
    const glm::dvec3 c = (bounds.lo + bounds.hi) * 0.5;
    const double rho = glm::length(bounds.hi - bounds.lo) * 0.5;
    const glm::dvec3 eye = camera.position;
    const glm::dmat4 eyeFromWorld =
        glm::lookAtRH(eye, eye + glm::dvec3(camera.viewDirection), glm::dvec3(camera.orthoUp));
    const double s = -(eyeFromWorld * glm::dvec4(c, 1.0)).z;
    double d2 = 2.02 * std::max(p.d1 - (s - rho), (s + rho) - p.d1);
    d2 = std::min(d2, 2 * p.d1 * (1 - 1e-3));
    if (d2 > 0 && std::isfinite(d2)) p.d2 = d2;
  }
  return p;
}

}  // namespace zbuf
