// Unit tests of the hierarchy editor (session/hierarchy_editor.h): steps, undo, redo,
// drags, and the world-frame edits the viewer's widgets make.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include "renderer/math/trackball.h"
#include "renderer/scene/generators.h"
#include "renderer/session/hierarchy_editor.h"

using namespace zbuf;

TEST_CASE("Undo restores the exact state before each step and redo the exact state after", "[session][hierarchy]") {
  HierarchyEditor e(generateGraph("arm:slices=6"));
  const SceneGraph original = e.graph();
  NodeTransform t = e.graph().nodes[4].transform;
  t.translation += glm::dvec3(0.1, 0.2, 0.3);
  REQUIRE(e.setTransform(4, t));
  const SceneGraph afterFirst = e.graph();
  e.beginDrag(3);
  for (int i = 1; i <= 10; ++i)
    e.preview(e.rotatedInWorld(3, e.dragStart(), glm::angleAxis(0.05 * i, glm::dvec3(0, 1, 0))));
  e.commitDrag();  // ten previews, one step
  const SceneGraph afterDrag = e.graph();
  CHECK_FALSE(e.setTransform(3, e.graph().nodes[3].transform));  // no change, no step
  REQUIRE(e.undo());
  CHECK(e.graph() == afterFirst);
  REQUIRE(e.undo());
  CHECK(e.graph() == original);
  CHECK_FALSE(e.undo());
  REQUIRE(e.redo());
  REQUIRE(e.redo());
  CHECK(e.graph() == afterDrag);
  CHECK_FALSE(e.redo());
  // A new step after an undo drops what could be redone.
  REQUIRE(e.undo());
  t.scale = {2, 2, 2};
  REQUIRE(e.setTransform(1, t));
  CHECK_FALSE(e.canRedo());
  // A cancelled drag leaves the graph as it was.
  const SceneGraph before = e.graph();
  e.beginDrag(2);
  e.preview(e.translatedInWorld(2, e.dragStart(), {1, 1, 1}));
  e.cancelDrag();
  CHECK(e.graph() == before);
}

TEST_CASE("A world-space move of a node under a rotated, scaled parent moves its origin by exactly that offset",
          "[session][hierarchy]") {
  SceneGraph g = generateGraph("arm:turn=40,shoulder=30,elbow=50,slices=6");
  g.nodes[3].transform.scale = {2, 2, 2};
  HierarchyEditor e(g);
  const int node = 5;  // the wrist, three rotated levels down
  const glm::dvec3 before = glm::dvec3(e.graph().worldFromNode(node)[3]);
  const glm::dvec3 offset(0.3, -0.1, 0.25);
  REQUIRE(e.setTransform(node, e.translatedInWorld(node, e.graph().nodes[std::size_t(node)].transform, offset)));
  const glm::dvec3 after = glm::dvec3(e.graph().worldFromNode(node)[3]);
  CHECK(glm::length(after - before - offset) < 1e-12);
}

TEST_CASE("A world-space rotation turns the node's world frame by it", "[session][hierarchy]") {
  HierarchyEditor e(generateGraph("arm:turn=40,shoulder=30,elbow=50,slices=6"));
  const int node = 4;
  const glm::dmat3 before(e.graph().worldFromNode(node));
  const glm::dquat delta = glm::angleAxis(0.6, glm::normalize(glm::dvec3(1, -1, 2)));
  REQUIRE(e.setTransform(node, e.rotatedInWorld(node, e.graph().nodes[std::size_t(node)].transform, delta)));
  const glm::dmat3 after(e.graph().worldFromNode(node));
  const glm::dmat3 expected = glm::mat3_cast(delta) * before;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) CHECK(after[c][r] == Approx(expected[c][r]).margin(1e-12));
}

TEST_CASE("An edited graph flattens into a loaded scene whose triangles name their node", "[session][hierarchy]") {
  const std::shared_ptr<const LoadedScene> base = loadSceneSource("arm:slices=6", {});
  REQUIRE(base->graph);
  REQUIRE(base->objectNode.size() == base->scene.objects.size());
  HierarchyEditor e(*base->graph);
  NodeTransform t = e.graph().nodes[2].transform;
  t.rotation = glm::angleAxis(1.0, glm::dvec3(0, 0, 1));
  e.setTransform(2, t);
  const std::shared_ptr<const LoadedScene> edited = sceneFromGraph(*base, e.graph());
  CHECK(edited->soup.size() == base->soup.size());
  CHECK(edited->soup.positions != base->soup.positions);
  CHECK(edited->source == base->source);
  // Every triangle of the turntable's subtree moved; the base's did not.
  const auto origin = edited->origins.find(0);
  REQUIRE(origin);
  CHECK(edited->objectNode[origin->object] == 1);  // the first triangle is the base's
  CHECK(edited->soup.positions[0] == base->soup.positions[0]);
  // The viewing state adopts it with the view as it was.
  ViewingState state;
  state.setScene(base);
  ViewParams v = state.view();
  v.rx = 33;
  state.setView(v);
  state.replaceScene(edited);
  CHECK(state.view().rx == 33);
}
