// Stage: view. The slider parameters of contract section 2 (d1, d2, fov, rotations,
// translations, canvas size) and an optional camera anchor, in; the modelview
// (eyeFromWorld), the projection (clipFromEye) and the frustum planes, out.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "renderer/math/camera.h"
#include "renderer/view/projection.h"

namespace zbuf {

// Thrown for parameters the contract calls user errors; what() is one line for the user.
struct ViewError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ViewParams {
  double d1 = 5;     // observer to the frustum centre
  double d2 = 4;     // near plane to far plane
  double fov = 40;   // full vertical field of view, degrees
  double rx = 0, ry = 0, rz = 0;  // degrees, applied x, then y, then z
  double tx = 0, ty = 0, tz = 0;
  int width = 400, height = 300;
  ProjectionParams projection;  // perspective unless asked (contract section 2b)
};

// The view volume: the near-plane window of a perspective frustum, or the parallel volume's
// cross-section (the frustum's at the centre plane) for a parallel projection.
struct Frustum {
  double left, right, bottom, top, zNear, zFar;
};

struct ViewMatrices {
  glm::dmat4 eyeFromWorld;  // the modelview V
  glm::dmat4 clipFromEye;   // the projection P (shifted when a sub-pixel offset was given)
  Frustum frustum;          // the unshifted frustum
};

// Depth of field (docs/blur.md): a lens of radius `aperture` (world units) across which the
// eye moves from pass to pass, focused on the plane at distance `focus` in front of it.
// aperture 0 is the pinhole camera.
struct DepthOfField {
  double aperture = 0;
  double focus = 1;
  bool enabled() const { return aperture > 0; }
};

// One pass's place on the lens: the eye moved by `eye` (eye-space x and y, world units) in
// the plane perpendicular to the central ray, toward a plane at distance `focus` that stays
// where it was (the Red Book's accPerspective).
struct LensShift {
  glm::dvec2 eye{0, 0};
  double focus = 1;
};

// Throws ViewError unless the aperture is finite and not negative and the focus finite and
// positive ("--dof: the focus distance must be positive (it is 0)").
void validate(const DepthOfField& dof);

// Throws ViewError naming the parameter, e.g. "d2 must be less than 2*d1 (d1 = 1, d2 = 3)".
void validate(const ViewParams& params);

// V and P for the parameters, anchored at the camera when one is loaded (contract
// section 2), with the projection shifted by pixelShift (in pixels) for a sample pass.
// V = T(t) T(0,0,-d1) Rz Ry Rx Q A; P = frustum, or ortho (times the oblique shear).
// With a lens shift (perspective only; ViewError otherwise): P's window moves by
// -(pixdx (r-l)/W + eyedx n/focus) in x (and likewise in y) and V becomes T(-eyedx, -eyedy, 0) V.
ViewMatrices makeViewMatrices(const ViewParams& params, const std::optional<Camera>& camera,
                              glm::dvec2 pixelShift = {0, 0}, const std::optional<LensShift>& lens = std::nullopt);

// The view a freshly loaded camera gives: d1 = focalDistance, fov = verticalFOV, no rotation
// or translation, d2 fitted to the scene's bounds (contract section 2). Keeps the canvas size.
ViewParams viewForCamera(const Camera& camera, const Bounds3& sceneBounds, ViewParams base);

}  // namespace zbuf
