// Stage: animation (above scene and view). What moves over time: keyed channels for the view
// sliders, for objects, for single triangles and for single vertices (docs/animation.md),
// read from a keyframe file ("zbuf-keys": 1) or made from the CLI's --motion options. In: the
// keys; out: each channel's value at any time, in frames. Nothing here knows a scene: see
// scene_animation.h for where the tracks' triangles are.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "renderer/view/view.h"

namespace zbuf {

// A mistake in a keyframe file or a --motion option: "FILE:LINE:COL: message".
struct AnimationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

constexpr int kKeyframeFormatVersion = 1;  // "zbuf-keys"

// How a channel goes from a key to the next one (the key's own setting governs the segment
// that leaves it). With s = (t - t0) / (t1 - t0) in [0, 1]:
//  linear: s;  ease (ease-in-ease-out): s^2 (3 - 2 s), a smoothstep whose slope is 0 at both
//  keys and which never overshoots, so values stay between the two keys'.
enum class Interpolation { Linear, Ease };

struct Key {
  double frame = 0;
  double value = 0;
  Interpolation interpolation = Interpolation::Linear;
};

// One number over time. Keys in strictly increasing frame order; before the first key the
// value is the first key's, after the last the last key's, and at a key's frame exactly its
// value (bit for bit).
struct Channel {
  std::vector<Key> keys;
  bool empty() const { return keys.empty(); }
  double at(double frame) const;
};

// Three channels keyed together (a translation, three angles, a scale).
struct Vec3Channel {
  Channel x, y, z;
  bool empty() const { return x.empty(); }
  glm::dvec3 at(double frame, const glm::dvec3& rest) const;  // `rest` where unkeyed
};

// A moving group of triangles: at time t, M(t) = T(translate) T(pivot) R(axis, spin)
// Rz(rz) Ry(ry) Rx(rx) S(scale) T(-pivot), angles in degrees (rotate = (rx, ry, rz), turned
// about x first, as the view sliders are). Unkeyed channels rest at 0 (scale at 1).
struct TransformTrack {
  std::optional<glm::dvec3> pivot;  // unset: the target's own centre (scene_animation.h)
  glm::dvec3 axis{0, 0, 1};
  Vec3Channel translate, rotate, scale;
  Channel spin;
  bool empty() const { return translate.empty() && rotate.empty() && scale.empty() && spin.empty(); }
  glm::dmat4 at(double frame, const glm::dvec3& pivot) const;
};

// An object named in a file or option: by name, by index from 0 (file order), or all.
struct ObjectRef {
  std::optional<std::string> name;
  std::optional<std::size_t> index;
  bool all = false;
  std::string describe() const;  // "object 'ball'", "object #2", "every object"
};

struct ObjectTrack {
  ObjectRef object;
  TransformTrack motion;
  std::string place;  // where it was given, for messages about its target
};

struct TriangleTrack {
  std::uint32_t triangle = 0;  // the scene triangle index (contract section 5)
  TransformTrack motion;
  std::string place;
};

// One vertex of a polygon, moved by an offset: in every triangle of that polygon that uses it.
struct VertexTrack {
  ObjectRef object;
  std::size_t polygon = 0, vertex = 0;  // from 0, within the object and the polygon
  Vec3Channel offset;
  std::string place;
};

// The view sliders a file may key, by name: d1 d2 fov rx ry rz tx ty tz.
const std::vector<std::string>& viewChannelNames();

struct Animation {
  std::string source;                    // the file, or "--motion"
  std::map<std::string, Channel> view;   // slider name -> its keys
  std::vector<ObjectTrack> objects;
  std::vector<TriangleTrack> triangles;
  std::vector<VertexTrack> vertices;
  std::optional<std::pair<int, int>> frames;  // the range the file suggests, first and last
  double fps = 24;

  bool movesGeometry() const { return !objects.empty() || !triangles.empty() || !vertices.empty(); }
  bool movesView() const { return !view.empty(); }
  // The keyed sliders at `frame` written over `base`; the others (and the canvas) kept.
  ViewParams viewAt(ViewParams base, double frame) const;
  // The first and last key of any channel (0, 0 without keys).
  std::pair<double, double> keyedRange() const;
};

// Throws AnimationError at the first mistake, naming the file, line and column.
Animation readKeyframeFile(const std::string& path);
Animation parseKeyframes(const std::string& text, const std::string& file);

// --motion TARGET[:move=X,Y,Z][:spin=DEG[,AX,AY,AZ]][:about=X,Y,Z], one per moving object:
// over the shutter interval, time 0 to 1, the object moves by `move` and turns by DEG about
// the axis (default z) through `about` (default the object's centre). TARGET is an object's
// name, #N for the N-th object from 0, or * for the whole scene. Throws AnimationError
// ("--motion 'ball:move=1,2': move needs three numbers X,Y,Z, found 2").
Animation parseMotionOptions(const std::vector<std::string>& specs);

}  // namespace zbuf
