// Stage: math. The matrix package of contract section 1: translation, rotation about x, y
// and z in degrees, the Haeberli-Akeley window() (glFrustum) and perspective() matrices, and
// the sub-pixel shifted frustum of their accumulation-buffer paper.
// In: plain numbers (double). Out: glm::dmat4, column-major, for column vectors (p' = M p),
// so a matrix goes to glLoadMatrixd unchanged. Haeberli and Akeley print IRIS GL row-vector
// matrices; every matrix here is their matrix transposed.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace zbuf {

glm::dmat4 translation(const glm::dvec3& t);
glm::dmat4 rotationX(double degrees);
glm::dmat4 rotationY(double degrees);
glm::dmat4 rotationZ(double degrees);
// Rotation by `degrees` about `axis` through the origin, counter-clockwise looking down the
// axis toward the origin: glRotated's matrix. The axis is normalized; a zero axis, or zero
// degrees, gives the identity exactly.
glm::dmat4 rotation(const glm::dvec3& axis, double degrees);
glm::dmat4 scaling(const glm::dvec3& s);

// The perspective frustum with the near-plane window [left, right] x [bottom, top] at
// distance zNear, far plane at zFar (both positive): glFrustum's matrix, Haeberli-Akeley's
// window(left, right, bottom, top, near, far).
glm::dmat4 frustum(double left, double right, double bottom, double top, double zNear, double zFar);

// Symmetric frustum from the full vertical field of view in degrees (gluPerspective,
// Haeberli-Akeley perspective()).
glm::dmat4 perspective(double fovyDegrees, double aspect, double zNear, double zFar);

// The frustum whose image is shifted by (pixdx, pixdy) pixels on a width x height canvas
// (Haeberli-Akeley subpixwindow, the Red Book's accFrustum): the window moves by
// -pixdx (right-left)/width and -pixdy (top-bottom)/height.
glm::dmat4 subpixelFrustum(double left, double right, double bottom, double top, double zNear,
                           double zFar, double pixdx, double pixdy, int width, int height);

// The parallel volume [left, right] x [bottom, top] x [-zNear, -zFar] in eye space (glOrtho's
// matrix); zNear may be zero or negative.
glm::dmat4 ortho(double left, double right, double bottom, double top, double zNear, double zFar);

// ortho() with its image shifted by (pixdx, pixdy) pixels, as subpixelFrustum shifts a frustum.
glm::dmat4 subpixelOrtho(double left, double right, double bottom, double top, double zNear, double zFar,
                         double pixdx, double pixdy, int width, int height);

// The oblique shear of contract section 2b: points on the plane z_eye = -d1 stay, a point a
// distance d behind it moves by L d (cos phi, sin phi) (phi in degrees).
glm::dmat4 obliqueShear(double length, double phiDegrees, double d1);

}  // namespace zbuf
