// The CLI's view options. See view_options.h.
#include "cli/view_options.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "renderer/view/sample_offsets.h"

namespace zbuf::cli {

std::pair<int, int> parseDims(const std::string& s, const std::string& what) {
  const auto x = s.find('x');
  int w = 0, h = 0;
  bool ok = x != std::string::npos;
  if (ok) {
    const auto [e1, r1] = std::from_chars(s.data(), s.data() + x, w);
    const auto [e2, r2] = std::from_chars(s.data() + x + 1, s.data() + s.size(), h);
    ok = r1 == std::errc() && r2 == std::errc() && e1 == s.data() + x && e2 == s.data() + s.size();
  }
  if (!ok) throw UsageError(what + ", found '" + s + "'");
  return {w, h};
}

namespace {

void checkBinaryLayout(const std::string& name) {
  if (!BinaryLayout::parse(name))
    throw UsageError("--binary-layout: expected be32, le32, be64 or le64, found '" + name + "'");
}

}  // namespace

LoadedSource loadAnySource(const std::string& name, const std::string& legacyLayout, const LimitOptions& limits) {
  checkBinaryLayout(legacyLayout);
  SceneLoadSettings settings;
  settings.binaryLayout = legacyLayout;
  limits.applyTo(settings);
  return readSceneSource(name, settings.loadOptions());
}

void LimitOptions::addTo(CLI::App& app) {
  app.add_option("--max-triangles", maxTriangles,
                 "The most triangles a scene may become (generators, spheres, polygons), checked before they are made")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--max-file-mb", maxFileMb, "The largest scene or camera file read, in MiB")
      ->capture_default_str()
      ->check(CLI::Range(std::uint64_t(1), std::uint64_t(1) << 24));
}

void LimitOptions::applyTo(SceneLoadSettings& settings) const {
  settings.maxTriangles = maxTriangles;
  settings.maxFileBytes = maxFileMb << 20;
}

void ViewOptions::addTo(CLI::App& app, bool sceneRequired) {
  app.add_option("SCENE", scene,
                 "Scene: a file (.sc, .bpt patches, or a mesh Assimp reads), or a generator: "
                 "random:N[:seed=S][:size=X], sphere:SLICESxSTACKS, grid:NxM, torus:R,r,SxT, ellipsoid:A,B,C,SxT, "
                 "cylinder:R,H,SxT, cone:R,H,SxT, paraboloid:R,H,SxT, teapot:N, teapot:flat=T, bezier:N:FILE, "
                 "terrain:seed=S,depth=D,roughness=R, mountain:... (docs/primitives.md)")
      ->required(sceneRequired);
  app.add_option("--cam", camFile, "Camera file (.cam); its camera wins over the scene's");
  app.add_option("--size", size, "Canvas WIDTHxHEIGHT in pixels")->capture_default_str();
  app.add_option("--d1", d1, "Observer to frustum centre (default 5, or the camera's focal distance)");
  app.add_option("--d2", d2, "Near plane to far plane, less than 2*d1 (default 4, or fitted to the scene)");
  app.add_option("--fov", fov, "Full vertical field of view in degrees, 0 < fov < 180 (default 40)");
  app.add_option("--rx", rx, "Rotation about x, degrees, about the frustum centre");
  app.add_option("--ry", ry, "Rotation about y, degrees");
  app.add_option("--rz", rz, "Rotation about z, degrees");
  app.add_option("--tx", tx, "Translation along x, after the rotations");
  app.add_option("--ty", ty, "Translation along y");
  app.add_option("--tz", tz, "Translation along z");
  app.add_option("--colors", colors,
                 "Triangle colours: random, id, material, or shaded (the material lit by one directional light, "
                 "flat per triangle)")
      ->capture_default_str();
  app.add_option("--light", light,
                 "X,Y,Z: the direction the light of --colors shaded shines (default: the scene's first "
                 "directional light, else 0.4,-0.5,-0.77)");
  app.add_option("--depth-format", depthFormat, "Depth buffer: z24 (24-bit integers) or f32")
      ->capture_default_str();
  app.add_option("--samples", samples, "Samples per pixel, 1 to 256: shifted passes, box-filtered (Red Book jitter "
                                      "tables for 2, 3, 4, 8, 15, 24, 66)")
      ->capture_default_str();
  app.add_option("--projection", projection,
                 "perspective, orthographic, axonometric or oblique (parallel volumes: the frustum's "
                 "cross-section at the centre plane)")
      ->capture_default_str();
  app.add_option("--axonometric", axonometric,
                 "With --projection axonometric: isometric, dimetric:ALPHA,BETA or trimetric:ALPHA,BETA "
                 "(Q = Rx(ALPHA) Ry(BETA), degrees)")
      ->capture_default_str();
  app.add_option("--oblique", oblique,
                 "With --projection oblique: cavalier, cabinet or L[,PHI] (foreshortening, angle in degrees)")
      ->capture_default_str();
  app.add_option("--face", face, "With --projection oblique: the face parallel to the picture plane, xy, zy or xz")
      ->capture_default_str();
  app.add_option("--frustum", frustum,
                 "discard: drop a triangle with a vertex on or outside the frustum (the handout's rule); "
                 "clip: clip it as OpenGL does (contract 4.3)")
      ->capture_default_str();
  app.add_option("--shading", shading,
                 "flat: one colour per triangle (the contract's); smooth: the vertices' colours interpolated "
                 "perspective-correct as GL_SMOOTH (per-vertex materials and normals; docs/shading.md)")
      ->capture_default_str();
  app.add_option("--dof", dof,
                 "Depth of field APERTURE,FOCUS: the eye moves across a lens of radius APERTURE (world units), "
                 "the plane at distance FOCUS stays sharp; one lens point per --samples pass (docs/blur.md)");
  app.add_option("--motion", motion,
                 "Motion blur: TARGET[:move=X,Y,Z][:spin=DEG[,AX,AY,AZ]][:about=X,Y,Z], TARGET an object's name, "
                 "#N or *; over the shutter the object moves and turns; one time per --samples pass (repeatable)")
      ->allow_extra_args(false);
  app.add_option("--keys", keys, "A keyframe file (docs/animation.md): objects, triangles, vertices and sliders over time");
  app.add_option("--frame", frame, "With --keys: the frame drawn (default 0)");
  app.add_option("--shutter", shutter,
                 "How long the shutter stays open, in frames from --frame (default 1 with --motion, else 0: no blur)");
  app.add_option("--sphere-res", sphereRes, "Sphere tessellation SLICESxSTACKS")->capture_default_str();
  app.add_option("--binary-layout", binaryLayout,
                 "Byte order and long size of binary Composer files older than 2.1 (be32, le32, be64, le64)")
      ->capture_default_str();
  limits.addTo(app);
}

ViewingState makeViewingState(const ViewOptions& o) {
  const auto mode = parseColorMode(o.colors);
  if (!mode) throw UsageError("--colors: expected random, id, material or shaded, found '" + o.colors + "'");
  const auto format = parseDepthFormat(o.depthFormat);
  if (!format) throw UsageError("--depth-format: expected z24 or f32, found '" + o.depthFormat + "'");
  const auto [w, h] = parseDims(o.size, "--size: expected WIDTHxHEIGHT such as 400x300");
  if (o.samples < 1 || o.samples > kMaxSamples)
    throw UsageError("--samples: expected 1 to " + std::to_string(kMaxSamples) + ", found " + std::to_string(o.samples));

  const auto frustumMode = parseFrustumMode(o.frustum);
  if (!frustumMode) throw UsageError("--frustum: expected discard or clip, found '" + o.frustum + "'");
  const auto shading = parseShading(o.shading);
  if (!shading) throw UsageError("--shading: expected flat or smooth, found '" + o.shading + "'");
  ProjectionParams projection;
  const auto kind = parseProjection(o.projection);
  if (!kind)
    throw UsageError("--projection: expected perspective, orthographic, axonometric or oblique, found '" +
                     o.projection + "'");
  projection.kind = *kind;
  if (!parseAxonometric(o.axonometric, projection))
    throw UsageError("--axonometric: expected isometric, dimetric:ALPHA,BETA or trimetric:ALPHA,BETA, found '" +
                     o.axonometric + "'");
  if (!parseOblique(o.oblique, projection))
    throw UsageError("--oblique: expected cavalier, cabinet or L[,PHI], found '" + o.oblique + "'");
  const auto face = parseObliqueFace(o.face);
  if (!face) throw UsageError("--face: expected xy, zy or xz, found '" + o.face + "'");
  projection.face = *face;

  const SceneLoadSettings settings = o.loadSettings();
  ViewingState state;
  state.setCanvasSize(w, h);
  state.setColorMode(*mode);
  state.setDepthFormat(*format);
  state.setSamples(o.samples);
  state.setProjection(projection);
  state.setFrustumMode(*frustumMode);
  state.setShading(*shading);
  std::shared_ptr<const LoadedScene> scene = loadSceneSource(o.scene, settings);
  if (!o.camFile.empty()) state.setCameraFile(o.camFile, loadCameraFile(o.camFile, settings));
  state.setScene(std::move(scene));

  if (!o.light.empty()) {
    glm::vec3 l;
    const char* p = o.light.c_str();
    bool ok = true;
    for (int a = 0; a < 3 && ok; ++a) {
      char* end = nullptr;
      l[a] = std::strtof(p, &end);
      ok = end != p && (a == 2 ? *end == '\0' : *end == ',');
      p = end + 1;
    }
    if (!ok || !std::isfinite(l.x) || !std::isfinite(l.y) || !std::isfinite(l.z) || (l.x == 0 && l.y == 0 && l.z == 0))
      throw UsageError("--light: expected a direction X,Y,Z that is not zero, such as 0.4,-0.5,-0.77, found '" + o.light +
                       "'");
    state.setLightDirection(l);
  }
  if (!o.dof.empty()) {
    const std::size_t comma = o.dof.find(',');
    DepthOfField dof;
    char* end = nullptr;
    const std::string a = o.dof.substr(0, comma), f = comma == std::string::npos ? "" : o.dof.substr(comma + 1);
    dof.aperture = std::strtod(a.c_str(), &end);
    const bool aOk = !a.empty() && *end == '\0';
    dof.focus = std::strtod(f.c_str(), &end);
    if (!aOk || f.empty() || *end != '\0')
      throw UsageError("--dof: expected APERTURE,FOCUS such as 0.1,5, found '" + o.dof + "'");
    state.setDepthOfField(dof);  // validates
  }
  if (!o.motion.empty() && !o.keys.empty()) throw UsageError("--motion and --keys: give one or the other");
  if (!o.motion.empty()) {
    std::vector<std::string> arguments;
    for (const std::string& m : o.motion) arguments.insert(arguments.end(), {"--motion", m});
    state.setAnimation(std::make_shared<const Animation>(parseMotionOptions(o.motion)), arguments);
  } else if (!o.keys.empty()) {
    state.setAnimation(std::make_shared<const Animation>(readKeyframeFile(o.keys)), {"--keys", o.keys});
  } else if (o.shutter || o.frame != 0) {
    throw UsageError(std::string(o.shutter ? "--shutter" : "--frame") + ": needs something that moves (--motion or --keys)");
  }

  ViewParams v = state.view();
  o.applySliders(v);
  state.setView(v);  // validates
  if (state.animation()) {
    state.setFrame(o.frame);  // the keyed sliders win over the given ones
    state.setShutter(o.shutter.value_or(o.motion.empty() ? 0.0 : 1.0));
  }
  return state;
}

SceneLoadSettings ViewOptions::loadSettings() const {
  const auto [slices, stacks] = parseDims(sphereRes, "--sphere-res: expected SLICESxSTACKS such as 32x16");
  if (slices < 3 || stacks < 2) throw UsageError("--sphere-res: expected at least 3 slices and 2 stacks");
  checkBinaryLayout(binaryLayout);
  SceneLoadSettings settings;
  settings.binaryLayout = binaryLayout;
  settings.sphereSlices = slices;
  settings.sphereStacks = stacks;
  limits.applyTo(settings);
  return settings;
}

void ViewOptions::applySliders(ViewParams& v) const {
  auto apply = [](double& field, const std::optional<double>& value) {
    if (value) field = *value;
  };
  apply(v.d1, d1), apply(v.d2, d2), apply(v.fov, fov);
  apply(v.rx, rx), apply(v.ry, ry), apply(v.rz, rz);
  apply(v.tx, tx), apply(v.ty, ty), apply(v.tz, tz);
}

std::pair<int, int> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  int k = 0, n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    std::size_t endK = 0, endN = 0;
    k = std::stoi(text.substr(0, slash), &endK);
    n = std::stoi(text.substr(slash + 1), &endN);
    if (endK != slash || endN != text.size() - slash - 1) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw UsageError("--shard: expected K/N such as 2/4, found '" + text + "'");
  }
  if (n < 1 || k < 1 || k > n) throw UsageError("--shard: expected 1 <= K <= N, found '" + text + "'");
  return {k, n};
}

RenderRequest prepare(const ViewOptions& o) { return makeViewingState(o).request(); }

}  // namespace zbuf::cli
