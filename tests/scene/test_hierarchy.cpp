// Unit tests of the transformation hierarchy (scene/scene_graph.h) and its glTF files
// (scene/gltf_hierarchy.h).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "renderer/scene/generators.h"
#include "renderer/scene/gltf_hierarchy.h"
#include "renderer/scene/load_scene.h"
#include "renderer/scene/scene_graph.h"
#include "renderer/scene/triangle_origin.h"
#include "renderer/scene/triangulate.h"

namespace fs = std::filesystem;
using namespace zbuf;

namespace {

Object triangleObject(const char* name) {
  Object o;
  o.name = name;
  o.materials.push_back(Material{});
  PolySet ps;
  ps.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  ps.polygonStart = {0, 3};
  o.shape = ps;
  return o;
}

// root -> a (translated, rotated) -> b (scaled), each holding one triangle.
SceneGraph threeLevels() {
  SceneGraph g;
  g.nodes.push_back({"root", {}, -1, {}});
  SceneNode a{"a", {}, 0, {triangleObject("ta")}};
  a.transform.translation = {1, 2, 3};
  a.transform.rotation = glm::angleAxis(glm::radians(90.0), glm::dvec3(0, 0, 1));
  g.nodes.push_back(a);
  SceneNode b{"b", {}, 1, {triangleObject("tb")}};
  b.transform.scale = {2, 3, 4};
  b.transform.translation = {0.5, 0, 0};
  g.nodes.push_back(b);
  return g;
}

glm::dvec3 apply(const glm::dmat4& m, glm::dvec3 p) { return glm::dvec3(m * glm::dvec4(p, 1.0)); }

std::string tempPath(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "zbuf-hierarchy-test";
  fs::create_directories(dir);
  return (dir / name).string();
}

// Every vertex's diffuse colour, object after object, from a scene read back whose objects
// all bind materials per vertex (as vertex colours read back).
std::vector<glm::vec3> vertexColours(const Scene& scene) {
  std::vector<glm::vec3> colours;
  for (const Object& b : scene.objects) {
    const PolySet& bps = std::get<PolySet>(b.shape);
    REQUIRE(bps.materialBinding == MaterialBinding::PerVertex);
    for (std::size_t i = 0; i < bps.positions.size(); ++i)
      colours.push_back(b.materials.at(std::size_t(bps.materialIndices.at(i))).diffColor);
  }
  return colours;
}

}  // namespace

TEST_CASE("A node's transform scales, then rotates, then translates (T R S), and a child's world is its parent's "
          "times its own",
          "[scene][hierarchy]") {
  NodeTransform t;
  t.translation = {1, 0, 0};
  t.rotation = glm::angleAxis(glm::radians(90.0), glm::dvec3(0, 0, 1));
  t.scale = {2, 1, 1};
  // (1, 0, 0) scaled to (2, 0, 0), rotated to (0, 2, 0), translated to (1, 2, 0).
  const glm::dvec3 p = apply(t.matrix(), {1, 0, 0});
  CHECK(p.x == Approx(1));
  CHECK(p.y == Approx(2));
  CHECK(p.z == Approx(0).margin(1e-12));

  const SceneGraph g = threeLevels();
  const glm::dmat4 expected = g.nodes[1].transform.matrix() * g.nodes[2].transform.matrix();
  const glm::dmat4 world = g.worldFromNode(2);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) CHECK(world[c][r] == Approx(expected[c][r]).margin(1e-12));
  // The flattened triangle of b is b's local triangle moved by that matrix.
  const FlatScene flat = flatten(g);
  REQUIRE(flat.scene.objects.size() == 2);
  CHECK(flat.objectNode == std::vector<int>{1, 2});
  const auto& positions = std::get<PolySet>(flat.scene.objects[1].shape).positions;
  const glm::dvec3 q = apply(expected, {1, 0, 0});
  CHECK(positions[1].x == Approx(q.x));
  CHECK(positions[1].y == Approx(q.y));
  CHECK(positions[1].z == Approx(q.z));
  // Composed by hand, independently: b's (1,0,0) -> scale (2,0,0) -> +0.5 x -> (2.5,0,0);
  // a rotates it to (0,2.5,0) and moves it to (1,4.5,3).
  CHECK(q.x == Approx(1));
  CHECK(q.y == Approx(4.5));
  CHECK(q.z == Approx(3));
}

TEST_CASE("A mirroring node reverses its polygons so that front faces stay front faces", "[scene][hierarchy]") {
  SceneGraph g = threeLevels();
  g.nodes[2].transform.scale = {-1, 1, 1};
  const FlatScene flat = flatten(g);
  const auto& p = std::get<PolySet>(flat.scene.objects[1].shape).positions;
  // Seen from +z after a's rotation about z the triangle must still wind counter-clockwise.
  const glm::dvec3 n = glm::cross(glm::dvec3(p[1] - p[0]), glm::dvec3(p[2] - p[0]));
  CHECK(n.z > 0);
}

TEST_CASE("A scene's triangles name their node through their object", "[scene][hierarchy][picking]") {
  const SceneGraph g = generateGraph("arm:slices=8");
  const FlatScene flat = flatten(g);
  const TriangleOrigins origins(flat.scene, {});
  const TriangleSoup soup = triangulate(flat.scene);
  REQUIRE(origins.triangles() == soup.size());
  std::vector<int> seen(g.nodes.size(), 0);
  for (std::uint32_t t = 0; t < soup.size(); ++t) ++seen[std::size_t(flat.objectNode[origins.find(t)->object])];
  CHECK(seen[0] == 0);  // the root holds no geometry
  for (std::size_t n = 1; n < g.nodes.size(); ++n) CHECK(seen[n] > 0);
  // The flattened graph is the generator's scene, triangle for triangle.
  CHECK(triangulate(generateScene("arm:slices=8")).positions == soup.positions);
}

TEST_CASE("The nodes must come depth first after their parents", "[scene][hierarchy][errors]") {
  SceneGraph g = threeLevels();
  g.nodes[2].parent = 5;
  CHECK_THROWS_WITH(g.validate(), Catch::Contains("node 2 ('b') is not in depth-first order"));
  g.nodes[2].parent = 0;
  CHECK_NOTHROW(g.validate());  // b a sibling of a
  g.nodes[0].parent = 1;
  CHECK_THROWS_AS(g.validate(), std::invalid_argument);
  CHECK_THROWS(flatten(SceneGraph{}));
}

TEST_CASE("A Composer scene is a flat hierarchy, one node per object", "[scene][hierarchy]") {
  const Scene s = loadScene(std::string(ZBUF_SOURCE_DIR) + "/examples/table.sc");
  const SceneGraph g = loadHierarchy(std::string(ZBUF_SOURCE_DIR) + "/examples/table.sc");
  REQUIRE(g.nodes.size() == s.objects.size() + 1);
  for (std::size_t i = 1; i < g.nodes.size(); ++i) {
    CHECK(g.nodes[i].parent == 0);
    CHECK(g.nodes[i].geometry.size() == 1);
  }
  CHECK(triangulate(flatten(g).scene).positions == triangulate(s).positions);
}

TEST_CASE("A scene graph goes through the importer's pipe unchanged", "[scene][hierarchy]") {
  const SceneGraph g = generateGraph("arm:turn=13,shoulder=-20,slices=6");
  CHECK(parseSceneGraph(serializeSceneGraph(g), "pipe") == g);
  CHECK_THROWS_WITH(parseSceneGraph("zbuf-graph 1\n2\n", "pipe"), Catch::Contains("pipe: malformed scene graph"));
  CHECK_THROWS(parseSceneGraph("nonsense", "pipe"));
}

TEST_CASE("A glTF round trip keeps every node, its place in the tree, its transform and its triangles",
          "[scene][hierarchy][gltf]") {
  SceneGraph g = generateGraph("arm:turn=25,shoulder=40,elbow=-65,wrist=15,slices=12");
  g.nodes[3].transform.scale = {1.5, 0.75, 1.25};  // a non-uniform scale too
  for (const char* name : {"arm.gltf", "arm.glb"}) {
    INFO(name);
    const std::string path = tempPath(name);
    saveGltf(g, path);
    const SceneGraph back = loadHierarchy(path);
    REQUIRE(back.nodes.size() == g.nodes.size());
    for (std::size_t i = 0; i < g.nodes.size(); ++i) {
      INFO("node " << i);
      const SceneNode &a = g.nodes[i], &b = back.nodes[i];
      CHECK(a.name == b.name);
      CHECK(a.parent == b.parent);
      CHECK(a.geometry.size() == b.geometry.size());
      for (int k = 0; k < 3; ++k) {
        CHECK(b.transform.translation[k] == Approx(a.transform.translation[k]).margin(1e-6));
        CHECK(b.transform.scale[k] == Approx(a.transform.scale[k]).margin(1e-6));
      }
      // q and -q are one rotation.
      CHECK(std::abs(glm::dot(a.transform.rotation, b.transform.rotation)) == Approx(1).margin(1e-6));
    }
    const TriangleSoup before = triangulate(flatten(g).scene), after = triangulate(flatten(back).scene);
    REQUIRE(before.size() == after.size());
    float worst = 0;
    for (std::size_t v = 0; v < before.positions.size(); ++v)
      worst = std::max(worst, glm::length(before.positions[v] - after.positions[v]));
    CHECK(worst < 1e-5f);
    CHECK(before.materialRgb == after.materialRgb);  // each mesh keeps its base colour
  }
}

TEST_CASE("The hierarchy composes transforms as Assimp's own flattening does", "[scene][hierarchy][gltf]") {
  const std::string path = tempPath("composition.glb");
  SceneGraph g = generateGraph("arm:turn=-70,shoulder=55,elbow=35,wrist=80,slices=10");
  g.nodes[4].transform.scale = {0.5, 2, 1};
  saveGltf(g, path);
  // Assimp bakes the node matrices into the vertices itself (aiProcess_PreTransformVertices):
  // an independent composition of the same file.
  Assimp::Importer importer;
  const aiScene* ai = importer.ReadFile(path, aiProcess_PreTransformVertices);
  REQUIRE(ai);
  std::vector<glm::vec3> theirs;
  for (unsigned m = 0; m < ai->mNumMeshes; ++m)
    for (unsigned f = 0; f < ai->mMeshes[m]->mNumFaces; ++f)
      for (unsigned k = 0; k < ai->mMeshes[m]->mFaces[f].mNumIndices; ++k) {
        const aiVector3D& p = ai->mMeshes[m]->mVertices[ai->mMeshes[m]->mFaces[f].mIndices[k]];
        theirs.emplace_back(p.x, p.y, p.z);
      }
  const TriangleSoup ours = triangulate(flatten(loadHierarchy(path)).scene);
  REQUIRE(theirs.size() == ours.positions.size());
  // Assimp orders meshes its own way: compare as sorted sets of points.
  auto less = [](const glm::vec3& a, const glm::vec3& b) {
    return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
  };
  std::vector<glm::vec3> mine = ours.positions;
  auto snap = [](std::vector<glm::vec3>& v) {
    for (glm::vec3& p : v) p = glm::round(p * 1e4f) / 1e4f;  // orders the sort, not the check below
  };
  std::vector<glm::vec3> a = mine, b = theirs;
  snap(a), snap(b);
  std::sort(a.begin(), a.end(), less);
  std::sort(b.begin(), b.end(), less);
  std::size_t far = 0;
  for (std::size_t i = 0; i < a.size(); ++i) far += glm::length(a[i] - b[i]) > 2e-4f;
  CHECK(far == 0);
}

TEST_CASE("Saving names the file when it cannot be written, and leaves an old file alone", "[scene][hierarchy][errors]") {
  const SceneGraph g = generateGraph("arm:slices=4");
  CHECK_THROWS_WITH(saveGltf(g, tempPath("arm.obj")), Catch::Contains("expected a .gltf or .glb file name"));
  CHECK_THROWS_WITH(saveGltf(g, "/no/such/folder/arm.gltf"), Catch::Contains("the folder /no/such/folder does not exist"));
  const std::string path = tempPath("keep.glb");
  saveGltf(g, path);
  const auto size = fs::file_size(path);
  SceneGraph broken = g;
  broken.nodes[1].parent = 7;
  CHECK_THROWS(saveGltf(broken, path));
  CHECK(fs::file_size(path) == size);
  CHECK_THROWS_WITH(loadHierarchy(tempPath("missing.gltf")), Catch::Contains("missing.gltf"));
}

TEST_CASE("Per-vertex colours saved as PLY and glTF read back as per-vertex materials with those colours",
          "[scene][hierarchy][ply][gltf]") {
  // A grid whose vertices carry colours on the 1/255 lattice (PLY may keep bytes), as painting
  // leaves them (one material per vertex).
  SceneGraph g = generateGraph("grid:3x3");
  Object& o = g.nodes[1].geometry[0];
  PolySet& ps = std::get<PolySet>(o.shape);
  ps.materialBinding = MaterialBinding::PerVertex;
  o.materials.assign(ps.positions.size(), o.materials.at(0));
  ps.materialIndices.clear();
  for (std::size_t i = 0; i < ps.positions.size(); ++i) {
    const glm::vec3 p = ps.positions[i];
    o.materials[i].diffColor = glm::round(glm::vec3((p.x + 1) / 2, (p.y + 1) / 2, 0.5f) * 255.0f) / 255.0f;
    ps.materialIndices.push_back(std::int64_t(i));
  }
  const TriangleSoup want = triangulate(flatten(g).scene);
  REQUIRE(want.size() == 18);
  for (const char* name : {"painted.ply", "painted-binary.ply", "painted.gltf", "painted.glb"}) {
    const std::string path = tempPath(name);
    if (std::string(name).ends_with(".ply")) savePly(g, path, std::string(name).find("binary") != std::string::npos);
    else saveGltf(g, path);
    const Scene back = flatten(loadHierarchy(path)).scene;
    const TriangleSoup got = triangulate(back);
    REQUIRE(got.size() == want.size());
    // The same triangles (in the same order) with the same colour at each vertex.
    const std::vector<glm::vec3> colours = vertexColours(back);
    REQUIRE(colours.size() == 3 * want.size());
    for (std::size_t k = 0; k < 3 * want.size(); ++k) {
      INFO(name << " vertex " << k);
      CHECK(glm::length(got.positions[k] - want.positions[k]) < 1e-6f);
      const glm::vec3 p = want.positions[k];
      const glm::vec3 expected = glm::round(glm::vec3((p.x + 1) / 2, (p.y + 1) / 2, 0.5f) * 255.0f) / 255.0f;
      CHECK(glm::length(colours[k] - expected) < 1e-3f);
    }
  }
  CHECK_THROWS_WITH(savePly(g, tempPath("painted.obj")), Catch::Contains("expected a .ply file name"));
}

TEST_CASE("A PLY of a painted and an unpainted object gives every vertex a colour, in ASCII and binary alike",
          "[scene][hierarchy][ply]") {
  // One vertex element for the whole file: the unpainted object's vertices carry its
  // material's colour, so the header and every row agree.
  SceneGraph g = generateGraph("grid:2x2");
  g.nodes.push_back(g.nodes[1]);
  g.nodes.back().name = "plain";
  g.nodes.back().transform.translation = {0, 0, -1};
  g.nodes.back().geometry[0].materials.at(0).diffColor = {0.2f, 0.4f, 0.6f};
  Object& o = g.nodes[1].geometry[0];
  PolySet& ps = std::get<PolySet>(o.shape);
  ps.materialBinding = MaterialBinding::PerVertex;
  o.materials.assign(ps.positions.size(), o.materials.at(0));
  for (std::size_t i = 0; i < ps.positions.size(); ++i) {
    o.materials[i].diffColor = {1, 0, float(i) / 255.0f};
    ps.materialIndices.push_back(std::int64_t(i));
  }
  for (const bool binary : {false, true}) {
    INFO((binary ? "binary" : "ASCII"));
    const std::string path = tempPath(binary ? "mixed-binary.ply" : "mixed.ply");
    savePly(g, path, binary);
    const Scene back = flatten(loadHierarchy(path)).scene;
    const std::vector<glm::vec3> colours = vertexColours(back);
    const TriangleSoup want = triangulate(flatten(g).scene);
    REQUIRE(colours.size() == 3 * want.size());
    const std::size_t painted = 3 * triangulate(Scene{{}, {}, {o}}).size();
    int red = 0, plain = 0;
    for (std::size_t k = 0; k < colours.size(); ++k) {
      if (k < painted && colours[k].r == 1.0f && colours[k].g == 0.0f) ++red;
      if (k >= painted && glm::length(colours[k] - glm::vec3(0.2f, 0.4f, 0.6f)) < 0.5f / 255) ++plain;
    }
    CHECK(red == int(painted));
    CHECK(plain == int(colours.size() - painted));
  }
}
