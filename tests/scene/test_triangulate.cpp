// Unit tests of triangulation (renderer/scene/triangulate.h) and the generators: the
// documented triangle order, degenerate counting, closed spheres.
#include <catch2/catch.hpp>

#include <bit>
#include <map>
#include <tuple>

#include <glm/geometric.hpp>

#include "renderer/scene/generators.h"
#include "renderer/scene/triangulate.h"

using namespace zbuf;

TEST_CASE("a convex polygon becomes the fan (v0, vj, vj+1)", "[scene][triangulate]") {
  const std::vector<glm::vec3> hexagon = {{2, 0, 0}, {1, 1.7f, 0}, {-1, 1.7f, 0},
                                          {-2, 0, 0}, {-1, -1.7f, 0}, {1, -1.7f, 0}};
  const std::vector<std::uint32_t> expected = {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5};
  CHECK(triangulatePolygon(hexagon) == expected);
  const std::vector<glm::vec3> quad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  CHECK(triangulatePolygon(quad) == std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3});
}

TEST_CASE("a non-convex polygon is ear-clipped into k-2 triangles that stay inside it", "[scene][triangulate]") {
  // An L shape, counter-clockwise; vertex 3 is the reflex corner. A fan from v0 would
  // leave the polygon.
  const std::vector<glm::vec3> ell = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  const std::vector<std::uint32_t> tris = triangulatePolygon(ell);
  REQUIRE(tris.size() == 3 * 4);
  double area = 0;
  for (std::size_t t = 0; t < tris.size(); t += 3) {
    const glm::vec3 a = ell[tris[t]], b = ell[tris[t + 1]], c = ell[tris[t + 2]];
    const double signedArea = 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
    CHECK(signedArea > 0);  // the polygon's winding is kept
    area += signedArea;
  }
  CHECK(area == Approx(3.0));
  // Deterministic: the documented scan gives this order (corner 0 is no ear: the reflex
  // vertex 3 lies on its diagonal).
  CHECK(tris == std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 5, 0, 3, 3, 4, 5});
}

TEST_CASE("triangle indices count dropped triangles too, and short polygons give none", "[scene][triangulate]") {
  Scene scene;
  Object o;
  PolySet ps;
  ps.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0},   // triangle 0
                  {0, 0, 0}, {1, 1, 1}, {2, 2, 2},   // triangle 1: collinear
                  {0, 0, 0}, {1, 0, 0},              // two vertices: no triangle
                  {5, 5, 5}, {6, 5, 5}, {5, 6, 5}};  // triangle 2
  ps.polygonStart = {0, 3, 6, 8, 11};
  o.shape = ps;
  scene.objects.push_back(o);
  const TriangleSoup soup = triangulate(scene);
  CHECK(soup.input == 3);
  CHECK(soup.degenerate3d == 1);
  CHECK(soup.degeneratePolygons == 1);
  CHECK(soup.index == std::vector<std::uint32_t>{0, 2});
  CHECK(soup.bounds.hi.x == 6);
}

TEST_CASE("zero-area and non-finite triangles are degenerate in 3D", "[scene][triangulate][degenerate]") {
  CHECK(isDegenerate3d({0, 0, 0}, {0, 0, 0}, {0, 0, 0}));
  CHECK(isDegenerate3d({0, 0, 0}, {1, 0, 0}, {1, 0, 0}));
  CHECK(isDegenerate3d({0, 0, 0}, {1, 1, 1}, {3, 3, 3}));
  CHECK(isDegenerate3d({0, 0, 0}, {1, 0, 0}, {0, std::numeric_limits<float>::infinity(), 0}));
  CHECK(isDegenerate3d({0, 0, 0}, {1, 0, 0}, {0, std::nanf(""), 0}));
  CHECK_FALSE(isDegenerate3d({0, 0, 0}, {1, 0, 0}, {0, 1e-3f, 0}));
}

TEST_CASE("a tessellated sphere is closed and faces outward", "[scene][triangulate][sphere]") {
  const std::vector<glm::vec3> tris = tessellateSphere(Sphere{}, 12, 7);
  CHECK(tris.size() == 3u * 2 * 12 * (7 - 1));
  // Closed and consistently wound: every directed edge appears once, its reverse once.
  std::map<std::tuple<float, float, float, float, float, float>, int> edges;
  for (std::size_t t = 0; t < tris.size(); t += 3) {
    const glm::vec3 c = (tris[t] + tris[t + 1] + tris[t + 2]) / 3.0f;
    const glm::vec3 n = glm::cross(tris[t + 1] - tris[t], tris[t + 2] - tris[t]);
    CHECK(glm::dot(n, c) > 0);
    for (int e = 0; e < 3; ++e) {
      const glm::vec3 a = tris[t + e], b = tris[t + (e + 1) % 3];
      ++edges[{a.x, a.y, a.z, b.x, b.y, b.z}];
    }
  }
  for (const auto& [e, count] : edges) {
    CHECK(count == 1);
    const auto [ax, ay, az, bx, by, bz] = e;
    CHECK(edges.count({bx, by, bz, ax, ay, az}) == 1);
  }
}

TEST_CASE("generators are deterministic and reject malformed names with one line", "[scene][generators]") {
  const TriangleSoup a = triangulate(generateScene("random:500:seed=7"));
  const TriangleSoup b = triangulate(generateScene("random:500:seed=7"));
  const TriangleSoup c = triangulate(generateScene("random:500:seed=8"));
  CHECK(a.input == 500);
  CHECK(a.positions == b.positions);
  CHECK(a.positions != c.positions);
  CHECK(triangulate(generateScene("grid:4x3")).input == 24);
  CHECK(triangulate(generateScene("sphere:16x8")).input == 2 * 16 * 7);
  CHECK_THROWS_WITH(generateScene("random:abc"), Catch::Contains("expected a triangle count, found 'abc'"));
  CHECK_THROWS_WITH(generateScene("random:-5"), Catch::Contains("must not be negative"));
  CHECK_THROWS_WITH(generateScene("random:10:colour=3"), Catch::Contains("unknown parameter 'colour=3'"));
  CHECK_THROWS_WITH(generateScene("sphere:10"), Catch::Contains("expected AxB"));
  CHECK_THROWS_WITH(generateScene("sphere:2x2"), Catch::Contains("at least 3 slices"));
  CHECK_THROWS_WITH(generateScene("cube:3"), Catch::Contains("unknown generator 'cube'"));
  CHECK(isGeneratorSpec("grid:2x2"));
  CHECK_FALSE(isGeneratorSpec("scene.sc"));
}

namespace {

std::tuple<std::uint32_t, std::uint32_t, std::uint32_t> bitsOf(const glm::vec3& p) {
  return {std::bit_cast<std::uint32_t>(p.x), std::bit_cast<std::uint32_t>(p.y), std::bit_cast<std::uint32_t>(p.z)};
}

}  // namespace

TEST_CASE("a closed mesh's soup holds each distinct position once, and every corner names its position bit for bit",
          "[scene][triangulate][shared]") {
  for (const char* spec : {"sphere:100x51", "grid:30x20", "sphere:7x3"}) {
    CAPTURE(spec);
    const TriangleSoup soup = triangulate(generateScene(spec));
    REQUIRE(soup.hasSharedCorners());
    std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>, std::uint32_t> distinct;
    for (std::size_t k = 0; k < soup.positions.size(); ++k) {
      REQUIRE(soup.sharedCorners[k] < soup.sharedPositions.size());
      CHECK(bitsOf(soup.sharedPositions[soup.sharedCorners[k]]) == bitsOf(soup.positions[k]));
      distinct.emplace(bitsOf(soup.positions[k]), soup.sharedCorners[k]);
    }
    CHECK(distinct.size() == soup.sharedPositions.size());  // none twice
    CHECK(soup.sharedPositions.size() <= soup.positions.size() / 2);
  }
  // The sphere of W2 (docs/performance.md): 100 slices of 51 stacks, 5,100 triangles' worth
  // of corners to a position.
  const TriangleSoup w2 = triangulate(generateScene("sphere:100x51"));
  CHECK(w2.positions.size() == 30000);
  CHECK(w2.sharedPositions.size() < 5200);
}

TEST_CASE("the shared form keeps a corner at -0 apart from one at +0, and makes equal bits one position", "[scene][shared]") {
  TriangleSoup soup;
  soup.add({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0xff0000);
  soup.add({-0.0f, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0x00ff00);
  soup.shareCorners(1.0);
  REQUIRE(soup.hasSharedCorners());
  CHECK(soup.sharedPositions.size() == 4);
  CHECK(soup.sharedCorners[0] != soup.sharedCorners[3]);
  CHECK(soup.sharedCorners[1] == soup.sharedCorners[4]);
  CHECK(soup.sharedCorners[2] == soup.sharedCorners[5]);
  soup.unshareCorners();
  CHECK_FALSE(soup.hasSharedCorners());
}

TEST_CASE("a soup of separate triangles gets no shared form, nor does one with more distinct positions than the bar",
          "[scene][shared]") {
  CHECK_FALSE(triangulate(generateScene("random:10000:seed=1")).hasSharedCorners());
  CHECK_FALSE(triangulate(generateScene("random:20:seed=1")).hasSharedCorners());
  // Two triangles with one shared edge: 4 of 6 corners distinct, over a half and under 0.7.
  TriangleSoup soup;
  soup.add({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0);
  soup.add({1, 0, 0}, {1, 1, 0}, {0, 1, 0}, 0);
  soup.shareCorners();
  CHECK_FALSE(soup.hasSharedCorners());
  soup.shareCorners(0.7);
  CHECK(soup.hasSharedCorners());
  CHECK(soup.sharedPositions.size() == 4);
  TriangleSoup empty;
  empty.shareCorners(1.0);
  CHECK_FALSE(empty.hasSharedCorners());
}
