// Unit tests of the procedural primitives (quadrics, Bezier patches, fractals), their
// generator specs and the shaded colour mode.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "renderer/scene/bezier_patches.h"
#include "renderer/scene/fractals.h"
#include "renderer/scene/generators.h"
#include "renderer/scene/indexed_mesh.h"
#include "renderer/scene/load_scene.h"
#include "renderer/scene/quadrics.h"
#include "renderer/scene/triangle_colors.h"
#include "renderer/scene/triangulate.h"

using namespace zbuf;

namespace {

// Signed volume by the divergence theorem: positive when the front faces point outward.
double signedVolume(const IndexedMesh& m) {
  double v = 0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::dvec3 a(m.vertices[m.indices[t]]), b(m.vertices[m.indices[t + 1]]), c(m.vertices[m.indices[t + 2]]);
    v += glm::dot(a, glm::cross(b, c)) / 6;
  }
  return v;
}

std::size_t degenerateTriangles(const IndexedMesh& m) {
  std::size_t n = 0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3)
    n += isDegenerate3d(m.vertices[m.indices[t]], m.vertices[m.indices[t + 1]], m.vertices[m.indices[t + 2]]);
  return n;
}

}  // namespace

TEST_CASE("The edge check finds boundary, misoriented and over-shared edges", "[scene][primitives]") {
  IndexedMesh m;
  for (int i = 0; i < 4; ++i) m.addVertex(glm::vec3(float(i & 1), float(i >> 1), 0));
  m.addTriangle(0, 1, 3);
  m.addTriangle(0, 3, 2);  // shares 0-3 the other way round: fine
  EdgeReport r = checkEdges(m);
  CHECK(r.edges == 5);
  CHECK(r.boundary == 4);
  CHECK(r.misoriented == 0);
  m.addTriangle(0, 3, 1);  // runs 0-3 as the first one does, and 1-0 the third time
  r = checkEdges(m);
  CHECK(r.overShared == 1);
  IndexedMesh flipped;
  flipped.vertices = m.vertices;
  flipped.addTriangle(0, 1, 3);
  flipped.addTriangle(0, 2, 3);
  CHECK(checkEdges(flipped).misoriented == 1);
}

TEST_CASE("Every quadric is closed, consistently wound outward and free of degenerate triangles",
          "[scene][primitives][quadrics]") {
  struct Case {
    const char* name;
    std::vector<ProfilePoint> profile;
    bool closed;
    double volume;  // of the smooth solid
  };
  const double pi = std::numbers::pi;
  const Case cases[] = {
      {"sphere", ellipsoidProfile(24), false, 4 * pi / 3},
      {"cylinder", cylinderProfile(0.5, 2, 3), false, pi * 0.25 * 2},
      {"cone", coneProfile(1, 1.5, 4), false, pi * 1.5 / 3},
      {"paraboloid", paraboloidProfile(1, 1, 16), false, pi / 2},
      {"torus", torusProfile(1, 0.25, 24), true, 2 * pi * pi * 1 * 0.0625},
  };
  for (const Case& c : cases) {
    for (int slices : {3, 7, 48}) {
      INFO(c.name << " with " << slices << " slices");
      const IndexedMesh mesh = revolve(c.profile, slices, c.closed);
      CHECK(mesh.triangleCount() == revolveTriangleCount(c.profile, slices, c.closed));
      const EdgeReport r = checkEdges(mesh);
      CHECK(r.boundary == 0);
      CHECK(r.misoriented == 0);
      CHECK(r.overShared == 0);
      CHECK(degenerateTriangles(mesh) == 0);
      CHECK(signedVolume(mesh) > 0);
      if (slices == 48) CHECK(signedVolume(mesh) == Approx(c.volume).epsilon(0.02));
    }
  }
}

TEST_CASE("The quadric generators take their documented specs and scale an ellipsoid along its axes",
          "[scene][primitives][generators]") {
  CHECK(isGeneratorSpec("torus:1,0.3,64x32"));
  CHECK(isGeneratorSpec("teapot:8"));
  CHECK(isGeneratorSpec("terrain:seed=3,depth=9,roughness=0.6"));
  CHECK_FALSE(isGeneratorSpec("teapots:8"));
  CHECK_FALSE(isGeneratorSpec("torus"));
  const TriangleSoup torus = triangulate(generateScene("torus:1,0.3,64x32"));
  CHECK(torus.size() == 2 * 64 * 32);
  CHECK(torus.bounds.hi.x == Approx(1.3));
  const TriangleSoup e = triangulate(generateScene("ellipsoid:2,1,0.5,32x16"));
  CHECK(e.bounds.hi.x == Approx(2));
  CHECK(e.bounds.hi.y == Approx(1).epsilon(0.01));
  CHECK(e.bounds.hi.z == Approx(0.5));
  CHECK(triangulate(generateScene("cone:1,2,16x3")).size() == 16 * 6);  // apex fan, 2 bands, base fan
  CHECK(triangulate(generateScene("cylinder:1,2,16x1")).size() == 16 * 4);
  // Every primitive carries the light its shaded colours use by default.
  const Scene s = generateScene("paraboloid:1,1,16x4");
  REQUIRE(s.lights.size() == 1);
  CHECK(s.lights[0].type == LightType::Directional);
}

TEST_CASE("A malformed primitive spec is one line naming what is wrong", "[scene][primitives][generators][errors]") {
  CHECK_THROWS_WITH(generateScene("torus:1,2,8x8"), Catch::Contains("tube radius r must be less than R"));
  CHECK_THROWS_WITH(generateScene("torus:1,0.2"), Catch::Contains("expected torus:R,r,SLICESxSTACKS"));
  CHECK_THROWS_WITH(generateScene("cone:-1,2,8x2"), Catch::Contains("must be positive"));
  CHECK_THROWS_WITH(generateScene("cylinder:1,2,2x2"), Catch::Contains("3 to 1000000 slices"));
  CHECK_THROWS_WITH(generateScene("ellipsoid:1,1,1,8xq"), Catch::Contains("expected a whole number, found 'q'"));
  CHECK_THROWS_WITH(generateScene("teapot:0"), Catch::Contains("1 to 4096 segments"));
  CHECK_THROWS_WITH(generateScene("teapot:flat=-1"), Catch::Contains("must be positive"));
  CHECK_THROWS_WITH(generateScene("terrain:depth=15"), Catch::Contains("depth of 0 to 14"));
  CHECK_THROWS_WITH(generateScene("terrain:roughness=2"), Catch::Contains("roughness in [0, 1]"));
  CHECK_THROWS_WITH(generateScene("terrain:sed=3"), Catch::Contains("unknown parameter 'sed'"));
  CHECK_THROWS_WITH(generateScene("mountain:7"), Catch::Contains("unexpected '7'"));
  CHECK_THROWS_WITH(generateScene("bezier:8"), Catch::Contains("bezier:SEGMENTS:FILE"));
  CHECK_THROWS_WITH(generateScene("bezier:8:/no/such.bpt"), Catch::Contains("/no/such.bpt"));
  // The budget is checked before anything is built.
  CHECK_THROWS_WITH(generateScene("terrain:depth=12", 1000000), Catch::Contains("makes 33554432 triangles"));
  CHECK_THROWS_WITH(generateScene("torus:1,0.5,100000x100000"), Catch::Contains("more than the budget"));
  CHECK_THROWS_WITH(generateScene("teapot:1024", 1000000), Catch::Contains("makes 67108864 triangles"));
}

TEST_CASE("The bundled teapot parses as 32 patches over 306 control points", "[scene][primitives][patches]") {
  const BezierPatches t = teapotPatches();
  CHECK(t.patches.size() == 32);
  CHECK(t.points.size() == 306);
  CHECK(t.points[0] == glm::dvec3(1.4, 0.0, 2.4));
  CHECK(t.patches[31][15] == 270);  // one-based 271 in the file
}

TEST_CASE("The teapot's patches weld into one consistently wound surface, fixed or adaptive, without cracks",
          "[scene][primitives][patches]") {
  const BezierPatches t = teapotPatches();
  // Its only open edges are the ones the teapot really has: where the lid's rim meets the
  // body's (not joined in Newell's data), where the handle and spout meet the body, and
  // the spout's mouth. Those edges are the same curves at any resolution, so their count
  // grows with the segments on them, and a crack between two patches would add more.
  const auto fixed8 = patchResolutions(t, {8, 0});
  const IndexedMesh m8 = tessellatePatches(t, fixed8);
  const EdgeReport r8 = checkEdges(m8);
  CHECK(m8.triangleCount() == 4032);  // 32 x 128, less the 64 at the lid's and bottom's poles
  CHECK(r8.misoriented == 0);
  CHECK(r8.overShared == 0);
  const IndexedMesh m16 = tessellatePatches(t, patchResolutions(t, {16, 0}));
  const EdgeReport r16 = checkEdges(m16);
  CHECK(r16.misoriented == 0);
  CHECK(r16.boundary == 2 * r8.boundary);
  CHECK(degenerateTriangles(m8) == 0);

  // Adaptive: patches differ in resolution, and shared edges agree.
  const auto adaptive = patchResolutions(t, {8, 0.002});
  bool differ = false;
  for (const auto& r : adaptive) differ = differ || r != adaptive[0];
  CHECK(differ);
  const IndexedMesh ma = tessellatePatches(t, adaptive);
  const EdgeReport ra = checkEdges(ma);
  CHECK(ra.misoriented == 0);
  CHECK(ra.overShared == 0);
  // No cracks: the open edges are exactly the segments of the patch boundaries that no
  // other patch shares (the same four control points, by position: the bottom's patches
  // repeat the body's points under other indices), at each one's resolution.
  auto openSegments = [&](const std::vector<std::array<int, 2>>& res) {
    using Curve = std::array<std::array<double, 3>, 4>;
    std::map<Curve, std::pair<int, int>> curves;  // uses, segments
    for (std::size_t p = 0; p < t.patches.size(); ++p) {
      const auto& k = t.patches[p];
      const std::array<std::array<std::uint32_t, 4>, 4> b{{{k[0], k[4], k[8], k[12]},
                                                           {k[3], k[7], k[11], k[15]},
                                                           {k[0], k[1], k[2], k[3]},
                                                           {k[12], k[13], k[14], k[15]}}};
      for (int e = 0; e < 4; ++e) {
        Curve c, r;
        for (int i = 0; i < 4; ++i) {
          const glm::dvec3 q = t.points[b[std::size_t(e)][std::size_t(i)]];
          c[std::size_t(i)] = {q.x, q.y, q.z};
          r[std::size_t(3 - i)] = c[std::size_t(i)];
        }
        if (r < c) c = r;
        if (c[0] == c[1] && c[1] == c[2] && c[2] == c[3]) continue;  // collapsed to a point
        auto& [uses, segments] = curves[c];
        ++uses;
        segments = res[p][e < 2 ? 0 : 1];
      }
    }
    std::uint64_t open = 0;
    for (const auto& [key, c] : curves)
      if (c.first == 1) open += std::uint64_t(c.second);
    return open;
  };
  CHECK(r8.boundary == openSegments(fixed8));
  CHECK(ra.boundary == openSegments(adaptive));
  // A finer tolerance never makes fewer segments.
  const auto finer = patchResolutions(t, {8, 0.0005});
  for (std::size_t p = 0; p < finer.size(); ++p) {
    CHECK(finer[p][0] >= adaptive[p][0]);
    CHECK(finer[p][1] >= adaptive[p][1]);
  }
}

TEST_CASE("A flat patch needs one segment and a curved one more, by the flatness bound", "[scene][primitives][patches]") {
  BezierPatches flat;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) flat.points.emplace_back(r, c, 0);
  std::array<std::uint32_t, 16> idx;
  for (std::uint32_t k = 0; k < 16; ++k) idx[k] = k;
  flat.patches.push_back(idx);
  CHECK(patchResolutions(flat, {8, 0.01})[0] == std::array<int, 2>{1, 1});
  BezierPatches bent = flat;
  for (int c = 0; c < 4; ++c) bent.points[std::size_t(4 + c)].z = 1;  // row 1 lifted: curved along u only
  const auto r = patchResolutions(bent, {8, 0.01})[0];
  // Along u the lifted row gives second differences 0 - 2 + 0 and 1 - 0 + 0: the largest is 2.
  CHECK(r[0] == int(std::ceil(std::sqrt(0.75 * 2.0 / 0.01))));
  CHECK(r[1] == 1);
}

TEST_CASE("A patch file's errors name the file, line and column", "[scene][primitives][patches][errors]") {
  CHECK_THROWS_WITH(parseBezierPatches("", "p.bpt"), "p.bpt:1:1: expected the number of patches, found the end of the file");
  CHECK_THROWS_WITH(parseBezierPatches("1\n1 2 3\n", "p.bpt"),
                    "p.bpt:3:1: expected control point index 4 of 16 of patch 1, found the end of the file");
  const std::string indices = "1\n1,2,3,4, 5,6,7,8, 9,10,11,12, 13,14,15,16\n";
  CHECK_THROWS_WITH(parseBezierPatches(indices + "16\n0 0 nan\n", "p.bpt"),
                    Catch::StartsWith("p.bpt:4:5: expected a finite coordinate, found 'nan'"));
  CHECK_THROWS_WITH(parseBezierPatches(indices + "2\n0 0 0\n1 1 q\n", "p.bpt"),
                    "p.bpt:5:5: expected z of control point 2, found 'q'");
  CHECK_THROWS_WITH(parseBezierPatches(indices + "15\n" + std::string(15 * 6, ' ') + "\n", "p.bpt"),
                    Catch::StartsWith("p.bpt:"));
  std::string fifteen;
  for (int i = 0; i < 15; ++i) fifteen += "0 0 0\n";
  CHECK_THROWS_WITH(parseBezierPatches(indices + "15\n" + fifteen, "p.bpt"),
                    "p.bpt:2:40: control point index 16 is not in 1 .. 15");
  CHECK_THROWS_WITH(parseBezierPatches(indices + "15\n" + fifteen + "7\n", "p.bpt"),
                    "p.bpt:19:1: expected the end of the file after 15 control points, found '7'");
  CHECK_THROWS_WITH(parseBezierPatches("0\n", "p.bpt"), "p.bpt:1:1: expected 1 to 1000000 patches, found 0");
  // Comments and either separator are fine.
  CHECK(parseBezierPatches("# a patch\n" + indices + "16 # points\n" + fifteen + "1,1,1\n", "p.bpt").points.size() == 16);
}

TEST_CASE("A diamond-square terrain is a heightfield facing up, the same for a seed on every run",
          "[scene][primitives][fractals]") {
  FractalOptions o;
  o.seed = 3;
  o.depth = 5;
  o.roughness = 0.6;
  const IndexedMesh a = diamondSquareTerrain(o);
  CHECK(a.triangleCount() == terrainTriangleCount(5));
  CHECK(a.triangleCount() == 2 * 32 * 32);
  const EdgeReport r = checkEdges(a);
  CHECK(r.boundary == 4 * 32);
  CHECK(r.misoriented == 0);
  for (std::size_t t = 0; t < a.indices.size(); t += 3) {
    const glm::dvec3 p(a.vertices[a.indices[t]]), q(a.vertices[a.indices[t + 1]]), s(a.vertices[a.indices[t + 2]]);
    REQUIRE(glm::cross(q - p, s - p).z > 0);
  }
  CHECK(diamondSquareTerrain(o).vertices == a.vertices);
  o.seed = 4;
  CHECK(diamondSquareTerrain(o).vertices != a.vertices);
  o.roughness = 0;  // only the first level moves anything: the centre
  const IndexedMesh smooth = diamondSquareTerrain(o);
  double highest = 0;
  for (const glm::vec3& v : smooth.vertices) highest = std::max(highest, std::abs(double(v.z)));
  CHECK(highest <= o.height);
}

TEST_CASE("A fractal mountain is subdivided without cracks: every inner edge is shared, both ways",
          "[scene][primitives][fractals]") {
  FractalOptions o;
  o.seed = 2;
  o.depth = 5;
  const IndexedMesh m = fractalMountain(o);
  CHECK(m.triangleCount() == mountainTriangleCount(5));
  const EdgeReport r = checkEdges(m);
  CHECK(r.boundary == 3 * 32);
  CHECK(r.misoriented == 0);
  CHECK(r.overShared == 0);
  CHECK(fractalMountain(o).vertices == m.vertices);
}

TEST_CASE("Shaded colours are the diffuse colour lit by one directional light, flat per triangle",
          "[scene][colors][shaded]") {
  const glm::vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);  // counter-clockwise seen from +z: faces +z
  const std::uint32_t grey = 0xC86432;                 // 200, 100, 50
  CHECK(shadedColor(a, b, c, grey, glm::vec3(0, 0, -1)) == grey);  // the light straight on: full colour
  // Lit from behind: the ambient part alone, round(c * 0.25).
  CHECK(shadedColor(a, b, c, grey, glm::vec3(0, 0, 1)) == ((50u << 16) | (25u << 8) | 13u));
  // At 60 degrees: cos = 0.5, factor 0.25 + 0.75 * 0.5 = 0.625.
  const glm::vec3 sixty(0, float(std::sqrt(3.0) / 2), -0.5f);
  CHECK(shadedColor(a, b, c, grey, sixty) == ((125u << 16) | (63u << 8) | 31u));
  // The light's length does not matter.
  CHECK(shadedColor(a, b, c, grey, glm::vec3(0, 0, -7)) == grey);

  Scene s = generateScene("grid:1x1");
  Light light;
  light.type = LightType::Directional;
  light.direction = glm::vec3(0, 0, 1);
  s.lights.push_back(light);
  const TriangleSoup soup = triangulate(s);
  REQUIRE(soup.lightDirection);
  const std::uint32_t lit = shadedColor(soup.positions[0], soup.positions[1], soup.positions[2], soup.materialRgb[0],
                                        glm::vec3(0, 0, -1));
  CHECK(triangleColors(soup, ColorMode::Shaded)[0] != lit);  // the scene's light is behind the grid
  CHECK(triangleColors(soup, ColorMode::Shaded, glm::vec3(0, 0, -1))[0] == lit);  // an option's wins
  CHECK(parseColorMode("shaded") == ColorMode::Shaded);
  CHECK_FALSE(colorsNameTriangles(ColorMode::Shaded));
  CHECK_FALSE(triangleOfColor(ColorMode::Shaded, lit));
}

TEST_CASE("A .bpt file loads as a scene of patches, 8 segments a side", "[scene][primitives][patches]") {
  const Scene s = loadScene(std::string(ZBUF_SOURCE_DIR) + "/examples/teapot.bpt");
  CHECK(triangulate(s).size() == 4032);
}
