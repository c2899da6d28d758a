// Stage: view. See projection.h.
#include "renderer/view/projection.h"

#include <charconv>
#include <cmath>

#include "renderer/math/decimal.h"
#include "renderer/math/transform.h"

namespace zbuf {
namespace {

bool parseNumber(std::string_view s, double& v) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(v);
}

// "A,B" as two numbers.
bool parsePair(std::string_view s, double& a, double& b) {
  const auto comma = s.find(',');
  return comma != std::string_view::npos && parseNumber(s.substr(0, comma), a) && parseNumber(s.substr(comma + 1), b);
}

}  // namespace

bool parseAxonometric(std::string_view t, ProjectionParams& out) {
  if (t == "isometric") {
    out.alpha = kIsometricAlpha, out.beta = kIsometricBeta;
    return true;
  }
  for (std::string_view prefix : {"dimetric:", "trimetric:"})
    if (t.substr(0, prefix.size()) == prefix) return parsePair(t.substr(prefix.size()), out.alpha, out.beta);
  return false;
}

bool parseOblique(std::string_view t, ProjectionParams& out) {
  if (t == "cavalier" || t == "cabinet") {
    out.length = t == "cavalier" ? 1.0 : 0.5;
    out.phi = 45;
    return true;
  }
  double l = 0, phi = 45;
  if (t.find(',') != std::string_view::npos ? !parsePair(t, l, phi) : !parseNumber(t, l)) return false;
  out.length = l, out.phi = phi;
  return true;
}

std::string axonometricArgument(const ProjectionParams& p) {
  if (p.alpha == kIsometricAlpha && p.beta == kIsometricBeta) return "isometric";
  // Dimetric and trimetric differ only in name (two or three equal foreshortenings); the
  // angles are what count.
  return "trimetric:" + roundTripDecimal(p.alpha) + "," + roundTripDecimal(p.beta);
}

std::string obliqueArgument(const ProjectionParams& p) {
  if (p.phi == 45 && p.length == 1) return "cavalier";
  if (p.phi == 45 && p.length == 0.5) return "cabinet";
  return roundTripDecimal(p.length) + "," + roundTripDecimal(p.phi);
}

glm::dmat4 projectionOrientation(const ProjectionParams& p) {
  switch (p.kind) {
    case Projection::Axonometric: return rotationX(p.alpha) * rotationY(p.beta);
    case Projection::Oblique:
      return p.face == ObliqueFace::ZY ? rotationY(-90) : p.face == ObliqueFace::XZ ? rotationX(90) : glm::dmat4(1.0);
    default: return glm::dmat4(1.0);
  }
}

}  // namespace zbuf
