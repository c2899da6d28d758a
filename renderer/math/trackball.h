// Stage: math. Mouse motion in, rotations out, for direct manipulation: Shoemake's arcball
// (a drag from one point of the ball to another is the rotation that takes the first to the
// second, twice the angle between them on the ball, so a drag there and back is no rotation),
// rotations about one axis for the rings, and angle snapping. Everything is a unit
// quaternion composed relatively (delta * current, renormalized), never accumulated Euler
// angles, so a thousand drags stay a rotation (tests/math/test_trackball.cpp).
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace zbuf {

// A point of the canvas in ball coordinates: centred on the ball, radius 1 at the ball's
// rim, y up. Outside the ball it is pulled onto the rim (the drag then spins about the
// view axis).
glm::dvec3 arcballPoint(glm::dvec2 ball);

// The rotation (eye space: x right, y up, z towards the viewer) that takes arcballPoint(from)
// to arcballPoint(to).
glm::dquat arcballRotation(glm::dvec2 from, glm::dvec2 to);

// The part of `rotation` about `axis` (unit): the swing-twist decomposition's twist, so a
// drag constrained to an axis keeps only the turn about it.
glm::dquat twistAbout(const glm::dquat& rotation, const glm::dvec3& axis);

// The signed angle (radians) of a twist about `axis`.
double twistAngle(const glm::dquat& twist, const glm::dvec3& axis);

// Rounds an angle (radians) to the nearest multiple of `step` (radians; 0: unchanged).
double snapAngle(double angle, double step);

// A world-space rotation applied to a node: its new local rotation when its parent's world
// rotation is `parentWorld` (world = parentWorld * local, so local' = parentWorld^-1 * delta *
// parentWorld * local), renormalized.
glm::dquat applyWorldRotation(const glm::dquat& local, const glm::dquat& parentWorld, const glm::dquat& delta);

}  // namespace zbuf
