// Stage: session. The loaded scene of a graph that a HierarchyEditor edits, kept up to date a
// step at a time. In: the scene the edits started from (its source name and load settings) and
// the editor (its graph, and which vertices changed since a revision); out: an immutable
// LoadedScene that draws as sceneFromGraph's would (the same flat scene, soup, degenerate
// counts and bounds; tests/session/test_edited_scene.cpp compares them field by field), made
// by re-flattening and re-triangulating only the polygons that hold a changed vertex.
//
// Why a pool of scenes: a scene handed out is shared with the renders in flight and the
// pictures shown, and must not change under them; copying a million triangles' arrays costs
// about as much as rebuilding them. So the scenes handed out stay owned here as well, and one
// that nobody else holds any more is patched in place with what changed since it was last
// brought up to date, and handed out again. A step needs a copy only while every scene of the
// pool is still held (the first steps after a load, or a render that lags).
//
// Whatever a patch cannot do is a rebuild, counted with its reason: a node's transform or an
// object's material binding changed, a triangle became degenerate or stopped being so (the
// soup would gain or lose a slot), the editor is another one or fell too far behind.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "renderer/math/name_table.h"
#include "renderer/session/hierarchy_editor.h"
#include "renderer/session/viewing_state.h"

namespace zbuf {

enum class RebuildReason { FirstScene, Restructured, Degeneracy, Settings, TooFarBehind };
inline constexpr NameTable<RebuildReason, 5> kRebuildReasonNames{{{
    {"first scene", RebuildReason::FirstScene},
    {"a transform or a material binding changed", RebuildReason::Restructured},
    {"a triangle became degenerate or stopped being so", RebuildReason::Degeneracy},
    {"the load settings changed", RebuildReason::Settings},
    {"the edit history no longer reaches back", RebuildReason::TooFarBehind},
}}};

class EditedScene {
 public:
  // The graph's scene now, with the base's source name and settings. Throws SceneError as
  // sceneFromGraph does (a graph over the triangle budget).
  std::shared_ptr<const LoadedScene> update(const LoadedScene& base, const HierarchyEditor& editor);
  // Forgets every scene (a new one was loaded): the next update rebuilds.
  void clear();

  struct Counts {
    std::uint64_t patched = 0;         // steps that patched a scene nobody held
    std::uint64_t copied = 0;          // steps that copied one first, all being held
    std::uint64_t polygons = 0;        // polygons re-triangulated by patches
    std::uint64_t boundsRescans = 0;   // patches that moved the last vertex off a face of the bounds
    std::array<std::uint64_t, 5> rebuilt{};  // by RebuildReason
  };
  const Counts& counts() const { return counts_; }
  // How many scenes the pool holds, each the size of the whole scene.
  std::size_t pooled() const { return buffers_.size(); }
  // The pool keeps up to this many scenes when nobody else holds them, so that the next drag
  // finds them free (the state's scene, the frame a drag started on, a render in flight and a
  // picture shown are held at once); beyond it, only the ones held, which their holders keep
  // alive anyway.
  static constexpr std::size_t kMaxPooled = 4;

 private:
  struct Buffer {
    std::shared_ptr<LoadedScene> scene;
    std::shared_ptr<SceneGraph> graph;  // scene->graph is this one
    std::uint64_t revision = 0;         // the editor's revision it shows
    // Per shared position of the soup (TriangleSoup::sharedCorners), how many corners are at it.
    std::vector<std::uint32_t> cornersAt;
    std::size_t emptySlots = 0;  // shared positions no corner uses any more
    // How many of the bounded vertices lie on each face of the soup's bounds: lo x, hi x, lo y, ...
    std::array<std::uint64_t, 6> onFace{};
  };
  std::shared_ptr<const LoadedScene> rebuild(const LoadedScene& base, const HierarchyEditor& editor,
                                             RebuildReason why);
  // Why the changes need a rebuild, or nothing when they are patched (after a reason, the
  // buffer is half patched and dropped).
  std::optional<RebuildReason> patch(Buffer& b, const SceneGraph& graph, const std::vector<VertexRef>& changed);
  static void countCorners(Buffer& b);
  static void countOnFaces(Buffer& b);
  static void rescanBounds(Buffer& b);

  std::vector<Buffer> buffers_;
  // Fixed from one rebuild to the next: the editor, the settings, where each node's objects
  // start among the flat objects, and how flatten() places each node.
  std::uint64_t lineage_ = 0;
  SceneLoadSettings settings_;
  std::vector<std::size_t> firstFlatObject_;
  std::vector<NodePlacement> placements_;
  Counts counts_;
};

}  // namespace zbuf
