// Stage: scene. See generators.h.
#include "renderer/scene/generators.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/common.hpp>
#include <glm/gtc/quaternion.hpp>

#include "renderer/scene/bezier_patches.h"
#include "renderer/scene/fractals.h"
#include "renderer/scene/indexed_mesh.h"
#include "renderer/scene/limits.h"
#include "renderer/scene/load_scene.h"
#include "renderer/scene/quadrics.h"
#include "renderer/scene/scene_file.h"
#include "renderer/scene/splitmix64.h"
#include "renderer/scene/triangle_colors.h"
#include "renderer/scene/triangulate.h"

namespace zbuf {
namespace {

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == sep) {
      parts.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  return parts;
}

[[noreturn]] void fail(std::string_view spec, const std::string& what) {
  throw GeneratorError("scene '" + std::string(spec) + "': " + what);
}

template <typename T>
T parseNumber(std::string_view spec, std::string_view text, std::string_view what) {
  T value{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size())
    fail(spec, "expected " + std::string(what) + ", found '" + std::string(text) + "'");
  return value;
}

std::pair<int, int> parseDims(std::string_view spec, std::string_view text) {
  const auto x = text.find('x');
  if (x == std::string_view::npos) fail(spec, "expected AxB, found '" + std::string(text) + "'");
  const int a = parseNumber<int>(spec, text.substr(0, x), "a whole number");
  const int b = parseNumber<int>(spec, text.substr(x + 1), "a whole number");
  return {a, b};
}

PolySet trianglesToPolySet(const std::vector<glm::vec3>& tris) {
  PolySet ps;
  ps.type = PolySetType::TriMesh;
  ps.positions = tris;
  ps.polygonStart.resize(tris.size() / 3 + 1);
  for (std::size_t p = 0; p < ps.polygonStart.size(); ++p)
    ps.polygonStart[p] = static_cast<std::uint32_t>(3 * p);
  return ps;
}

Object makeObject(std::string name, PolySet ps) {
  Object o;
  o.name = std::move(name);
  o.materials.push_back(Material{});
  o.shape = std::move(ps);
  return o;
}

// Before anything is allocated: the count a spec asks for against the budget.
void checkBudget(std::string_view spec, std::uint64_t triangles, std::uint64_t maxTriangles) {
  if (triangles > maxTriangles)
    fail(spec, "makes " + std::to_string(triangles) + " triangles, more than " + triangleBudgetHint(maxTriangles));
}

// The procedural primitives' parameters: positional numbers and key=value pairs,
// separated by ',' (or ':', as the older generators are).
struct Parameters {
  std::vector<std::string_view> positional;
  std::vector<std::pair<std::string_view, std::string_view>> named;
};

Parameters parameters(std::string_view spec, std::string_view text) {
  Parameters out;
  if (text.empty()) return out;  // "terrain:" and "arm:": every default
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i)
    if (i == text.size() || text[i] == ',' || text[i] == ':') {
      const std::string_view part = text.substr(start, i - start);
      start = i + 1;
      if (part.empty()) fail(spec, "empty parameter");
      const auto eq = part.find('=');
      if (eq == std::string_view::npos) out.positional.push_back(part);
      else out.named.emplace_back(part.substr(0, eq), part.substr(eq + 1));
    }
  return out;
}

double positiveLength(std::string_view spec, std::string_view text, std::string_view what) {
  const double v = parseNumber<double>(spec, text, what);
  if (!(v > 0) || !std::isfinite(v)) fail(spec, std::string(what) + " must be positive, found '" + std::string(text) + "'");
  return v;
}

// The primitives carry the shaded colour mode's default light (from the upper left, in
// front), so that a Composer file written from them keeps it.
Light defaultDirectionalLight() {
  Light l;
  l.type = LightType::Directional;
  l.direction = kDefaultLightDirection;
  return l;
}

Material diffuse(float r, float g, float b) {
  Material m;
  m.diffColor = glm::vec3(r, g, b);
  return m;
}

// name:A,B[,C],SLICESxSTACKS for the surfaces of revolution.
Scene quadric(std::string_view spec, std::string_view name, std::string_view rest, std::uint64_t maxTriangles) {
  const Parameters p = parameters(spec, rest);
  const std::size_t lengths = name == "ellipsoid" ? 3 : 2;
  const char* usage = name == "ellipsoid"  ? "ellipsoid:A,B,C,SLICESxSTACKS"
                      : name == "torus"    ? "torus:R,r,SLICESxSTACKS"
                      : name == "cylinder" ? "cylinder:R,H,SLICESxSTACKS"
                      : name == "cone"     ? "cone:R,H,SLICESxSTACKS"
                                           : "paraboloid:R,H,SLICESxSTACKS";
  if (p.positional.size() != lengths + 1 || !p.named.empty()) fail(spec, std::string("expected ") + usage);
  double len[3] = {1, 1, 1};
  for (std::size_t i = 0; i < lengths; ++i) len[i] = positiveLength(spec, p.positional[i], "a length");
  const std::pair<int, int> dims = parseDims(spec, p.positional[lengths]);
  const int slices = dims.first, stacks = dims.second;
  const int minStacks = name == "torus" ? 3 : name == "ellipsoid" ? 2 : 1;
  if (slices < 3 || stacks < minStacks || slices > 1000000 || stacks > 1000000)
    fail(spec, "expected 3 to 1000000 slices and " + std::to_string(minStacks) + " to 1000000 stacks");
  std::vector<ProfilePoint> profile;
  bool closed = false;
  if (name == "ellipsoid") profile = ellipsoidProfile(stacks);
  else if (name == "cylinder") profile = cylinderProfile(len[0], len[1], stacks);
  else if (name == "cone") profile = coneProfile(len[0], len[1], stacks);
  else if (name == "paraboloid") profile = paraboloidProfile(len[0], len[1], stacks);
  else {
    if (len[1] >= len[0]) fail(spec, "the tube radius r must be less than R");
    profile = torusProfile(len[0], len[1], stacks);
    closed = true;
  }
  checkBudget(spec, revolveTriangleCount(profile, slices, closed), maxTriangles);
  IndexedMesh mesh = revolve(profile, slices, closed);
  if (name == "ellipsoid")
    for (glm::vec3& v : mesh.vertices) v = glm::vec3(glm::dvec3(v) * glm::dvec3(len[0], len[1], len[2]));
  Scene scene;
  scene.lights.push_back(defaultDirectionalLight());
  scene.objects.push_back(meshObject(std::string(name), mesh, diffuse(0.75f, 0.6f, 0.45f)));
  return scene;
}

// teapot:N | teapot:flat=T, bezier:N:FILE | bezier:flat=T:FILE.
Scene patches(std::string_view spec, std::string_view name, std::string_view rest, std::uint64_t maxTriangles) {
  std::string_view how = rest, file;
  if (name == "bezier") {
    const auto colon = rest.find(':');
    if (colon == std::string_view::npos) fail(spec, "expected bezier:SEGMENTS:FILE or bezier:flat=T:FILE");
    how = rest.substr(0, colon);
    file = rest.substr(colon + 1);
  }
  PatchTessellation tess;
  if (how.starts_with("flat=")) {
    tess.flatness = positiveLength(spec, how.substr(5), "a flatness tolerance");
  } else {
    tess.segments = parseNumber<int>(spec, how, "segments per patch side or flat=T");
    if (tess.segments < 1 || tess.segments > 4096) fail(spec, "expected 1 to 4096 segments per patch side");
  }
  BezierPatches set;
  if (name == "teapot") {
    set = teapotPatches();
  } else {
    SceneFile f{std::string(file), kDefaultMaxFileBytes};
    set = parseBezierPatches(f.readAll(), std::string(file));
  }
  if (name == "teapot") {
    // Newell's teapot is 6.5 wide and stands on z = 0; like the other primitives it is
    // centred on the origin and fits [-1, 1]^3: its control points' box, centred and scaled
    // in double before the patches are evaluated (the surface lies inside their hull).
    glm::dvec3 lo(1e300), hi(-1e300);
    for (const glm::dvec3& q : set.points) lo = glm::min(lo, q), hi = glm::max(hi, q);
    const glm::dvec3 centre = (lo + hi) / 2.0;
    const glm::dvec3 half = (hi - lo) / 2.0;
    const double scale = 1.0 / std::max({half.x, half.y, half.z});
    for (glm::dvec3& q : set.points) q = (q - centre) * scale;
  }
  const auto resolutions = patchResolutions(set, tess);
  checkBudget(spec, patchTriangleCount(resolutions), maxTriangles);
  Scene scene;
  scene.lights.push_back(defaultDirectionalLight());
  scene.objects.push_back(meshObject(std::string(name), tessellatePatches(set, resolutions), diffuse(0.8f, 0.78f, 0.72f)));
  return scene;
}

// terrain:seed=S,depth=D,roughness=R,height=H and mountain:... (every key optional).
Scene fractal(std::string_view spec, std::string_view name, std::string_view rest, std::uint64_t maxTriangles) {
  const Parameters p = parameters(spec, rest);
  if (!p.positional.empty())
    fail(spec, "unexpected '" + std::string(p.positional[0]) + "' (seed=, depth=, roughness=, height=)");
  FractalOptions o;
  o.depth = name == "terrain" ? 7 : 6;
  for (const auto& [key, value] : p.named) {
    if (key == "seed") o.seed = parseNumber<std::uint64_t>(spec, value, "a seed");
    else if (key == "depth") o.depth = parseNumber<int>(spec, value, "a depth");
    else if (key == "roughness") o.roughness = parseNumber<double>(spec, value, "a roughness");
    else if (key == "height") o.height = parseNumber<double>(spec, value, "a height");
    else fail(spec, "unknown parameter '" + std::string(key) + "' (seed=, depth=, roughness=, height=)");
  }
  if (o.depth < 0 || o.depth > 14) fail(spec, "expected a depth of 0 to 14");
  if (!(o.roughness >= 0 && o.roughness <= 1)) fail(spec, "expected a roughness in [0, 1]");
  if (!(std::abs(o.height) <= 100)) fail(spec, "expected a height in [-100, 100]");
  if (name == "terrain" && o.depth < 1) fail(spec, "expected a terrain depth of at least 1");
  checkBudget(spec, name == "terrain" ? terrainTriangleCount(o.depth) : mountainTriangleCount(o.depth), maxTriangles);
  const IndexedMesh mesh = name == "terrain" ? diamondSquareTerrain(o) : fractalMountain(o);
  Scene scene;
  scene.lights.push_back(defaultDirectionalLight());
  scene.objects.push_back(meshObject(std::string(name), mesh, diffuse(0.55f, 0.62f, 0.4f)));
  return scene;
}

// arm:turn=T,shoulder=S,elbow=E,wrist=W,slices=N: a base, a turntable, two arm segments and
// a gripper, each joint a node rotated by its angle (degrees) about its axis, so that
// editing one joint moves everything below it.
SceneGraph robotArm(std::string_view spec, std::string_view rest, std::uint64_t maxTriangles) {
  const Parameters p = parameters(spec, rest);
  if (!p.positional.empty())
    fail(spec, "unexpected '" + std::string(p.positional[0]) + "' (turn=, shoulder=, elbow=, wrist=, slices=)");
  double turn = 30, shoulder = 35, elbow = 70, wrist = 0;
  int slices = 24;
  for (const auto& [key, value] : p.named) {
    if (key == "turn") turn = parseNumber<double>(spec, value, "an angle in degrees");
    else if (key == "shoulder") shoulder = parseNumber<double>(spec, value, "an angle in degrees");
    else if (key == "elbow") elbow = parseNumber<double>(spec, value, "an angle in degrees");
    else if (key == "wrist") wrist = parseNumber<double>(spec, value, "an angle in degrees");
    else if (key == "slices") slices = parseNumber<int>(spec, value, "a slice count");
    else fail(spec, "unknown parameter '" + std::string(key) + "' (turn=, shoulder=, elbow=, wrist=, slices=)");
  }
  for (double a : {turn, shoulder, elbow, wrist})
    if (!std::isfinite(a) || std::abs(a) > 3600) fail(spec, "expected angles within +-3600 degrees");
  if (slices < 3 || slices > 4096) fail(spec, "expected 3 to 4096 slices");
  // Parts, in the node's frame: a cylinder or cone standing on z = 0, or an ellipsoid.
  auto standing = [&](std::vector<ProfilePoint> profile, double h) {
    IndexedMesh m = revolve(profile, slices);
    for (glm::vec3& v : m.vertices) v.z += float(h / 2);
    return m;
  };
  auto ball = [&](double r) {
    IndexedMesh m = revolve(ellipsoidProfile(std::max(2, slices / 2)), slices);
    for (glm::vec3& v : m.vertices) v *= float(r);
    return m;
  };
  const int stacks = 1;
  std::uint64_t triangles = 0;
  auto count = [&](const IndexedMesh& m) -> const IndexedMesh& {  // the part, counted for the budget
    triangles += m.triangleCount();
    return m;
  };
  SceneGraph g;
  auto add = [&](std::string name, int parent, glm::dvec3 t, glm::dvec3 axis, double degrees) {
    SceneNode n;
    n.name = std::move(name);
    n.parent = parent;
    n.transform.translation = t;
    n.transform.rotation = glm::angleAxis(glm::radians(degrees), axis);
    g.nodes.push_back(std::move(n));
    return int(g.nodes.size()) - 1;
  };
  const glm::dvec3 z(0, 0, 1), y(0, 1, 0);
  const int root = add("arm", -1, {0, 0, 0}, z, 0);
  const int base = add("base", root, {0, 0, -1}, z, 0);
  g.nodes[std::size_t(base)].geometry.push_back(
      meshObject("base", count(standing(cylinderProfile(0.55, 0.2, stacks), 0.2)), diffuse(0.35f, 0.35f, 0.4f)));
  const int table = add("turntable", base, {0, 0, 0.2}, z, turn);
  g.nodes[std::size_t(table)].geometry.push_back(
      meshObject("turntable", count(standing(cylinderProfile(0.3, 0.12, stacks), 0.12)), diffuse(0.8f, 0.5f, 0.1f)));
  const int shoulderNode = add("shoulder", table, {0, 0, 0.25}, y, shoulder);
  g.nodes[std::size_t(shoulderNode)].geometry.push_back(
      meshObject("shoulder joint", count(ball(0.16)), diffuse(0.8f, 0.5f, 0.1f)));
  g.nodes[std::size_t(shoulderNode)].geometry.push_back(
      meshObject("upper arm", count(standing(cylinderProfile(0.09, 0.8, stacks), 0.8)), diffuse(0.75f, 0.75f, 0.7f)));
  const int elbowNode = add("elbow", shoulderNode, {0, 0, 0.8}, y, elbow);
  g.nodes[std::size_t(elbowNode)].geometry.push_back(
      meshObject("elbow joint", count(ball(0.12)), diffuse(0.8f, 0.5f, 0.1f)));
  g.nodes[std::size_t(elbowNode)].geometry.push_back(
      meshObject("forearm", count(standing(cylinderProfile(0.07, 0.6, stacks), 0.6)), diffuse(0.75f, 0.75f, 0.7f)));
  const int wristNode = add("wrist", elbowNode, {0, 0, 0.6}, z, wrist);
  g.nodes[std::size_t(wristNode)].geometry.push_back(
      meshObject("wrist joint", count(ball(0.09)), diffuse(0.8f, 0.5f, 0.1f)));
  for (const auto& [name, x] : {std::pair<const char*, double>{"finger left", 0.06}, {"finger right", -0.06}}) {
    const int finger = add(name, wristNode, {x, 0, 0.05}, z, 0);
    g.nodes[std::size_t(finger)].geometry.push_back(
        meshObject(name, count(standing(coneProfile(0.035, 0.25, stacks), 0.25)), diffuse(0.3f, 0.6f, 0.85f)));
  }
  checkBudget(spec, triangles, maxTriangles);
  g.lights.push_back(defaultDirectionalLight());
  return g;
}

constexpr std::string_view kPrimitiveNames[] = {"ellipsoid", "cylinder", "cone",     "paraboloid", "torus", "teapot",
                                                "bezier",    "terrain",  "mountain", "arm"};

}  // namespace

namespace {

std::vector<std::pair<std::string, SceneGenerator>>& registeredGenerators() {
  static std::vector<std::pair<std::string, SceneGenerator>> generators;
  return generators;
}

const SceneGenerator* registeredGenerator(std::string_view spec) {
  for (const auto& [prefix, generator] : registeredGenerators())
    if (spec.starts_with(prefix)) return &generator;
  return nullptr;
}

}  // namespace

void registerSceneGenerator(const std::string& prefix, SceneGenerator generator) {
  for (auto& entry : registeredGenerators())
    if (entry.first == prefix) {
      entry.second = std::move(generator);
      return;
    }
  registeredGenerators().emplace_back(prefix, std::move(generator));
}

bool isGeneratorSpec(std::string_view spec) {
  if (spec.starts_with("random:") || spec.starts_with("sphere:") || spec.starts_with("grid:")) return true;
  for (std::string_view name : kPrimitiveNames)
    if (spec.size() > name.size() && spec.starts_with(name) && spec[name.size()] == ':') return true;
  return registeredGenerator(spec) != nullptr;
}

Scene generateScene(std::string_view spec, std::uint64_t maxTriangles) {
  if (const SceneGenerator* registered = registeredGenerator(spec)) return (*registered)(spec, maxTriangles);
  const std::size_t colon = spec.find(':');
  if (colon != std::string_view::npos) {
    const std::string_view name = spec.substr(0, colon), rest = spec.substr(colon + 1);
    try {
      if (name == "ellipsoid" || name == "cylinder" || name == "cone" || name == "paraboloid" || name == "torus")
        return quadric(spec, name, rest, maxTriangles);
      if (name == "teapot" || name == "bezier") return patches(spec, name, rest, maxTriangles);
      if (name == "terrain" || name == "mountain") return fractal(spec, name, rest, maxTriangles);
      if (name == "arm") return flatten(robotArm(spec, rest, maxTriangles)).scene;
    } catch (const SceneError& e) {  // a patch file's own error, already naming its place
      throw GeneratorError(e.what());
    }
  }
  const std::vector<std::string_view> parts = split(spec, ':');
  if (parts.size() < 2) fail(spec, "expected NAME:PARAMETERS");
  Scene scene;
  std::vector<glm::vec3> tris;
  if (parts[0] == "random") {
    const long long n = parseNumber<long long>(spec, parts[1], "a triangle count");
    if (n < 0) fail(spec, "the triangle count must not be negative");
    checkBudget(spec, std::uint64_t(n), maxTriangles);
    std::uint64_t seed = 1;
    float size = 0.1f;
    for (std::size_t i = 2; i < parts.size(); ++i) {
      if (parts[i].starts_with("seed="))
        seed = parseNumber<std::uint64_t>(spec, parts[i].substr(5), "a seed");
      else if (parts[i].starts_with("size="))
        size = parseNumber<float>(spec, parts[i].substr(5), "a size");
      else
        fail(spec, "unknown parameter '" + std::string(parts[i]) + "' (seed=, size=)");
    }
    if (!(size > 0) || !std::isfinite(size)) fail(spec, "size must be positive");
    SplitMix64 rng{seed};
    tris.reserve(static_cast<std::size_t>(3 * n));
    // One draw per statement: the order of a call's arguments is unspecified, and compilers
    // differ (gcc takes them right to left, clang left to right), so each spec would give
    // another scene per compiler. The order here is gcc's, which made every published result.
    auto draw = [&] {
      const float z = rng.symmetric();
      const float y = rng.symmetric();
      const float x = rng.symmetric();
      return glm::vec3(x, y, z);
    };
    for (long long t = 0; t < n; ++t) {
      const glm::vec3 c = draw();
      for (int v = 0; v < 3; ++v) tris.push_back(c + size * draw());
    }
    scene.objects.push_back(makeObject("random", trianglesToPolySet(tris)));
  } else if (parts[0] == "sphere") {
    if (parts.size() != 2) fail(spec, "expected sphere:SLICESxSTACKS");
    const auto [slices, stacks] = parseDims(spec, parts[1]);
    if (slices < 3 || stacks < 2) fail(spec, "expected at least 3 slices and 2 stacks");
    checkBudget(spec, sphereTriangleCount(slices, stacks), maxTriangles);
    tris = tessellateSphere(Sphere{}, slices, stacks);
    scene.objects.push_back(makeObject("sphere", trianglesToPolySet(tris)));
  } else if (parts[0] == "grid") {
    if (parts.size() != 2) fail(spec, "expected grid:NxM");
    // Plain ints, not structured bindings: C++20 lets a lambda capture those, clang 14 does not.
    const std::pair<int, int> dims = parseDims(spec, parts[1]);
    const int nx = dims.first, ny = dims.second;
    if (nx < 1 || ny < 1) fail(spec, "expected at least 1x1");
    checkBudget(spec, 2 * std::uint64_t(nx) * std::uint64_t(ny), maxTriangles);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        auto p = [&](int a, int b) {
          return glm::vec3(-1.0f + 2.0f * float(a) / float(nx), -1.0f + 2.0f * float(b) / float(ny), 0.0f);
        };
        const glm::vec3 a = p(i, j), b = p(i + 1, j), c = p(i + 1, j + 1), d = p(i, j + 1);
        tris.insert(tris.end(), {a, b, c, a, c, d});
      }
    scene.objects.push_back(makeObject("grid", trianglesToPolySet(tris)));
  } else {
    fail(spec, "unknown generator '" + std::string(parts[0]) +
                   "' (random, sphere, grid, ellipsoid, cylinder, cone, paraboloid, torus, teapot, bezier, terrain, "
                   "mountain, arm)");
  }
  return scene;
}

SceneGraph generateGraph(std::string_view spec, std::uint64_t maxTriangles) {
  if (spec.starts_with("arm:")) return robotArm(spec, spec.substr(4), maxTriangles);
  return graphFromScene(generateScene(spec, maxTriangles));
}

}  // namespace zbuf
