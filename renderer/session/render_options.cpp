// Stage: session. See render_options.h.
#include "renderer/session/render_options.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "renderer/math/decimal.h"
#include "renderer/view/projection.h"
#include "renderer/view/sample_offsets.h"

namespace zbuf {
namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// The whole string as one value of type T (anything left over is a mistake).
template <class T>
T whole(const std::string& option, const std::string& text, const std::string& expected) {
  T v = 0;
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || p != end) throw UsageError(option + ": expected " + expected + ", found " + quoted(text));
  return v;
}

double number(const std::string& option, const std::string& text) { return whole<double>(option, text, "a number"); }

// A whole number in [lo, hi]; `expected` says so in the message ("1 to 256").
template <class Int>
Int wholeIn(const std::string& option, const std::string& text, Int lo, Int hi, const std::string& expected) {
  const Int n = whole<Int>(option, text, expected);
  if (n < lo || n > hi) throw UsageError(option + ": expected " + expected + ", found " + text);
  return n;
}

template <class Table>
auto named(const Table& table, const std::string& option, const std::string& text) {
  const auto value = table.parse(text);
  if (!value) throw UsageError(table.expected(option, text));
  return *value;
}

glm::vec3 direction(const std::string& text) {
  glm::vec3 l(0.0f);
  const char* p = text.c_str();
  bool ok = true;
  for (int a = 0; a < 3 && ok; ++a) {
    char* end = nullptr;
    l[a] = std::strtof(p, &end);
    ok = end != p && (a == 2 ? *end == '\0' : *end == ',');
    p = end + 1;
  }
  if (!ok || !std::isfinite(l.x) || !std::isfinite(l.y) || !std::isfinite(l.z) || (l.x == 0 && l.y == 0 && l.z == 0))
    throw UsageError("--light: expected a direction X,Y,Z that is not zero, such as 0.4,-0.5,-0.77, found " +
                     quoted(text));
  return l;
}

DepthOfField lens(const std::string& text) {
  const std::size_t comma = text.find(',');
  DepthOfField dof;
  char* end = nullptr;
  const std::string a = text.substr(0, comma), f = comma == std::string::npos ? "" : text.substr(comma + 1);
  dof.aperture = std::strtod(a.c_str(), &end);
  const bool aOk = !a.empty() && *end == '\0';
  dof.focus = std::strtod(f.c_str(), &end);
  if (!aOk || f.empty() || *end != '\0')
    throw UsageError("--dof: expected APERTURE,FOCUS such as 0.1,5, found " + quoted(text));
  return dof;  // its values are checked where it is applied (ViewingState::setDepthOfField)
}

// The sliders: option, field of RenderOptions and field of ViewParams, in the help's order.
struct SliderField {
  const char* name;
  std::optional<double> RenderOptions::*option;
  double ViewParams::*view;
};
constexpr SliderField kSliders[] = {
    {"--d1", &RenderOptions::d1, &ViewParams::d1}, {"--d2", &RenderOptions::d2, &ViewParams::d2},
    {"--fov", &RenderOptions::fov, &ViewParams::fov}, {"--rx", &RenderOptions::rx, &ViewParams::rx},
    {"--ry", &RenderOptions::ry, &ViewParams::ry},   {"--rz", &RenderOptions::rz, &ViewParams::rz},
    {"--tx", &RenderOptions::tx, &ViewParams::tx},   {"--ty", &RenderOptions::ty, &ViewParams::ty},
    {"--tz", &RenderOptions::tz, &ViewParams::tz}};

template <std::size_t I>
void setSliderAt(RenderOptions& o, const std::string& v) {
  o.*(kSliders[I].option) = number(kSliders[I].name, v);
}

using Setter = void (*)(RenderOptions&, const std::string&);

std::vector<RenderOptionSpec> makeSpecs() {
  const std::string binaryLayouts = "be32, le32, be64 or le64";
  std::vector<RenderOptionSpec> s;
  // name, what its value is called in the help, the help, the setter, the default shown.
  auto add = [&s](std::string name, std::string valueName, std::string help, Setter set,
                  std::string defaultText = {}) -> RenderOptionSpec& {
    RenderOptionSpec spec;
    spec.name = std::move(name);
    spec.valueName = std::move(valueName);
    spec.help = std::move(help);
    spec.set = set;
    spec.defaultText = std::move(defaultText);
    return s.emplace_back(std::move(spec));
  };
  add("SCENE", "SCENE",
               "Scene: a file (.sc, .bpt patches, or a mesh Assimp reads), or a generator: "
               "random:N[:seed=S][:size=X], sphere:SLICESxSTACKS, grid:NxM, torus:R,r,SxT, ellipsoid:A,B,C,SxT, "
               "cylinder:R,H,SxT, cone:R,H,SxT, paraboloid:R,H,SxT, teapot:N, teapot:flat=T, bezier:N:FILE, "
               "terrain:seed=S,depth=D,roughness=R, mountain:... (docs/primitives.md)",
               [](RenderOptions& o, const std::string& v) { o.scene = v; });
  add("--cam", "FILE", "Camera file (.cam); its camera wins over the scene's",
               [](RenderOptions& o, const std::string& v) { o.camFile = v; });
  add("--size", "WxH", "Canvas WIDTHxHEIGHT in pixels",
               [](RenderOptions& o, const std::string& v) {
                 std::tie(o.width, o.height) = parseDims(v, "--size: expected WIDTHxHEIGHT such as 400x300");
               },
               "400x300");
  const char* sliderHelp[] = {
      "Observer to frustum centre (default 5, or the camera's focal distance)",
      "Near plane to far plane, less than 2*d1 (default 4, or fitted to the scene)",
      "Full vertical field of view in degrees, 0 < fov < 180 (default 40)",
      "Rotation about x, degrees, about the frustum centre",
      "Rotation about y, degrees",
      "Rotation about z, degrees",
      "Translation along x, after the rotations",
      "Translation along y",
      "Translation along z"};
  void (*const sliderSetters[])(RenderOptions&, const std::string&) = {
      setSliderAt<0>, setSliderAt<1>, setSliderAt<2>, setSliderAt<3>, setSliderAt<4>,
      setSliderAt<5>, setSliderAt<6>, setSliderAt<7>, setSliderAt<8>};
  for (std::size_t i = 0; i < std::size(kSliders); ++i) add(kSliders[i].name, "NUMBER", sliderHelp[i], sliderSetters[i]);
  add("--colors", "NAME",
               "Triangle colours: " + kColorModeNames.list() +
                   " (shaded: the material lit by one directional light, flat per triangle)",
               [](RenderOptions& o, const std::string& v) { o.colorMode = named(kColorModeNames, "--colors", v); },
               "random");
  add("--light", "X,Y,Z",
               "X,Y,Z: the direction the light of --colors shaded shines (default: the scene's first "
               "directional light, else 0.4,-0.5,-0.77)",
               [](RenderOptions& o, const std::string& v) { o.light = direction(v); });
  add("--depth-format", "NAME", "Depth buffer: " + kDepthFormatNames.list() + " (z24: 24-bit integers; f32: float)",
               [](RenderOptions& o, const std::string& v) {
                 o.depthFormat = named(kDepthFormatNames, "--depth-format", v);
               },
               "z24");
  add("--samples", "N",
               "Samples per pixel, 1 to " + std::to_string(kMaxSamples) +
                   ": shifted passes, box-filtered (Red Book jitter tables for 2, 3, 4, 8, 15, 24, 66)",
               [](RenderOptions& o, const std::string& v) {
                 o.samples = wholeIn<int>("--samples", v, 1, kMaxSamples, "1 to " + std::to_string(kMaxSamples));
               },
               "1");
  add("--projection", "NAME",
               kProjectionNames.list() +
                   " (parallel volumes: the frustum's cross-section at the centre plane; clip-space: the scene's "
                   "coordinates are clip coordinates, as the conformance patterns use)",
               [](RenderOptions& o, const std::string& v) {
                 o.projection.kind = named(kProjectionNames, "--projection", v);
               },
               "perspective");
  add("--axonometric", "SPEC",
               "With --projection axonometric: isometric, dimetric:ALPHA,BETA or trimetric:ALPHA,BETA "
               "(Q = Rx(ALPHA) Ry(BETA), degrees)",
               [](RenderOptions& o, const std::string& v) {
                 if (!parseAxonometric(v, o.projection))
                   throw UsageError("--axonometric: expected isometric, dimetric:ALPHA,BETA or trimetric:ALPHA,BETA, found " +
                                    quoted(v));
               },
               "isometric");
  add("--oblique", "SPEC",
               "With --projection oblique: cavalier, cabinet or L[,PHI] (foreshortening, angle in degrees)",
               [](RenderOptions& o, const std::string& v) {
                 if (!parseOblique(v, o.projection))
                   throw UsageError("--oblique: expected cavalier, cabinet or L[,PHI], found " + quoted(v));
               },
               "cavalier");
  add("--face", "NAME",
               "With --projection oblique: the face parallel to the picture plane, " + kObliqueFaceNames.list(),
               [](RenderOptions& o, const std::string& v) { o.projection.face = named(kObliqueFaceNames, "--face", v); },
               "xy");
  add("--frustum", "NAME",
               kFrustumModeNames.list() +
                   " (discard: drop a triangle with a vertex on or outside the frustum, the handout's rule; "
                   "clip: clip it as OpenGL does, contract 4.3)",
               [](RenderOptions& o, const std::string& v) { o.frustumMode = named(kFrustumModeNames, "--frustum", v); },
               "discard");
  add("--shading", "NAME",
               kShadingNames.list() +
                   " (flat: one colour per triangle, the contract's; smooth: the vertices' colours interpolated "
                   "perspective-correct as GL_SMOOTH, per-vertex materials and normals; docs/shading.md)",
               [](RenderOptions& o, const std::string& v) { o.shading = named(kShadingNames, "--shading", v); },
               "flat");
  add("--dof", "APERTURE,FOCUS",
               "Depth of field APERTURE,FOCUS: the eye moves across a lens of radius APERTURE (world units), "
               "the plane at distance FOCUS stays sharp; one lens point per --samples pass (docs/blur.md)",
               [](RenderOptions& o, const std::string& v) { o.dof = lens(v); });
  add("--motion", "SPEC",
               "Motion blur: TARGET[:move=X,Y,Z][:spin=DEG[,AX,AY,AZ]][:about=X,Y,Z], TARGET an object's name, "
               "#N or *; over the shutter the object moves and turns; one time per --samples pass (repeatable)",
               [](RenderOptions& o, const std::string& v) { o.motion.push_back(v); })
      .repeatable = true;
  add("--keys", "FILE", "A keyframe file (docs/animation.md): objects, triangles, vertices and sliders over time",
               [](RenderOptions& o, const std::string& v) { o.keys = v; });
  add("--frame", "FRAME", "With --keys: the frame drawn (default 0)",
               [](RenderOptions& o, const std::string& v) { o.frame = number("--frame", v); });
  add("--shutter", "FRAMES",
               "How long the shutter stays open, in frames from --frame (default 1 with --motion, else 0: no blur)",
               [](RenderOptions& o, const std::string& v) { o.shutter = number("--shutter", v); });
  add("--sphere-res", "SxT", "Sphere tessellation SLICESxSTACKS",
               [](RenderOptions& o, const std::string& v) {
                 const auto [slices, stacks] = parseDims(v, "--sphere-res: expected SLICESxSTACKS such as 32x16");
                 if (slices < 3 || stacks < 2) throw UsageError("--sphere-res: expected at least 3 slices and 2 stacks");
                 o.sphereSlices = slices, o.sphereStacks = stacks;
               },
               "32x16");
  add("--binary-layout", "NAME",
               "Byte order and long size of binary Composer files older than 2.1 (" + binaryLayouts + ")",
               [](RenderOptions& o, const std::string& v) {
                 if (!BinaryLayout::parse(v))
                   throw UsageError("--binary-layout: expected be32, le32, be64 or le64, found " + quoted(v));
                 o.binaryLayout = v;
               },
               "be32");
  add("--max-triangles", "N",
               "The most triangles a scene may become (generators, spheres, polygons), checked before they are made",
               [](RenderOptions& o, const std::string& v) {
                 o.limits.maxTriangles = wholeIn<std::uint64_t>("--max-triangles", v, 1, std::numeric_limits<std::uint64_t>::max(),
                                                                "a positive whole number");
               },
               std::to_string(kDefaultMaxTriangles))
      .limit = true;
  add("--max-file-mb", "MIB", "The largest scene or camera file read, in MiB",
               [](RenderOptions& o, const std::string& v) {
                 constexpr std::uint64_t most = std::uint64_t(1) << 24;
                 o.limits.maxFileMb = wholeIn<std::uint64_t>("--max-file-mb", v, 1, most, "1 to " + std::to_string(most));
               },
               std::to_string(kDefaultMaxFileBytes >> 20))
      .limit = true;
  return s;
}

}  // namespace

const std::vector<RenderOptionSpec>& renderOptionSpecs() {
  static const std::vector<RenderOptionSpec> specs = makeSpecs();
  return specs;
}

std::pair<int, int> parseDims(const std::string& s, const std::string& what) {
  const auto x = s.find('x');
  int w = 0, h = 0;
  bool ok = x != std::string::npos;
  if (ok) {
    const auto [e1, r1] = std::from_chars(s.data(), s.data() + x, w);
    const auto [e2, r2] = std::from_chars(s.data() + x + 1, s.data() + s.size(), h);
    ok = r1 == std::errc() && r2 == std::errc() && e1 == s.data() + x && e2 == s.data() + s.size();
  }
  if (!ok) throw UsageError(what + ", found " + quoted(s));
  return {w, h};
}

void LimitOptions::applyTo(SceneLoadSettings& settings) const {
  settings.maxTriangles = maxTriangles;
  settings.maxFileBytes = maxFileMb << 20;
}

RenderOptions parseRenderArguments(const std::vector<std::string>& args) {
  const std::vector<RenderOptionSpec>& specs = renderOptionSpecs();
  RenderOptions o;
  std::vector<bool> given(specs.size(), false);
  bool sceneGiven = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (!a.starts_with("--")) {
      if (sceneGiven) throw RenderArgumentError(i, "not an option of zbuf render: " + quoted(a));
      o.scene = a, sceneGiven = true;
      continue;
    }
    const std::size_t eq = a.find('=');
    const std::string name = a.substr(0, eq);
    std::size_t k = 0;
    while (k < specs.size() && specs[k].name != name) ++k;
    if (k == specs.size()) throw RenderArgumentError(i, "not an option of zbuf render: " + quoted(name));
    const RenderOptionSpec& spec = specs[k];
    if (given[k] && !spec.repeatable) throw RenderArgumentError(i, name + ": given twice (it takes one value)");
    given[k] = true;
    std::string value;
    std::size_t at = i;
    if (eq != std::string::npos) {
      value = a.substr(eq + 1);
    } else {
      if (i + 1 == args.size()) throw RenderArgumentError(i, name + ": expected a value after it");
      value = args[at = ++i];
    }
    try {
      spec.set(o, value);
    } catch (const UsageError& e) {
      throw RenderArgumentError(at, e.what());
    }
  }
  if (!sceneGiven) throw RenderArgumentError(0, "expected the scene first (a file or a generator)");
  return o;
}

void RenderOptions::check() const {
  if (!motion.empty() && !keys.empty()) throw UsageError("--motion and --keys: give one or the other");
  if (motion.empty() && keys.empty() && (shutter || frame != 0))
    throw UsageError(std::string(shutter ? "--shutter" : "--frame") + ": needs something that moves (--motion or --keys)");
}

std::shared_ptr<const Animation> RenderOptions::animation() const {
  check();
  if (!motion.empty()) return std::make_shared<const Animation>(parseMotionOptions(motion));
  if (!keys.empty()) return std::make_shared<const Animation>(readKeyframeFile(keys));
  return nullptr;
}

std::vector<std::string> RenderOptions::animationArguments() const {
  std::vector<std::string> arguments;
  for (const std::string& m : motion) arguments.insert(arguments.end(), {"--motion", m});
  if (!keys.empty()) arguments.insert(arguments.end(), {"--keys", keys});
  return arguments;
}

SceneLoadSettings RenderOptions::loadSettings() const {
  SceneLoadSettings settings;
  settings.binaryLayout = binaryLayout;
  settings.sphereSlices = sphereSlices;
  settings.sphereStacks = sphereStacks;
  limits.applyTo(settings);
  return settings;
}

void RenderOptions::applySliders(ViewParams& v) const {
  for (const SliderField& f : kSliders)
    if (const std::optional<double>& value = this->*f.option) v.*f.view = *value;
}

bool RenderOptions::givesSliders() const {
  for (const SliderField& f : kSliders)
    if ((this->*f.option).has_value()) return true;
  return false;
}

void RenderOptions::applyTo(ViewingState& state) const {
  const std::shared_ptr<const Animation> moving = animation();  // checks first: nothing changed on a mistake here
  if (!moving) state.setAnimation(nullptr, {});
  state.setColorMode(colorMode);
  state.setDepthFormat(depthFormat);
  state.setSamples(samples);
  state.setFrustumMode(frustumMode);
  state.setShading(shading);
  state.resetView(width, height, projection);
  state.setLightDirection(light);
  if (dof) state.setDepthOfField(*dof);
  else if (state.depthOfField().enabled()) state.setDepthOfField({0, state.depthOfField().focus});
  if (moving) state.setAnimation(moving, animationArguments());
  ViewParams v = state.view();
  applySliders(v);
  state.setView(v);  // validates
  if (state.animation()) {
    state.setFrame(frame);  // the keyed sliders win over the given ones
    state.setShutter(shutter.value_or(motion.empty() ? 0.0 : 1.0));
  }
}

ViewingState makeViewingState(const RenderOptions& o) {
  o.check();
  const SceneLoadSettings settings = o.loadSettings();
  ViewingState state;
  std::shared_ptr<const LoadedScene> scene = loadSceneSource(o.scene, settings);
  if (!o.camFile.empty()) state.setCameraFile(o.camFile, loadCameraFile(o.camFile, settings));
  state.setScene(std::move(scene));
  o.applyTo(state);
  return state;
}

std::vector<std::string> renderArguments(const ViewingState& state) {
  std::vector<std::string> a{!state.scene() || state.scene()->source.empty() ? std::string("(no scene)") : state.scene()->source};
  if (!state.cameraFile().empty()) a.insert(a.end(), {"--cam", state.cameraFile()});
  const ViewParams& v = state.view();
  a.insert(a.end(), {"--size", std::to_string(v.width) + "x" + std::to_string(v.height)});
  const std::pair<const char*, double> sliders[] = {{"--d1", v.d1}, {"--d2", v.d2}, {"--fov", v.fov},
                                                    {"--rx", v.rx}, {"--ry", v.ry}, {"--rz", v.rz},
                                                    {"--tx", v.tx}, {"--ty", v.ty}, {"--tz", v.tz}};
  for (const auto& [name, value] : sliders) a.insert(a.end(), {name, roundTripDecimal(value)});
  const ProjectionParams& q = v.projection;
  if (q.parallel()) a.insert(a.end(), {"--projection", std::string(toString(q.kind))});
  if (q.kind == Projection::Axonometric) a.insert(a.end(), {"--axonometric", axonometricArgument(q)});
  if (q.kind == Projection::Oblique)
    a.insert(a.end(), {"--oblique", obliqueArgument(q), "--face", std::string(toString(q.face))});
  a.insert(a.end(), {"--colors", std::string(toString(state.colorMode()))});
  if (const std::optional<glm::vec3>& light = state.lightDirection())
    a.insert(a.end(), {"--light", roundTripDecimal(light->x) + "," + roundTripDecimal(light->y) + "," +
                                      roundTripDecimal(light->z)});
  a.insert(a.end(), {"--depth-format", std::string(toString(state.depthFormat()))});
  a.insert(a.end(), {"--samples", std::to_string(state.samples())});
  if (state.frustumMode() == FrustumMode::Clip) a.insert(a.end(), {"--frustum", "clip"});
  if (state.shading() == Shading::Smooth) a.insert(a.end(), {"--shading", "smooth"});
  if (const DepthOfField& dof = state.depthOfField(); dof.enabled())
    a.insert(a.end(), {"--dof", roundTripDecimal(dof.aperture) + "," + roundTripDecimal(dof.focus)});
  if (state.animation()) {
    a.insert(a.end(), state.animationArguments().begin(), state.animationArguments().end());
    a.insert(a.end(), {"--frame", roundTripDecimal(state.frame()), "--shutter", roundTripDecimal(state.shutter())});
  }
  const SceneLoadSettings s = state.scene() ? state.scene()->settings : SceneLoadSettings{};
  const SceneLoadSettings defaults;
  if (s.sphereSlices != defaults.sphereSlices || s.sphereStacks != defaults.sphereStacks)
    a.insert(a.end(), {"--sphere-res", std::to_string(s.sphereSlices) + "x" + std::to_string(s.sphereStacks)});
  if (s.binaryLayout != defaults.binaryLayout) a.insert(a.end(), {"--binary-layout", s.binaryLayout});
  return a;
}

RenderRequest prepare(const RenderOptions& o) { return makeViewingState(o).request(); }

}  // namespace zbuf
