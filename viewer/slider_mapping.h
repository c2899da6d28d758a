// The viewer's slider tracks: a value in, a track position (0 .. kTrack) out, and back.
// Mapped so that the useful views are not a sliver of the track (docs/viewer.md):
//  - d1 and d2: logarithmic, from a fiftieth to fifty times the value the view was reset
//    to (the loaded camera's, or the defaults), so every factor of two is the same length;
//  - fov: linear over (1, 179) degrees, its whole meaningful range;
//  - rotations: linear over -180 .. 180 degrees about the reset value (0);
//  - translations: linear over +-2 radius of the scene's bounding sphere (d1 without a
//    scene), about the reset value (0);
//  - samples: linear, whole numbers 1 .. 66.
// A value typed into the field may lie off the track; the handle then rests at the end.
#pragma once

#include <algorithm>
#include <cmath>

namespace zbuf::viewer {

constexpr int kTrack = 1000;

struct SliderMapping {
  enum class Kind { Linear, Log };
  Kind kind = Kind::Linear;
  double lo = 0, hi = 1;
  bool integer = false;

  static SliderMapping linear(double lo, double hi) { return {Kind::Linear, lo, hi, false}; }
  static SliderMapping logarithmic(double centre, double factor) {
    return {Kind::Log, centre / factor, centre * factor, false};
  }

  int toPosition(double v) const {
    double t = kind == Kind::Log ? (std::log(std::max(v, lo)) - std::log(lo)) / (std::log(hi) - std::log(lo))
                                 : (v - lo) / (hi - lo);
    if (!std::isfinite(t)) t = 0;
    return int(std::lround(std::clamp(t, 0.0, 1.0) * kTrack));
  }

  // The value at a track position, rounded to 4 significant digits (or a whole number), so
  // that values read well in fields and command lines.
  double fromPosition(int position) const {
    const double t = double(std::clamp(position, 0, kTrack)) / kTrack;
    double v = kind == Kind::Log ? std::exp(std::log(lo) + t * (std::log(hi) - std::log(lo))) : lo + t * (hi - lo);
    if (integer) return std::round(v);
    if (v == 0) return 0;
    const double scale = std::pow(10.0, 3 - std::floor(std::log10(std::abs(v))));
    return std::round(v * scale) / scale;
  }
};

}  // namespace zbuf::viewer
