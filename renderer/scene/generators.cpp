// Stage: scene. See generators.h.
#include "renderer/scene/generators.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "renderer/scene/limits.h"
#include "renderer/scene/triangulate.h"

namespace zbuf {
namespace {

// SplitMix64 (Steele, Lea and Flood 2014): tiny, well mixed, and fully specified, where
// the standard library's distributions are not.
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [-1, 1): 24 random bits, exact in float.
  float symmetric() { return static_cast<float>(next() >> 40) * (2.0f / 16777216.0f) - 1.0f; }
};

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
  return spec.starts_with("random:") || spec.starts_with("sphere:") || spec.starts_with("grid:") ||
         registeredGenerator(spec);
}

Scene generateScene(std::string_view spec, std::uint64_t maxTriangles) {
  if (const SceneGenerator* registered = registeredGenerator(spec)) return (*registered)(spec, maxTriangles);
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
    fail(spec, "unknown generator '" + std::string(parts[0]) + "' (random, sphere, grid)");
  }
  return scene;
}

}  // namespace zbuf
