// Stage: session. The mouse's moves on a canvas, in; the slider values they mean, out: every
// navigation step is a ViewParams (contract section 2), so the copied command line, a saved
// camera and the keyframes hold exactly what the mouse did. Front ends (zbuf-view) call these
// and hand the result to ViewingState::setView.
#pragma once

#include <optional>

#include <glm/mat3x3.hpp>

#include "renderer/math/camera.h"
#include "renderer/scene/triangle_soup.h"
#include "renderer/view/view.h"

namespace zbuf {

// Turns the view about the frustum centre by `degreesX` about the eye's x axis and
// `degreesY` about its y axis (a drag down turns the top toward the viewer, a drag right
// turns the front to the right). The translation turns with it, so the point at the frustum
// centre stays there: V = T(t) T(0,0,-d1) R Q A, and with R' = dR R, t' = dR t keeps R'^-1 t'
// (where the frustum centre is before R) as it was. rx, ry, rz are the Euler angles of R'
// (contract order: Rz Ry Rx), each in [-180, 180].
ViewParams orbitView(const ViewParams& view, double degreesX, double degreesY);

// The same for any turn in eye space (x right, y up, z toward the viewer), as the view's
// trackball gives it (renderer/math/trackball.h): R' = turn R, t' = turn t.
ViewParams turnView(const ViewParams& view, const glm::dmat3& turn);

// Moves the scene by (dxPixels, dyPixels) on the canvas (x right, y down), measured on the
// plane of the frustum centre, where the canvas is 2 d1 tan(fov/2) high: tx, ty change.
ViewParams panView(const ViewParams& view, double dxPixels, double dyPixels);

// The wheel: `notches` toward the scene (positive) bring the eye nearer the frustum centre,
// each by 10 % of d1, which also shrinks a parallel volume (its height is 2 d1 tan(fov/2)).
// The scene stays at the frustum centre and d2 stays, unless a perspective near plane would
// reach the eye: then d2 = 2 d1 (1 - 1e-3).
ViewParams dollyView(const ViewParams& view, double notches);

// The view in which all of `bounds` is inside the view volume: the translation puts the
// centre of the box's bounding sphere at the frustum centre (the rotations stay), d1 makes the
// sphere fit the narrower of the two fields of view with 5 % to spare, and d2 spans the
// sphere (2.02 radii), as loading a camera fits it. fov stays unless it is outside [5, 150]
// degrees (then 45). Nullopt when the bounds are empty or not finite, and for the clip-space
// projection (its scene is already clip coordinates: no view moves it).
std::optional<ViewParams> fitView(const ViewParams& view, const std::optional<Camera>& camera, const Bounds3& bounds);

}  // namespace zbuf
