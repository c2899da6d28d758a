// Stage: view. The projections of contract sections 2 and 2b: perspective (the default),
// orthographic, axonometric and oblique, with their parameters and the names the command
// line and the viewer use for them. In: option text; out: the parameters, and the
// orientation Q and the projection P they give (view.cpp composes them with the sliders).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <glm/mat4x4.hpp>

#include "renderer/math/name_table.h"

namespace zbuf {

// ClipSpace: V = P = identity, so the scene's coordinates are clip coordinates (w = 1) and a
// vertex (x, y, z) lands at window ((x + 1) W / 2, (y + 1) H / 2, (z + 1) / 2) whatever the
// sliders say: how the conformance suite places triangles exactly on pixel centres, on the
// 1/256 lattice or on the frustum planes. A sample pass's shift is a translation in NDC.
enum class Projection { Perspective, Orthographic, Axonometric, Oblique, ClipSpace };
// The model's face parallel to the picture plane in an oblique view.
enum class ObliqueFace { XY, ZY, XZ };

constexpr double kIsometricAlpha = 35.26438968275466;  // atan(1 / sqrt 2), degrees
constexpr double kIsometricBeta = 45;

struct ProjectionParams {
  Projection kind = Projection::Perspective;
  double alpha = kIsometricAlpha, beta = kIsometricBeta;  // axonometric: Q = Rx(alpha) Ry(beta)
  double length = 1, phi = 45;                            // oblique: foreshortening L, angle phi (degrees)
  ObliqueFace face = ObliqueFace::XY;

  bool parallel() const { return kind != Projection::Perspective; }
  bool operator==(const ProjectionParams&) const = default;
};

inline constexpr NameTable<Projection, 5> kProjectionNames{{{{"perspective", Projection::Perspective},
                                                             {"orthographic", Projection::Orthographic},
                                                             {"axonometric", Projection::Axonometric},
                                                             {"oblique", Projection::Oblique},
                                                             {"clip-space", Projection::ClipSpace}}}};
inline constexpr NameTable<ObliqueFace, 3> kObliqueFaceNames{
    {{{"xy", ObliqueFace::XY}, {"zy", ObliqueFace::ZY}, {"xz", ObliqueFace::XZ}}}};
constexpr std::optional<Projection> parseProjection(std::string_view name) { return kProjectionNames.parse(name); }
constexpr std::string_view toString(Projection p) { return kProjectionNames.name(p); }
constexpr std::optional<ObliqueFace> parseObliqueFace(std::string_view name) { return kObliqueFaceNames.parse(name); }
constexpr std::string_view toString(ObliqueFace f) { return kObliqueFaceNames.name(f); }

// `--axonometric isometric|dimetric:ALPHA,BETA|trimetric:ALPHA,BETA` into alpha and beta;
// false for text of another shape.
bool parseAxonometric(std::string_view text, ProjectionParams& out);
// `--oblique cavalier|cabinet|L[,PHI]` into length and phi; false for text of another shape.
bool parseOblique(std::string_view text, ProjectionParams& out);

// The option values that give these parameters back exactly (shortest round-trip decimals).
std::string axonometricArgument(const ProjectionParams& p);
std::string obliqueArgument(const ProjectionParams& p);

// Q of contract section 2b: identity for perspective and orthographic, Rx(alpha) Ry(beta)
// for axonometric, the face's turn for oblique.
glm::dmat4 projectionOrientation(const ProjectionParams& p);

}  // namespace zbuf
