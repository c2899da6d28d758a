// Stage: session. Editing a scene's vertices and painting their colours, on top of the
// hierarchy a front end edits (session/hierarchy_editor.h): a picked pixel in, the graph's
// vertices out, and back. In: a rendered frame's buffers (the unshifted job, the triangle
// under every pixel, the window depth) and the loaded scene the frame drew; out: references
// to vertices of the SceneGraph's poly sets, their world positions, which of them a brush
// covers and by how much, the orthographic edit views (front, side, top), and the triangles
// an edit squashed to zero area. The edits themselves are HierarchyEditor's undoable steps.
//
// Vertices are the poly sets' own (Composer stores every polygon's vertices separately): the
// vertices "shared" by polygons of a mesh are the ones at exactly the same position in the
// same object, and moving or painting one moves or paints them all unless asked otherwise.
#pragma once

#include <array>
#include <compare>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/math/name_table.h"
#include "renderer/render/render_job.h"
#include "renderer/scene/scene_graph.h"
#include "renderer/session/viewing_state.h"

namespace zbuf {

// A vertex of the graph: node, object within the node's geometry, index into its poly set's
// positions (and per-vertex materials).
struct VertexRef {
  int node = -1;
  int object = -1;
  std::uint32_t vertex = 0;
  auto operator<=>(const VertexRef&) const = default;
};

// The graph's poly set a reference names, or null (no such node or object, a sphere, an
// index past its vertices).
const PolySet* polySetOf(const SceneGraph& graph, const VertexRef& v);
PolySet* polySetOf(SceneGraph& graph, const VertexRef& v);

// The vertex in world space: the node's world transform applied to its local position.
glm::dvec3 worldPosition(const SceneGraph& graph, const VertexRef& v);

// The three vertices of scene triangle `triangle` (contract section 5's index) of a scene
// flattened from `graph`; nullopt for a sphere's triangle or an index the scene does not have.
std::optional<std::array<VertexRef, 3>> triangleVertices(const LoadedScene& scene, const SceneGraph& graph,
                                                         std::uint32_t triangle);

// `v` and every other vertex of its object at exactly its position (the mesh's shared vertex),
// sorted; just `v` when `apart`.
std::vector<VertexRef> sharedVertices(const SceneGraph& graph, const VertexRef& v, bool apart = false);
// The same for several vertices, without repeats, sorted.
std::vector<VertexRef> sharedVertices(const SceneGraph& graph, const std::vector<VertexRef>& vs, bool apart = false);

// What a picking or painting tool reads of a frame: the job it was drawn with (unshifted),
// the triangle index + 1 under each pixel centre (0: background) and the window depth, both
// top row first, width x height.
struct FrameBuffers {
  const RenderJob* job = nullptr;
  const std::vector<std::uint32_t>* triangleIds = nullptr;
  const std::vector<float>* depth = nullptr;
  const LoadedScene* scene = nullptr;  // the scene the frame drew (its origins name the ids)
};

// Where a world point lands: x right and y down in pixels (pixel (i, j) from the top covers
// [i, i+1) x [j, j+1)), z the window depth; nullopt behind the eye.
std::optional<glm::dvec3> windowPoint(const RenderJob& job, const glm::dvec3& pWorld);
// The world point at window (x, y down, z); nullopt for a singular view.
std::optional<glm::dvec3> worldPoint(const RenderJob& job, const glm::dvec3& pWindow);

// The scene triangle drawn at pixel (x, y from the top), or nullopt for the background or a
// pixel off the canvas.
std::optional<std::uint32_t> triangleAt(const FrameBuffers& frame, int x, int y);

// True when the vertex at window point pWindow is not hidden: some pixel of its 3 x 3
// neighbourhood shows a depth at or behind it (within kVisibleDepthSlack), so a vertex on a
// silhouette or an edge counts as seen and one behind a surface does not.
bool vertexVisible(const FrameBuffers& frame, const glm::dvec3& pWindow);
constexpr double kVisibleDepthSlack = 2e-3;

// The visible vertex nearest the point (x, y: canvas coordinates, pixels, y down) within
// `radius` pixels, among the vertices of the triangles drawn within that radius; when none of
// those is near, among all the graph's vertices (geometry seen edge-on draws no pixel); nullopt
// when there is none.
std::optional<VertexRef> pickVertex(const FrameBuffers& frame, const SceneGraph& graph, double x, double y,
                                    double radius);

// A round brush in screen space (docs/editing.md says why it is mapped this way): its radius
// in pixels, its colour (linear 0..1 RGB, as Composer's materials) and its hardness, the part
// of the radius painted at full strength (0: soft to the centre, 1: a hard disc).
struct Brush {
  double radius = 12;
  glm::vec3 color{1, 0, 0};
  double hardness = 0.5;
};

// The strength (0..1) at distance d from the centre of a brush of that radius and hardness.
double brushFalloff(double distance, double radius, double hardness);

// The vertices a dab of the brush at canvas point (x, y) paints, each with its strength: the
// brush is a ball in world space centred on the surface point under (x, y) (through the id and
// depth buffers), its radius the brush's in pixels at that point's depth. A vertex is painted
// when it belongs to a triangle drawn under the brush's screen disc, is visible, and lies in
// the ball; the mesh's shared vertices at its position take its strength. Empty when the brush
// is over the background.
struct PaintedVertex {
  VertexRef vertex;
  float strength = 0;
};
std::vector<PaintedVertex> brushFootprint(const FrameBuffers& frame, const SceneGraph& graph, double x, double y,
                                          const Brush& brush);

// The orthographic views of the two-view editor: looking along -z (x right, y up), along -x
// (-z right, y up) and down -y (x right, -z up).
enum class EditView { Front, Side, Top };
inline constexpr NameTable<EditView, 3> kEditViewNames{
    {{{"front", EditView::Front}, {"side", EditView::Side}, {"top", EditView::Top}}}};
inline std::optional<EditView> parseEditView(std::string_view name) { return kEditViewNames.parse(name); }
inline std::string toString(EditView view) { return std::string(kEditViewNames.name(view)); }

// A camera and sliders that show the whole of `bounds` in the view, orthographically, on a
// canvas of width x height (the scene a little inside the canvas's shorter side).
struct EditViewSetup {
  Camera camera;
  ViewParams view;
};
EditViewSetup editViewSetup(EditView which, const Bounds3& bounds, int width, int height);

// The world offset that moves a point at window point pWindow by (dx, dy) pixels (y down) in
// the plane parallel to the canvas through it: the view's plane (in a parallel view the same
// at every point).
glm::dvec3 planeOffset(const RenderJob& job, const glm::dvec3& pWindow, double dx, double dy);

// The scene triangles that are not drawn because they are degenerate (contract 4, step 1:
// zero area or not finite), in index order: the triangles the tessellation made that the soup
// dropped.
std::vector<std::uint32_t> degenerateTriangles(const LoadedScene& scene);

// The graph's scene as a Composer file would keep it (flattened to world space), with each
// object's materials reduced to the distinct ones it uses (painting gives every vertex its own).
Scene sceneForSaving(const SceneGraph& graph);

}  // namespace zbuf
