// Unit tests of the triangle colours (contract section 5).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "renderer/scene/generators.h"
#include "renderer/scene/triangle_colors.h"
#include "renderer/scene/triangulate.h"

using namespace zbuf;

TEST_CASE("mix24 is a bijection on 24 bits, so every triangle's colour is unique and never black", "[scene][colors]") {
  std::vector<bool> seen(1u << 24, false);
  for (std::uint32_t i = 0; i < (1u << 24); ++i) {
    const std::uint32_t c = mix24(i);
    REQUIRE(c < (1u << 24));
    REQUIRE_FALSE(seen[c]);
    seen[c] = true;
  }
  CHECK(mix24(0) == 0);  // so index + 1 >= 1 never maps to black
}

TEST_CASE("mix24 follows the contract's four steps", "[scene][colors]") {
  std::uint32_t x = 1;
  x = (x * 0x9E3779u) & 0xFFFFFF;
  x ^= x >> 12;
  x = (x * 0x5BD1E9u) & 0xFFFFFF;
  x ^= x >> 11;
  CHECK(mix24(1) == x);
  CHECK(triangleColor(ColorMode::Random, 0, 0) == x);
}

TEST_CASE("a pixel's colour names its triangle in random and id modes", "[scene][colors]") {
  for (std::uint32_t i : {0u, 1u, 2u, 99u, 123456u, 16777214u}) {
    CAPTURE(i);
    CHECK(triangleOfColor(ColorMode::Random, triangleColor(ColorMode::Random, i, 0)) == i);
    CHECK(triangleOfColor(ColorMode::Id, triangleColor(ColorMode::Id, i, 0)) == i);
  }
  CHECK(triangleColor(ColorMode::Id, 0, 0) == 1);
  CHECK(triangleColor(ColorMode::Id, 0x1234, 0) == 0x1235);
  CHECK_FALSE(triangleOfColor(ColorMode::Random, 0).has_value());
}

TEST_CASE("material colours stay within 8 of the diffuse colour, clamped", "[scene][colors]") {
  for (std::uint32_t i = 0; i < 1000; ++i) {
    const std::uint32_t c = triangleColor(ColorMode::Material, i, 0x806040);
    CHECK(std::abs(int(c >> 16) - 0x80) <= 8);
    CHECK(std::abs(int((c >> 8) & 0xFF) - 0x60) <= 8);
    CHECK(std::abs(int(c & 0xFF) - 0x40) <= 8);
    const std::uint32_t white = triangleColor(ColorMode::Material, i, 0xFFFFFF);
    CHECK((white >> 16) <= 255);
  }
  CHECK(parseColorMode("material") == ColorMode::Material);
  CHECK_FALSE(parseColorMode("blue").has_value());
}

TEST_CASE("per-vertex materials and normals reach the soup, and smooth colours use them", "[scene][colors][smooth]") {
  Scene scene;
  Object mesh;
  mesh.materials = {Material{}, Material{}};
  mesh.materials[0].diffColor = {1, 0, 0};
  mesh.materials[1].diffColor = {0, 0, 1};
  PolySet ps;
  ps.materialBinding = MaterialBinding::PerVertex;
  ps.normType = NormalType::PerVertex;
  ps.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  ps.normals = {{0, 0, 1}, {0, 0, 2}, {1, 0, 1}, {0, 0, 0}};  // unnormalized, and one zero
  ps.materialIndices = {0, 1, 1, 0};
  ps.polygonStart = {0, 4};
  mesh.shape = ps;
  Object ball;
  Sphere sphere;
  sphere.origin = {5, 0, 0};
  sphere.radius = 2;
  ball.shape = sphere;
  scene.objects = {mesh, ball};
  TessellationOptions options;
  options.sphereSlices = 8, options.sphereStacks = 4;
  const TriangleSoup soup = triangulate(scene, options);
  REQUIRE(soup.size() == 2 + 8 * 2 * 3);
  REQUIRE(soup.vertexRgb.size() == 3 * soup.size());
  REQUIRE(soup.vertexNormals.size() == 3 * soup.size());
  // The quad's two triangles: each vertex its own material and normal, wherever the fan put it.
  std::size_t red = 0;
  for (std::size_t v = 0; v < 6; ++v) {
    const glm::vec3 p = soup.positions[v];
    CAPTURE(v, p.x, p.y);
    const bool first = p == glm::vec3(0, 0, 0) || p == glm::vec3(0, 1, 0);  // material 0
    CHECK(soup.vertexRgb[v] == (first ? 0xFF0000u : 0x0000FFu));
    red += first;
    if (p == glm::vec3(1, 1, 0)) CHECK(std::abs(soup.vertexNormals[v].x - std::sqrt(0.5f)) < 1e-6f);
    if (p == glm::vec3(1, 0, 0) || p == glm::vec3(0, 1, 0))  // a long normal, and the zero one: the face's
      CHECK(soup.vertexNormals[v] == glm::vec3(0, 0, 1));
  }
  CHECK(red == 3);
  // The sphere's normals point away from its centre.
  for (std::size_t v = 6; v < soup.positions.size(); ++v) {
    const glm::vec3 radial = glm::normalize(soup.positions[v] - sphere.origin);
    CHECK(glm::dot(radial, soup.vertexNormals[v]) > 0.9999f);
    CHECK(soup.vertexRgb[v] == soup.materialRgb[v / 3]);  // one material: the triangle's
  }
  const std::vector<std::uint32_t> material = vertexColors(soup, ColorMode::Material);
  for (std::size_t v = 0; v < 6; ++v) CHECK(material[v] == soup.vertexRgb[v]);
  const std::vector<std::uint32_t> ids = vertexColors(soup, ColorMode::Id);
  CHECK(ids[3] == ids[4]);
  CHECK(ids[4] == ids[5]);
  CHECK(ids[3] == triangleColor(ColorMode::Id, soup.index[1], 0));
  // Lit per vertex: a normal facing the light is brighter than one across it.
  const std::vector<std::uint32_t> lit = vertexColors(soup, ColorMode::Shaded, glm::vec3(0, 0, -1));
  for (std::size_t v = 0; v < 6; ++v) {
    const std::uint32_t full = soup.vertexRgb[v];
    if (soup.positions[v] == glm::vec3(1, 1, 0)) CHECK(lit[v] != full);
    else CHECK(lit[v] == full);
  }
  CHECK(renderColors(soup, ColorMode::Shaded, Shading::Flat).size() == soup.size());
  CHECK(renderColors(soup, ColorMode::Shaded, Shading::Smooth).size() == 3 * soup.size());
}

TEST_CASE("a mesh without normals is lit smooth with normals welded across its faces, creases kept", "[scene][colors][smooth]") {
  // A tessellated sphere and a cube: the sphere's vertex colours vary within a triangle, the
  // cube's faces stay flat (their 90-degree edges are creases).
  const TriangleSoup sphere = triangulate(generateScene("sphere:24x12"));
  const std::vector<std::uint32_t> s = vertexColors(sphere, ColorMode::Shaded);
  std::size_t varying = 0;
  for (std::size_t t = 0; t < sphere.size(); ++t) varying += s[3 * t] != s[3 * t + 1] || s[3 * t] != s[3 * t + 2];
  CHECK(varying > sphere.size() / 2);
  Scene cube;
  Object box;
  PolySet ps;
  const glm::vec3 p[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  for (const auto& f : faces) {
    for (int k : f) ps.positions.push_back(p[k]);
    ps.polygonStart.push_back(std::uint32_t(ps.positions.size()));
  }
  box.shape = ps;
  cube.objects = {box};
  const TriangleSoup soup = triangulate(cube);
  REQUIRE(soup.size() == 12);
  const std::vector<std::uint32_t> c = vertexColors(soup, ColorMode::Shaded);
  const std::vector<std::uint32_t> flat = triangleColors(soup, ColorMode::Shaded);
  for (std::size_t v = 0; v < c.size(); ++v) CHECK(c[v] == flat[v / 3]);
}
