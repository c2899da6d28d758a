// The edited scene kept up to date by patches (session/edited_scene.h): after every step of
// seeded random drags, strokes, undos and redos, the patched scene is the one sceneFromGraph
// rebuilds (flat scene, soup, counts, bounds, hierarchy) and draws the same picture; a scene a
// render still holds never changes; what a patch cannot do is rebuilt and counted.
#include <cstring>
#include <deque>
#include <random>

#include <catch2/catch.hpp>

#include "renderer/render/software_renderer.h"
#include "renderer/scene/generators.h"
#include "renderer/session/edited_scene.h"

using namespace zbuf;

namespace {

// A graph with each case a patch must get right: the robot arm's rotated, nested nodes; a
// mirroring node whose polygons flatten() reverses, with a non-convex polygon (ear clipping),
// per-vertex normals (one of them zero) and a two-vertex polygon; a sphere (so the soup has
// per-vertex normals throughout); and a grid at the identity (its corners shared).
SceneGraph testGraph() {
  SceneGraph g = generateGraph("arm:slices=6");
  PolySet ps;
  ps.normType = NormalType::PerVertex;
  ps.positions = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {1, 1, 0}, {0, 2, 0},  // an arrowhead: non-convex
                  {3, 0, 0}, {4, 0, 0}, {4, 1, 0}, {3, 1, 0},              // a quad
                  {5, 0, 0}, {6, 0, 0}};                                   // two vertices: no triangle
  ps.normals.assign(ps.positions.size(), glm::vec3(0, 0, 1));
  ps.normals[6] = glm::vec3(0);
  ps.polygonStart = {0, 5, 9, 11};
  Object shapes;
  shapes.name = "shapes";
  shapes.materials.push_back(Material{});
  shapes.shape = ps;
  NodeTransform mirror;
  mirror.scale = {-1, 2, 1};
  mirror.translation = {0.5, 0, -1};
  g.nodes.push_back(SceneNode{"mirror", mirror, 0, {shapes}});
  Object ball;
  ball.name = "ball";
  ball.materials.push_back(Material{});
  ball.shape = Sphere{{0, 3, 0}, 0.5f};
  g.nodes.push_back(SceneNode{"ball", {}, 0, {ball}});
  SceneGraph grid = generateGraph("grid:8x8");
  g.nodes.push_back(SceneNode{"grid", {}, 0, grid.nodes[1].geometry});
  g.validate();
  return g;
}

bool sameBits(const glm::vec3& a, const glm::vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

template <class T>
std::size_t differing(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return std::max(a.size(), b.size());
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += std::memcmp(&a[i], &b[i], sizeof(T)) != 0;
  return n;
}

// Everything a render or a tool reads of the scene, bit for bit; the shared corners need only
// name their corners' positions (their slots may be numbered otherwise).
void checkSame(const LoadedScene& patched, const LoadedScene& rebuilt) {
  CHECK(patched.scene == rebuilt.scene);
  CHECK(patched.objectNode == rebuilt.objectNode);
  CHECK(patched.source == rebuilt.source);
  REQUIRE(patched.graph);
  CHECK(*patched.graph == *rebuilt.graph);
  const TriangleSoup &a = patched.soup, &b = rebuilt.soup;
  CHECK(differing(a.positions, b.positions) == 0);
  CHECK(differing(a.index, b.index) == 0);
  CHECK(differing(a.materialRgb, b.materialRgb) == 0);
  CHECK(differing(a.vertexRgb, b.vertexRgb) == 0);
  CHECK(differing(a.vertexNormals, b.vertexNormals) == 0);
  CHECK(a.input == b.input);
  CHECK(a.degenerate3d == b.degenerate3d);
  CHECK(a.degeneratePolygons == b.degeneratePolygons);
  CHECK(a.bounds.lo == b.bounds.lo);
  CHECK(a.bounds.hi == b.bounds.hi);
  CHECK(patched.origins.triangles() == rebuilt.origins.triangles());
  if (a.hasSharedCorners()) {
    std::size_t wrong = 0;
    for (std::size_t k = 0; k < a.positions.size(); ++k)
      wrong += !sameBits(a.positions[k], a.sharedPositions[a.sharedCorners[k]]);
    CHECK(wrong == 0);
  }
}

// The scene drawn on a small canvas: colour and depth.
std::pair<std::vector<std::uint8_t>, std::vector<float>> draw(std::shared_ptr<const LoadedScene> scene,
                                                              ColorMode mode) {
  ViewingState state;
  state.setScene(std::move(scene));
  state.setCanvasSize(64, 48);
  state.setColorMode(mode);
  const RenderRequest r = state.request();
  SoftwareRenderer renderer(1);
  renderer.redraw(r.soup(), r.colors(), r.job);
  return {renderer.rgb(), renderer.depth()};
}

std::uint64_t rebuilds(const EditedScene& edited) {
  std::uint64_t n = 0;
  for (const std::uint64_t k : edited.counts().rebuilt) n += k;
  return n;
}

std::vector<VertexRef> allVertices(const SceneGraph& g) {
  std::vector<VertexRef> out;
  for (std::size_t n = 0; n < g.nodes.size(); ++n)
    for (std::size_t o = 0; o < g.nodes[n].geometry.size(); ++o)
      if (const PolySet* ps = std::get_if<PolySet>(&g.nodes[n].geometry[o].shape))
        for (std::uint32_t v = 0; v < ps->positions.size(); ++v) out.push_back({int(n), int(o), v});
  return out;
}

}  // namespace

TEST_CASE("After every step of random drags, strokes, undos and redos the patched scene is the rebuilt one",
          "[session][edited-scene]") {
  const std::uint64_t seed = GENERATE(1, 2, 3, 4);
  CAPTURE(seed);  // the seed of the failing run
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto pick = [&](std::size_t n) { return std::size_t(std::uniform_int_distribution<std::size_t>(0, n - 1)(rng)); };
  LoadedScene base;
  base.source = "test.gltf";
  HierarchyEditor editor(testGraph());
  const std::vector<VertexRef> vertices = allVertices(editor.graph());
  EditedScene edited;
  // Scenes kept as renders in flight and pictures shown keep them, so that some steps copy.
  std::deque<std::shared_ptr<const LoadedScene>> held;
  std::deque<LoadedScene> heldCopies;  // what each held scene was when it was handed out
  int step = 0;
  auto check = [&] {
    ++step;
    CAPTURE(step);
    const std::shared_ptr<const LoadedScene> patched = edited.update(base, editor);
    const std::shared_ptr<const LoadedScene> rebuilt = sceneFromGraph(base, editor.graph());
    checkSame(*patched, *rebuilt);
    if (step % 10 == 0) {
      const auto ours = draw(patched, ColorMode::Shaded), theirs = draw(rebuilt, ColorMode::Shaded);
      CHECK(differing(ours.first, theirs.first) == 0);
      CHECK(differing(ours.second, theirs.second) == 0);
    }
    for (std::size_t i = 0; i < held.size(); ++i) {  // never changed while held
      CHECK(differing(held[i]->soup.positions, heldCopies[i].soup.positions) == 0);
      CHECK(held[i]->scene == heldCopies[i].scene);
    }
    const std::size_t keep = pick(4);
    held.push_back(patched);
    heldCopies.push_back(*patched);
    while (held.size() > keep) held.pop_front(), heldCopies.pop_front();
  };
  for (int op = 0; op < 40; ++op) {
    const std::size_t what = pick(10);
    if (what < 5) {  // a drag of some steps, committed or cancelled
      const VertexRef v = vertices[pick(vertices.size())];
      REQUIRE(editor.beginVertexDrag(sharedVertices(editor.graph(), v, pick(3) == 0)));
      for (std::size_t s = 1 + pick(4); s > 0; --s) {
        editor.previewVertexOffset({uniform(-0.3, 0.3), uniform(-0.3, 0.3), uniform(-0.3, 0.3)});
        check();
      }
      if (pick(4) == 0) editor.cancelDrag();
      else editor.commitDrag();
      check();
    } else if (what < 8) {  // a stroke of some dabs
      editor.beginStroke({float(uniform(0, 1)), float(uniform(0, 1)), float(uniform(0, 1))});
      for (std::size_t s = 1 + pick(3); s > 0; --s) {
        std::vector<PaintedVertex> dabs;
        for (std::size_t d = 1 + pick(12); d > 0; --d) dabs.push_back({vertices[pick(vertices.size())], float(uniform(0.1, 1))});
        editor.paint(dabs);
        check();
      }
      editor.commitDrag();
    } else if (what == 8) {
      if (editor.undo()) check();
    } else {
      if (editor.redo()) check();
    }
  }
  INFO("patched " << edited.counts().patched << ", copied " << edited.counts().copied);
  CHECK(edited.counts().patched > 0);
  CHECK(edited.counts().copied > 0);
  held.clear();
  edited.update(base, editor);
  CHECK(edited.pooled() <= EditedScene::kMaxPooled);  // nothing held: no more than the spares
}

TEST_CASE("A drag step on a grid patches the touched polygons and rebuilds nothing", "[session][edited-scene]") {
  LoadedScene base;
  base.source = "grid:30x30";
  HierarchyEditor editor(generateGraph("grid:30x30"));
  EditedScene edited;
  edited.update(base, editor);  // the first scene: a rebuild
  const VertexRef centre{1, 0, 3 * (15 * 30 + 15)};
  const std::vector<VertexRef> moving = sharedVertices(editor.graph(), centre);
  REQUIRE(moving.size() == 6);
  REQUIRE(editor.beginVertexDrag(moving));
  for (int i = 1; i <= 5; ++i) {
    editor.previewVertexOffset({0.01 * i, 0.02, 0.1 * i});
    checkSame(*edited.update(base, editor), *sceneFromGraph(base, editor.graph()));
  }
  CHECK(edited.counts().patched == 5);
  const auto last = edited.update(base, editor);  // nothing changed: the same scene, no step
  CHECK(edited.update(base, editor) == last);
  CHECK(edited.counts().patched == 5);
  CHECK(edited.counts().polygons == 5 * 6);
  CHECK(edited.counts().rebuilt[std::size_t(RebuildReason::FirstScene)] == 1);
  CHECK(rebuilds(edited) == 1);
}

TEST_CASE("A triangle squashed to zero area, a transform and another editor are rebuilt and counted by reason",
          "[session][edited-scene]") {
  LoadedScene base;
  base.source = "grid:1x1";
  HierarchyEditor editor(generateGraph("grid:1x1"));
  EditedScene edited;
  edited.update(base, editor);
  // grid:1x1 is (a, b, c) (a, c, d): b onto c squashes the first.
  REQUIRE(editor.beginVertexDrag({{1, 0, 1}}));
  editor.previewVertexOffset({0, 2, 0});
  auto squashed = edited.update(base, editor);
  CHECK(squashed->soup.size() == 1);
  CHECK(edited.counts().rebuilt[std::size_t(RebuildReason::Degeneracy)] == 1);
  checkSame(*squashed, *sceneFromGraph(base, editor.graph()));
  editor.commitDrag();

  NodeTransform t = editor.graph().nodes[1].transform;
  t.translation.x += 1;
  REQUIRE(editor.setTransform(1, t));
  checkSame(*edited.update(base, editor), *sceneFromGraph(base, editor.graph()));
  CHECK(edited.counts().rebuilt[std::size_t(RebuildReason::Restructured)] == 1);

  HierarchyEditor another(generateGraph("grid:1x1"));
  checkSame(*edited.update(base, another), *sceneFromGraph(base, another.graph()));
  CHECK(edited.counts().rebuilt[std::size_t(RebuildReason::FirstScene)] == 2);
}

TEST_CASE("The editor says which vertices changed since a revision, and nothing when a transform changed",
          "[session][hierarchy][edited-scene]") {
  HierarchyEditor e(generateGraph("grid:2x2"));
  const std::uint64_t r0 = e.revision();
  REQUIRE(e.beginVertexDrag({{1, 0, 4}, {1, 0, 0}}));
  e.previewVertexOffset({1, 0, 0});
  const std::uint64_t r1 = e.revision();
  e.commitDrag();
  REQUIRE(e.beginVertexDrag({{1, 0, 7}}));
  e.previewVertexOffset({0, 1, 0});
  e.commitDrag();
  CHECK(e.verticesChangedSince(r1) == std::vector<VertexRef>{{1, 0, 7}});
  CHECK(e.verticesChangedSince(r0) == std::vector<VertexRef>{{1, 0, 0}, {1, 0, 4}, {1, 0, 7}});
  CHECK(e.verticesChangedSince(e.revision()) == std::vector<VertexRef>{});
  REQUIRE(e.undo());
  CHECK(e.verticesChangedSince(r1) == std::vector<VertexRef>{{1, 0, 7}});
  NodeTransform t;
  t.scale = {2, 2, 2};
  REQUIRE(e.setTransform(1, t));
  CHECK_FALSE(e.verticesChangedSince(r0));
  CHECK(e.remembersSince(r0));
  CHECK_FALSE(e.remembersSince(e.revision() + 1));
  CHECK(HierarchyEditor().lineage() != e.lineage());
}

TEST_CASE("Moving the last vertices off a face of the bounds shrinks the bounds as a rebuild does",
          "[session][edited-scene]") {
  LoadedScene base;
  base.source = "grid:1x1";
  HierarchyEditor editor(generateGraph("grid:1x1"));
  EditedScene edited;
  edited.update(base, editor);
  // The corners a = (-1, -1) and d = (-1, 1) are all of the face x = -1.
  std::vector<VertexRef> leftSide;
  for (const VertexRef& v : allVertices(editor.graph()))
    if (polySetOf(editor.graph(), v)->positions[v.vertex].x == -1.0f) leftSide.push_back(v);
  REQUIRE(leftSide.size() == 3);  // a twice (both triangles), d once
  REQUIRE(editor.beginVertexDrag({leftSide.front()}));
  editor.previewVertexOffset({0.5, 0, 0});  // one of the face's vertices leaves it: no rescan
  checkSame(*edited.update(base, editor), *sceneFromGraph(base, editor.graph()));
  CHECK(edited.counts().boundsRescans == 0);
  editor.commitDrag();
  REQUIRE(editor.beginVertexDrag(leftSide));
  editor.previewVertexOffset({0.5, 0, 0});  // all of them: the box shrinks
  const auto shrunk = edited.update(base, editor);
  checkSame(*shrunk, *sceneFromGraph(base, editor.graph()));
  CHECK(shrunk->soup.bounds.lo.x == Approx(-0.5));
  CHECK(edited.counts().boundsRescans == 1);
}

TEST_CASE("A pooled scene the edit history no longer reaches is let go of, and nothing is rebuilt",
          "[session][edited-scene]") {
  LoadedScene base;
  base.source = "grid:2x2";
  HierarchyEditor editor(generateGraph("grid:2x2"));
  EditedScene edited;
  std::shared_ptr<const LoadedScene> held = edited.update(base, editor);
  REQUIRE(editor.beginVertexDrag({{1, 0, 0}}));
  editor.previewVertexOffset({0.01, 0, 0});
  edited.update(base, editor);  // the first is held: a copy
  REQUIRE(edited.pooled() == 2);
  held.reset();  // free now, and left behind while the other is patched
  for (int i = 1; i <= 5000; ++i) {  // more changes than the editor's journal keeps
    editor.previewVertexOffset({0.01 * (i % 7), 0, 0});
    edited.update(base, editor);
  }
  CHECK(edited.pooled() == 1);
  checkSame(*edited.update(base, editor), *sceneFromGraph(base, editor.graph()));
  CHECK(rebuilds(edited) == 1);  // the first scene's
}
