// Unit tests of vertex editing and painting (session/mesh_editing.h, and the steps
// HierarchyEditor makes of them): which vertices a pixel names, picking, drags in a view's
// plane, the brush, degenerate triangles after an edit, and saving what was painted.
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

#include <glm/geometric.hpp>

#include "renderer/render/software_renderer.h"
#include "renderer/scene/composer.h"
#include "renderer/scene/generators.h"
#include "renderer/session/hierarchy_editor.h"
#include "renderer/session/mesh_editing.h"

using namespace zbuf;

namespace {

// A frame as the viewer has one: drawn in Id colours, so each pixel names its triangle.
struct Drawn {
  RenderRequest request;
  std::vector<std::uint32_t> ids;
  std::vector<float> depth;
  FrameBuffers buffers() const { return {&request.job, &ids, &depth, request.scene.get()}; }
};

Drawn draw(ViewingState& state) {
  state.setColorMode(ColorMode::Id);
  Drawn d;
  d.request = state.request();
  SoftwareRenderer renderer(1);
  renderer.redraw(d.request.soup(), d.request.colors(), d.request.job);
  const std::vector<std::uint8_t>& rgb = renderer.rgb();
  for (std::size_t k = 0; k + 2 < rgb.size(); k += 3)
    d.ids.push_back(std::uint32_t(rgb[k]) << 16 | std::uint32_t(rgb[k + 1]) << 8 | rgb[k + 2]);
  d.depth = renderer.depth();
  return d;
}

// A state showing `graph` in the edit view `which`, 200 x 200.
ViewingState stateFor(const SceneGraph& graph, EditView which) {
  LoadedScene base;
  base.source = "test";
  ViewingState state;
  const auto scene = sceneFromGraph(base, graph);
  state.setScene(scene);
  const EditViewSetup setup = editViewSetup(which, scene->soup.bounds, 200, 200);
  state.setCameraFile("front", setup.camera);
  state.setProjection(setup.view.projection);
  state.setView(setup.view);
  return state;
}

std::set<std::array<float, 3>> asSet(const std::vector<glm::dvec3>& ps) {
  std::set<std::array<float, 3>> out;
  for (const glm::dvec3& p : ps) out.insert({float(p.x), float(p.y), float(p.z)});
  return out;
}

}  // namespace

TEST_CASE("The vertices a triangle index names are the ones drawn, also under a mirroring node",
          "[session][editing]") {
  SceneGraph g = generateGraph("grid:3x2");
  g.nodes[1].transform.scale = {-1, 2, 1};  // mirrors: flatten reverses each polygon
  g.nodes[1].transform.translation = {0.5, 0, 0};
  LoadedScene base;
  const auto scene = sceneFromGraph(base, g);
  REQUIRE(scene->soup.size() == 12);
  for (std::size_t k = 0; k < scene->soup.size(); ++k) {
    const auto vs = triangleVertices(*scene, g, scene->soup.index[k]);
    REQUIRE(vs);
    std::vector<glm::dvec3> mine, drawn;
    for (int i = 0; i < 3; ++i) {
      mine.push_back(worldPosition(g, (*vs)[std::size_t(i)]));
      drawn.push_back(glm::dvec3(scene->soup.positions[3 * k + std::size_t(i)]));
    }
    CHECK(asSet(mine) == asSet(drawn));
  }
  CHECK_FALSE(triangleVertices(*scene, g, 12));
}

TEST_CASE("A vertex is picked within the radius, the nearest visible one, never one hidden behind the surface",
          "[session][editing][picking]") {
  const SceneGraph g = generateGraph("sphere:16x8");
  ViewingState state = stateFor(g, EditView::Front);
  const Drawn d = draw(state);
  // Every vertex of the sphere seen from +z: the front ones are picked where they land, the
  // back ones (hidden behind the front) never.
  const PolySet& ps = *polySetOf(g, {1, 0, 0});
  int front = 0, back = 0;
  for (std::uint32_t i = 0; i < ps.positions.size(); ++i) {
    const glm::dvec3 p = worldPosition(g, {1, 0, i});
    const auto w = windowPoint(d.request.job, p);
    REQUIRE(w);
    const auto picked = pickVertex(d.buffers(), g, w->x, w->y, 4);
    if (p.z > 0.2) {
      ++front;
      REQUIRE(picked);
      CHECK(glm::length(worldPosition(g, *picked) - p) < 1e-6);  // it, or a vertex shared with it
    } else if (p.z < -0.2) {
      ++back;
      if (picked) CHECK(worldPosition(g, *picked).z > 0);
    }
  }
  CHECK(front > 20);
  CHECK(back > 20);
  CHECK_FALSE(pickVertex(d.buffers(), g, 2, 2, 4));  // the background
}

TEST_CASE("A drag in an edit view moves the vertex in that view's plane, shared vertices with it unless apart",
          "[session][editing][drag]") {
  const SceneGraph g = generateGraph("grid:2x2");
  const VertexRef centre = [&] {
    const PolySet& ps = *polySetOf(g, {1, 0, 0});
    for (std::uint32_t i = 0; i < ps.positions.size(); ++i)
      if (ps.positions[i] == glm::vec3(0)) return VertexRef{1, 0, i};
    return VertexRef{};
  }();
  const std::vector<VertexRef> shared = sharedVertices(g, centre);
  CHECK(shared.size() == 6);  // the grid's centre is a corner of six triangles
  CHECK(sharedVertices(g, centre, true).size() == 1);

  for (const EditView which : {EditView::Front, EditView::Side, EditView::Top}) {
    ViewingState state = stateFor(g, which);
    const RenderRequest r = state.request();
    const glm::dvec3 offset = planeOffset(r.job, {100, 100, 0.5}, 10, -5);
    const glm::dvec3 toEye = which == EditView::Front ? glm::dvec3(0, 0, 1)
                             : which == EditView::Side ? glm::dvec3(1, 0, 0)
                                                       : glm::dvec3(0, 1, 0);
    CHECK(std::abs(glm::dot(offset, toEye)) < 1e-9);  // in the view's plane
    CHECK(glm::length(offset) > 0);
    // Right on the canvas is +x in front and top views, -z in the side view; up is +y, +y, -z.
    if (which == EditView::Side) CHECK(offset.z < 0);
    else CHECK(offset.x > 0);
  }

  HierarchyEditor e(g);
  const SceneGraph before = e.graph();
  REQUIRE(e.beginVertexDrag(shared));
  e.previewVertexOffset({0.1, 0.2, 0});
  e.previewVertexOffset({0.25, -0.1, 0});  // previews replace each other
  e.commitDrag();
  for (const VertexRef& v : shared) CHECK(glm::length(worldPosition(e.graph(), v) - glm::dvec3(0.25, -0.1, 0)) < 1e-6);
  CHECK(e.lastEditSize() == 6);
  REQUIRE(e.undo());
  CHECK(e.graph() == before);
  REQUIRE(e.redo());
  CHECK(worldPosition(e.graph(), centre).x == Approx(0.25));
}

TEST_CASE("A vertex drag under a scaled, rotated node moves the vertex by exactly the world offset",
          "[session][editing][drag]") {
  SceneGraph g = generateGraph("arm:turn=40,shoulder=30,elbow=50,slices=6");
  g.nodes[3].transform.scale = {2, 1, 0.5};
  HierarchyEditor e(g);
  const VertexRef v{5, 0, 3};
  REQUIRE(polySetOf(e.graph(), v));
  const glm::dvec3 before = worldPosition(e.graph(), v), offset(0.3, -0.1, 0.25);
  REQUIRE(e.beginVertexDrag({v}));
  e.previewVertexOffset(offset);
  e.commitDrag();
  CHECK(glm::length(worldPosition(e.graph(), v) - before - offset) < 1e-5);
}

TEST_CASE("A triangle squashed to zero area by an edit is counted as degenerate and named",
          "[session][editing][degenerate]") {
  const SceneGraph g = generateGraph("grid:1x1");  // (a, b, c) and (a, c, d)
  LoadedScene base;
  CHECK(degenerateTriangles(*sceneFromGraph(base, g)).empty());
  HierarchyEditor e(g);
  const PolySet& ps = *polySetOf(e.graph(), {1, 0, 0});
  // Move the first triangle's second vertex (b) onto its first (a), alone.
  REQUIRE(e.beginVertexDrag({{1, 0, 1}}));
  e.previewVertexOffset(glm::dvec3(ps.positions[0] - ps.positions[1]));
  e.commitDrag();
  const auto edited = sceneFromGraph(base, e.graph());
  CHECK(degenerateTriangles(*edited) == std::vector<std::uint32_t>{0});
  CHECK(edited->soup.degenerate3d == 1);
  e.undo();
  CHECK(degenerateTriangles(*sceneFromGraph(base, e.graph())).empty());
}

TEST_CASE("The brush is full strength inside its hard core and fades to nothing at its rim", "[session][editing][paint]") {
  CHECK(brushFalloff(0, 10, 0) == 1);
  CHECK(brushFalloff(4, 10, 0.5) == 1);
  CHECK(brushFalloff(10, 10, 0.5) == Approx(0).margin(1e-12));
  CHECK(brushFalloff(10.01, 10, 0.5) == 0);
  CHECK(brushFalloff(7.5, 10, 0.5) == Approx(0.5));
  double last = 1;
  for (double d = 0; d <= 10; d += 0.25) {
    CHECK(brushFalloff(d, 10, 0.3) <= last);
    last = brushFalloff(d, 10, 0.3);
  }
  CHECK(brushFalloff(3, 10, 1) == 1);
}

TEST_CASE("A stroke paints the visible vertices under the brush, leaves hidden ones alone, and undoes in one step",
          "[session][editing][paint]") {
  const SceneGraph g = generateGraph("sphere:24x12");
  ViewingState state = stateFor(g, EditView::Front);
  const Drawn d = draw(state);
  HierarchyEditor e(g);
  const SceneGraph original = e.graph();
  const Brush brush{25, {1, 0, 0}, 0.5};
  e.beginStroke(brush.color);
  std::size_t dabbed = 0;
  for (double x = 80; x <= 120; x += 5) {  // a stroke across the middle of the sphere
    const std::vector<PaintedVertex> dab = brushFootprint(d.buffers(), e.graph(), x, 100, brush);
    dabbed = std::max(dabbed, dab.size());
    e.paint(dab);
  }
  e.commitDrag();
  CHECK(dabbed > 10);
  const Object& o = e.graph().nodes[1].geometry[0];
  const PolySet& ps = std::get<PolySet>(o.shape);
  REQUIRE(ps.materialBinding == MaterialBinding::PerVertex);
  REQUIRE(o.materials.size() == ps.positions.size());
  int painted = 0, fullRed = 0;
  for (std::uint32_t i = 0; i < ps.positions.size(); ++i) {
    const glm::vec3 c = o.materials[ps.materialIndices[i]].diffColor;
    const bool changed = c != Material{}.diffColor;
    const glm::vec3 p = ps.positions[i];
    if (changed) {
      ++painted;
      CHECK(p.z > 0);  // the front hemisphere only: the back is hidden
      CHECK(glm::length(glm::vec2(p.x, p.y)) < 0.75f);
    }
    if (c == glm::vec3(1, 0, 0)) ++fullRed;
  }
  CHECK(painted > 10);
  CHECK(fullRed > 0);
  // The shared vertices of the mesh took the same colour.
  for (std::uint32_t i = 0; i < ps.positions.size(); ++i)
    for (const VertexRef& s : sharedVertices(e.graph(), {1, 0, i}))
      CHECK(o.materials[ps.materialIndices[s.vertex]].diffColor == o.materials[ps.materialIndices[i]].diffColor);
  REQUIRE(e.undo());
  CHECK(e.graph() == original);
  REQUIRE(e.redo());
  CHECK(std::get<PolySet>(e.graph().nodes[1].geometry[0].shape).materialBinding == MaterialBinding::PerVertex);
}

TEST_CASE("The brush over the background paints nothing", "[session][editing][paint]") {
  const SceneGraph g = generateGraph("sphere:12x6");
  ViewingState state = stateFor(g, EditView::Front);
  const Drawn d = draw(state);
  CHECK(brushFootprint(d.buffers(), g, 3, 3, Brush{10, {1, 0, 0}, 0.5}).empty());
}

TEST_CASE("Painted colours saved to Composer are per-vertex materials, one per colour, and read back the same",
          "[session][editing][save]") {
  HierarchyEditor e(generateGraph("grid:4x4"));
  e.beginStroke({0, 0, 1});
  std::vector<PaintedVertex> dab;
  for (std::uint32_t i = 0; i < 10; ++i) dab.push_back({{1, 0, i}, 1.0f});
  e.paint(dab);
  e.commitDrag();
  const Scene saved = sceneForSaving(e.graph());
  const Object& o = saved.objects.at(0);
  CHECK(o.materials.size() == 2);  // the grid's grey and the brush's blue
  const Scene back = parseComposer(writeComposerAscii(saved), "painted.sc").scene;
  const Object& r = back.objects.at(0);
  const PolySet& ps = std::get<PolySet>(r.shape);
  REQUIRE(ps.materialBinding == MaterialBinding::PerVertex);
  for (std::uint32_t i = 0; i < ps.positions.size(); ++i)
    CHECK(r.materials[std::size_t(ps.materialIndices[i])].diffColor ==
          (i < 10 ? glm::vec3(0, 0, 1) : Material{}.diffColor));
}

TEST_CASE("A vertex of a mesh seen edge-on, which draws no pixel, is still picked in the edit view",
          "[session][editing][picking]") {
  const SceneGraph g = generateGraph("grid:2x2");  // flat at z = 0: the side view sees it edge-on
  ViewingState state = stateFor(g, EditView::Side);
  const Drawn d = draw(state);
  CHECK(std::all_of(d.ids.begin(), d.ids.end(), [](std::uint32_t id) { return id == 0; }));
  // The top edge's three vertices land on one point of the side view; the one nearest the eye
  // (on +x) is picked.
  const auto w = windowPoint(d.request.job, {0, 1, 0});
  REQUIRE(w);
  const auto picked = pickVertex(d.buffers(), g, w->x + 1, w->y, 4);
  REQUIRE(picked);
  CHECK(glm::length(worldPosition(g, *picked) - glm::dvec3(1, 1, 0)) < 1e-6);
  CHECK_FALSE(pickVertex(d.buffers(), g, w->x + 40, w->y, 4));
}
