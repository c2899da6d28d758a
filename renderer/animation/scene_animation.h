// Stage: animation. An animation (keyframes.h) bound to one loaded scene: its tracks'
// targets found (objects by name or index, triangles by index, vertices by object, polygon
// and place in the polygon), then, for any time, the scene's triangles where they are then.
// In: the animation, the scene, its soup and triangle origins; out: a soup per time, index for
// index and colour for colour the scene's own, so that every pass of a motion-blurred redraw
// draws the same triangles in the same order (render_job.h's MovingSoup, asked for each
// pass's triangles as the pass is drawn).
//
// Order of the motions: a vertex's offset first, then its triangle's transform, then its
// objects' in file order (a vertex moves with its triangle, and a triangle with its object).
// In double: the tracks' matrices are multiplied into one per distinct chain of tracks, each
// corner is transformed by its chain's matrix once and rounded to float32 once. The load-time rule of contract 4.1 is applied
// once, at rest: a triangle that a motion makes degenerate is still drawn, and the
// pipeline drops it as degenerate_2d.
#pragma once

#include <memory>
#include <vector>

#include "renderer/animation/keyframes.h"
#include "renderer/render/render_job.h"
#include "renderer/scene/scene.h"
#include "renderer/scene/triangle_origin.h"
#include "renderer/scene/triangle_soup.h"

namespace zbuf {

class SceneAnimation : public MovingSoup {
 public:
  // Throws AnimationError at the track's place for a target the scene does not have
  // ("keys.json:7:17: object 'bal' is not in the scene (its objects: ball, floor)").
  // `soup` is the scene's, shared (not copied): each time's soup is made from it.
  SceneAnimation(std::shared_ptr<const Animation> animation, const Scene& scene,
                 std::shared_ptr<const TriangleSoup> soup, const TriangleOrigins& origins);

  const Animation& animation() const { return *animation_; }
  bool movesGeometry() const { return animation_->movesGeometry(); }

  // The soup with every moving triangle where it is at `frame`.
  std::shared_ptr<const TriangleSoup> soupAt(double frame) const;
  std::shared_ptr<const TriangleSoup> at(double time) const override { return soupAt(time); }
  ViewParams viewAt(const ViewParams& base, double frame) const { return animation_->viewAt(base, frame); }

 private:
  bool movesByTransform() const { return !animation_->objects.empty() || !animation_->triangles.empty(); }
  struct Group {  // a transform track and its pivot
    const TransformTrack* motion;
    glm::dvec3 pivot;
  };
  struct Corners {  // the soup corners (3 * row + corner) a vertex track moves
    const VertexTrack* track;
    std::vector<std::size_t> corners;
  };
  std::shared_ptr<const Animation> animation_;
  std::shared_ptr<const TriangleSoup> rest_;
  std::vector<Corners> vertices_;
  std::vector<Group> groups_;                      // the triangles' tracks, then the objects'
  std::vector<std::vector<std::uint32_t>> chains_;  // groups applied in order; chain 0 moves nothing
  std::vector<std::uint32_t> rowChain_;             // per soup row (empty when only vertices move)
};

}  // namespace zbuf
