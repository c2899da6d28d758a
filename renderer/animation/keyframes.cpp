// Stage: animation. See keyframes.h; the file format is docs/animation.md.
#include "renderer/animation/keyframes.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "renderer/io/json_places.h"
#include "renderer/math/decimal.h"
#include "renderer/math/transform.h"

namespace zbuf {

using nlohmann::json;

double Channel::at(double frame) const {
  if (keys.empty()) return 0;
  if (!(frame > keys.front().frame)) return keys.front().value;
  if (!(frame < keys.back().frame)) return keys.back().value;
  // The segment [k0, k1) holding the frame: the first key after it, and the one before.
  const auto next = std::upper_bound(keys.begin(), keys.end(), frame,
                                     [](double f, const Key& k) { return f < k.frame; });
  const Key& k0 = *(next - 1);
  const Key& k1 = *next;
  if (frame == k0.frame) return k0.value;
  double s = (frame - k0.frame) / (k1.frame - k0.frame);
  if (k0.interpolation == Interpolation::Ease) s = s * s * (3 - 2 * s);
  // v0 + s (v1 - v0): exact at s = 0 and on a flat segment, monotone in s under rounding
  // (each step is), and clamped so that rounding cannot step past v1.
  const double v = k0.value + s * (k1.value - k0.value);
  return std::clamp(v, std::min(k0.value, k1.value), std::max(k0.value, k1.value));
}

glm::dvec3 Vec3Channel::at(double frame, const glm::dvec3& rest) const {
  if (empty()) return rest;
  return {x.at(frame), y.at(frame), z.at(frame)};
}

glm::dmat4 TransformTrack::at(double frame, const glm::dvec3& centre) const {
  const glm::dvec3 r = rotate.at(frame, {0, 0, 0});
  return translation(translate.at(frame, {0, 0, 0})) * translation(centre) *
         rotation(axis, spin.empty() ? 0.0 : spin.at(frame)) * rotationZ(r.z) * rotationY(r.y) * rotationX(r.x) *
         scaling(scale.at(frame, {1, 1, 1})) * translation(-centre);
}

std::string ObjectRef::describe() const {
  if (all) return "every object";
  if (name) return "object '" + *name + "'";
  return "object #" + std::to_string(index.value_or(0));
}

const std::vector<std::string>& viewChannelNames() {
  static const std::vector<std::string> names{"d1", "d2", "fov", "rx", "ry", "rz", "tx", "ty", "tz"};
  return names;
}

ViewParams Animation::viewAt(ViewParams v, double frame) const {
  double* fields[] = {&v.d1, &v.d2, &v.fov, &v.rx, &v.ry, &v.rz, &v.tx, &v.ty, &v.tz};
  const std::vector<std::string>& names = viewChannelNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto it = view.find(names[i]);
    if (it != view.end()) *fields[i] = it->second.at(frame);
  }
  return v;
}

std::pair<double, double> Animation::keyedRange() const {
  double lo = INFINITY, hi = -INFINITY;
  auto add = [&](const Channel& c) {
    if (c.empty()) return;
    lo = std::min(lo, c.keys.front().frame);
    hi = std::max(hi, c.keys.back().frame);
  };
  auto add3 = [&](const Vec3Channel& c) { add(c.x); };
  auto addTrack = [&](const TransformTrack& t) { add3(t.translate), add3(t.rotate), add3(t.scale), add(t.spin); };
  for (const auto& [name, c] : view) add(c);
  for (const ObjectTrack& t : objects) addTrack(t.motion);
  for (const TriangleTrack& t : triangles) addTrack(t.motion);
  for (const VertexTrack& t : vertices) add3(t.offset);
  return lo <= hi ? std::pair{lo, hi} : std::pair{0.0, 0.0};
}

namespace {

// The reader: every value checked where it is, every message at its place.
class Reader {
 public:
  Reader(const std::string& file, const std::string& text) : file_(file), places_(file, text) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
    throw AnimationError(places_.at(pointer) + ": " + message);
  }

  void known(const json& object, const std::string& pointer, const std::set<std::string>& fields,
             const std::string& what) const {
    for (const auto& item : object.items())
      if (!fields.count(item.key())) {
        std::string list;
        for (const std::string& f : fields) list += (list.empty() ? "" : ", ") + f;
        fail(pointer + "/" + jsonPointerToken(item.key()),
             what + ": unknown field '" + item.key() + "' (known: " + list + ")");
      }
  }

  double number(const json& v, const std::string& pointer, const std::string& what) const {
    if (!v.is_number()) fail(pointer, what + ": expected a number, found " + v.dump());
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(pointer, what + ": expected a finite number, found " + v.dump());
    return d;
  }

  std::size_t count(const json& v, const std::string& pointer, const std::string& what) const {
    if (!v.is_number_integer() || v.get<std::int64_t>() < 0)
      fail(pointer, what + ": expected a whole number from 0, found " + v.dump());
    return std::size_t(v.get<std::uint64_t>());
  }

  glm::dvec3 vec3(const json& v, const std::string& pointer, const std::string& what) const {
    if (!v.is_array() || v.size() != 3) fail(pointer, what + ": expected three numbers [x, y, z], found " + v.dump());
    return {number(v[0], pointer + "/0", what), number(v[1], pointer + "/1", what),
            number(v[2], pointer + "/2", what)};
  }

  // A list of keys; `dims` is 1 (numbers) or 3 ([x, y, z]); the channels filled in order.
  void keys(const json& list, const std::string& pointer, const std::string& what, int dims,
            std::vector<Channel*> channels) const {
    if (!list.is_array() || list.empty())
      fail(pointer, what + ": expected a list of keys [{\"frame\": F, \"value\": V}, ...], found " + list.dump());
    for (std::size_t i = 0; i < list.size(); ++i) {
      const json& k = list[i];
      const std::string p = pointer + "/" + std::to_string(i);
      const std::string kw = what + " key " + std::to_string(i + 1);
      if (!k.is_object()) fail(p, kw + ": expected {\"frame\": F, \"value\": V}, found " + k.dump());
      known(k, p, {"frame", "value", "interpolation"}, kw);
      if (!k.contains("frame")) fail(p, kw + ": has no \"frame\"");
      if (!k.contains("value")) fail(p, kw + ": has no \"value\"");
      const double frame = number(k["frame"], p + "/frame", kw + ": frame");
      Interpolation how = Interpolation::Linear;
      if (k.contains("interpolation")) {
        const json& s = k["interpolation"];
        if (s == "linear") how = Interpolation::Linear;
        else if (s == "ease") how = Interpolation::Ease;
        else fail(p + "/interpolation", kw + ": interpolation must be \"linear\" or \"ease\", found " + s.dump());
      }
      if (!channels[0]->keys.empty() && !(frame > channels[0]->keys.back().frame))
        fail(p + "/frame", kw + ": frames must increase, but " + roundTripDecimal(frame) + " follows " +
                               roundTripDecimal(channels[0]->keys.back().frame));
      if (dims == 1) {
        channels[0]->keys.push_back({frame, number(k["value"], p + "/value", kw + ": value"), how});
      } else {
        const glm::dvec3 v = vec3(k["value"], p + "/value", kw + ": value");
        for (int d = 0; d < 3; ++d) channels[std::size_t(d)]->keys.push_back({frame, v[d], how});
      }
    }
  }

  ObjectRef object(const json& v, const std::string& pointer, const std::string& what) const {
    ObjectRef r;
    if (v.is_string()) {
      if (v == "*") r.all = true;
      else r.name = v.get<std::string>();
    } else if (v.is_number_integer() && v.get<std::int64_t>() >= 0) {
      r.index = std::size_t(v.get<std::uint64_t>());
    } else {
      fail(pointer, what + ": expected an object's name, its index from 0, or \"*\", found " + v.dump());
    }
    return r;
  }

  void transform(const json& t, const std::string& pointer, const std::string& what, TransformTrack& m) const {
    if (t.contains("pivot")) m.pivot = vec3(t["pivot"], pointer + "/pivot", what + ": pivot");
    if (t.contains("axis")) {
      m.axis = vec3(t["axis"], pointer + "/axis", what + ": axis");
      if (m.axis == glm::dvec3(0)) fail(pointer + "/axis", what + ": the axis must not be zero");
    }
    auto vec = [&](const char* name, Vec3Channel& c) {
      if (t.contains(name)) keys(t[name], pointer + "/" + name, what + ": " + name, 3, {&c.x, &c.y, &c.z});
    };
    vec("translate", m.translate);
    vec("rotate", m.rotate);
    vec("scale", m.scale);
    if (t.contains("spin")) keys(t["spin"], pointer + "/spin", what + ": spin", 1, {&m.spin});
    if (m.empty()) fail(pointer, what + ": keys nothing (give translate, rotate, spin or scale)");
  }

  std::vector<const json*> tracks(const json& doc, const char* name) const {
    std::vector<const json*> out;
    if (!doc.contains(name)) return out;
    const json& list = doc[name];
    if (!list.is_array()) fail(std::string("/") + name, std::string(name) + ": expected a list, found " + list.dump());
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (!list[i].is_object())
        fail("/" + std::string(name) + "/" + std::to_string(i),
             std::string(name) + " " + std::to_string(i + 1) + ": expected an object, found " + list[i].dump());
      out.push_back(&list[i]);
    }
    return out;
  }

  Animation read(const json& doc) const {
    if (!doc.is_object()) fail("", "expected a keyframe file: {\"zbuf-keys\": 1, ...}");
    known(doc, "", {"zbuf-keys", "note", "frames", "fps", "view", "objects", "triangles", "vertices"}, "the file");
    if (!doc.contains("zbuf-keys")) fail("", "not a keyframe file: it has no \"zbuf-keys\": 1");
    if (doc["zbuf-keys"] != kKeyframeFormatVersion)
      fail("/zbuf-keys", "zbuf-keys " + doc["zbuf-keys"].dump() + " is not a version this zbuf reads (1)");
    Animation a;
    a.source = file_;
    if (doc.contains("note") && !doc["note"].is_string()) fail("/note", "note: expected a string");
    if (doc.contains("frames")) {
      const json& f = doc["frames"];
      if (!f.is_array() || f.size() != 2 || !f[0].is_number_integer() || !f[1].is_number_integer() ||
          f[0].get<std::int64_t>() > f[1].get<std::int64_t>())
        fail("/frames", "frames: expected [FIRST, LAST], whole numbers with FIRST <= LAST, found " + f.dump());
      a.frames = std::pair{int(f[0].get<std::int64_t>()), int(f[1].get<std::int64_t>())};
    }
    if (doc.contains("fps")) {
      a.fps = number(doc["fps"], "/fps", "fps");
      if (!(a.fps > 0 && a.fps <= 1000)) fail("/fps", "fps: expected a number of frames per second in (0, 1000]");
    }
    if (doc.contains("view")) {
      const json& v = doc["view"];
      if (!v.is_object()) fail("/view", "view: expected {\"SLIDER\": [keys], ...}, found " + v.dump());
      const std::vector<std::string>& names = viewChannelNames();
      known(v, "/view", std::set<std::string>(names.begin(), names.end()), "view");
      for (const auto& item : v.items())
        keys(item.value(), "/view/" + item.key(), "view: " + item.key(), 1, {&a.view[item.key()]});
    }
    const std::set<std::string> motionFields{"object", "pivot", "axis", "translate", "rotate", "spin", "scale"};
    std::size_t i = 0;
    for (const json* t : tracks(doc, "objects")) {
      const std::string p = "/objects/" + std::to_string(i), what = "objects " + std::to_string(++i);
      known(*t, p, motionFields, what);
      if (!t->contains("object")) fail(p, what + ": has no \"object\" (a name, an index from 0, or \"*\")");
      ObjectTrack track{object((*t)["object"], p + "/object", what), {}, places_.at(p + "/object")};
      transform(*t, p, what, track.motion);
      a.objects.push_back(std::move(track));
    }
    i = 0;
    std::set<std::string> triangleFields = motionFields;
    triangleFields.erase("object");
    triangleFields.insert("triangle");
    for (const json* t : tracks(doc, "triangles")) {
      const std::string p = "/triangles/" + std::to_string(i), what = "triangles " + std::to_string(++i);
      known(*t, p, triangleFields, what);
      if (!t->contains("triangle")) fail(p, what + ": has no \"triangle\" (its index, contract section 5)");
      const std::size_t index = count((*t)["triangle"], p + "/triangle", what + ": triangle");
      if (index > 0xFFFFFFFEu) fail(p + "/triangle", what + ": no scene has triangle " + std::to_string(index));
      TriangleTrack track{std::uint32_t(index), {}, places_.at(p + "/triangle")};
      transform(*t, p, what, track.motion);
      a.triangles.push_back(std::move(track));
    }
    i = 0;
    for (const json* t : tracks(doc, "vertices")) {
      const std::string p = "/vertices/" + std::to_string(i), what = "vertices " + std::to_string(++i);
      known(*t, p, {"object", "polygon", "vertex", "translate"}, what);
      for (const char* field : {"object", "polygon", "vertex", "translate"})
        if (!t->contains(field)) fail(p, what + ": has no \"" + field + "\"");
      VertexTrack track{object((*t)["object"], p + "/object", what),
                        count((*t)["polygon"], p + "/polygon", what + ": polygon"),
                        count((*t)["vertex"], p + "/vertex", what + ": vertex"),
                        {},
                        places_.at(p + "/object")};
      if (track.object.all) fail(p + "/object", what + ": a vertex belongs to one object, not \"*\"");
      keys((*t)["translate"], p + "/translate", what + ": translate", 3,
           {&track.offset.x, &track.offset.y, &track.offset.z});
      a.vertices.push_back(std::move(track));
    }
    return a;
  }

 private:
  std::string file_;
  JsonPlaces places_;
};

std::string placeOfParseError(const std::string& file, const std::string& text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') ++line, col = 1;
    else ++col;
  }
  return file + ":" + std::to_string(line) + ":" + std::to_string(col);
}

}  // namespace

Animation parseKeyframes(const std::string& text, const std::string& file) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    const std::size_t colon = what.find(": ");
    if (colon != std::string::npos) what = what.substr(colon + 2);
    throw AnimationError(placeOfParseError(file, text, e.byte) + ": not valid JSON: " + what);
  }
  return Reader(file, text).read(doc);
}

Animation readKeyframeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw AnimationError(path + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  if (s.str().size() > (std::size_t(64) << 20)) throw AnimationError(path + ": larger than 64 MiB: not a keyframe file");
  return parseKeyframes(s.str(), path);
}

namespace {

std::vector<double> numbers(const std::string& spec, const std::string& field, const std::string& text) {
  std::vector<double> out;
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    const std::string part = text.substr(from, comma - from);
    char* end = nullptr;
    const double d = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !std::isfinite(d))
      throw AnimationError("--motion '" + spec + "': " + field + ": '" + part + "' is not a number");
    out.push_back(d);
    from = comma + 1;
  }
  return out;
}

Channel ramp(double to) { return Channel{{{0, 0, Interpolation::Linear}, {1, to, Interpolation::Linear}}}; }

}  // namespace

Animation parseMotionOptions(const std::vector<std::string>& specs) {
  Animation a;
  a.source = "--motion";
  for (const std::string& spec : specs) {
    std::vector<std::string> fields;
    for (std::size_t from = 0;;) {
      const std::size_t colon = spec.find(':', from);
      fields.push_back(spec.substr(from, colon == std::string::npos ? std::string::npos : colon - from));
      if (colon == std::string::npos) break;
      from = colon + 1;
    }
    ObjectTrack track;
    track.place = "--motion '" + spec + "'";
    const std::string& target = fields[0];
    if (target.empty()) throw AnimationError(track.place + ": name the object first (NAME, #N or *)");
    if (target == "*") {
      track.object.all = true;
    } else if (target[0] == '#') {
      char* end = nullptr;
      const long long n = std::strtoll(target.c_str() + 1, &end, 10);
      if (target.size() < 2 || *end != '\0' || n < 0)
        throw AnimationError(track.place + ": '" + target + "' is not #N with N a whole number from 0");
      track.object.index = std::size_t(n);
    } else {
      track.object.name = target;
    }
    bool moves = false;
    for (std::size_t i = 1; i < fields.size(); ++i) {
      const std::size_t eq = fields[i].find('=');
      const std::string key = fields[i].substr(0, eq), value = eq == std::string::npos ? "" : fields[i].substr(eq + 1);
      if (eq == std::string::npos || (key != "move" && key != "spin" && key != "about"))
        throw AnimationError(track.place + ": '" + fields[i] + "' is not move=X,Y,Z, spin=DEG[,AX,AY,AZ] or about=X,Y,Z");
      const std::vector<double> v = numbers(spec, key, value);
      if (key == "move") {
        if (v.size() != 3)
          throw AnimationError(track.place + ": move needs three numbers X,Y,Z, found " + std::to_string(v.size()));
        track.motion.translate = {ramp(v[0]), ramp(v[1]), ramp(v[2])};
        moves = true;
      } else if (key == "spin") {
        if (v.size() != 1 && v.size() != 4)
          throw AnimationError(track.place + ": spin needs DEG or DEG,AX,AY,AZ, found " + std::to_string(v.size()) +
                               " numbers");
        track.motion.spin = ramp(v[0]);
        if (v.size() == 4) track.motion.axis = {v[1], v[2], v[3]};
        if (track.motion.axis == glm::dvec3(0)) throw AnimationError(track.place + ": the spin axis must not be zero");
        moves = true;
      } else {
        if (v.size() != 3)
          throw AnimationError(track.place + ": about needs three numbers X,Y,Z, found " + std::to_string(v.size()));
        track.motion.pivot = glm::dvec3(v[0], v[1], v[2]);
      }
    }
    if (!moves) throw AnimationError(track.place + ": moves nothing (give move=X,Y,Z or spin=DEG)");
    a.objects.push_back(std::move(track));
  }
  return a;
}

}  // namespace zbuf
