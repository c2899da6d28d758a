// Stage: session (above render). What a front end holds between renders: the loaded scene
// and camera, the sliders (contract section 2), the canvas size, the samples, the colour
// mode and the depth format. In: scene and camera names (files or generator specs) and
// slider values; out: render requests (the triangles, their colours and one job per sample
// pass) and the `zbuf render` command line that reproduces them. The CLI, the bench, the
// conformance runner and the viewer all drive this one type, so none of them repeats view
// or scene logic.
//
// Loading is split in two so that a front end can load off its GUI thread: loadSceneSource
// and loadCameraFile do the slow, throwing work and return immutable values; the state's
// setters adopt them cheaply. A setter that would leave the state invalid throws and leaves
// it as it was.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "renderer/animation/keyframes.h"
#include "renderer/animation/scene_animation.h"
#include "renderer/framebuffer/framebuffer.h"
#include "renderer/render/render_job.h"
#include "renderer/scene/load_scene.h"
#include "renderer/scene/scene.h"
#include "renderer/scene/triangle_colors.h"
#include "renderer/scene/triangle_origin.h"
#include "renderer/scene/scene_graph.h"
#include "renderer/scene/triangle_soup.h"
#include "renderer/scene/triangulate.h"
#include "renderer/math/decimal.h"
#include "renderer/view/view.h"

namespace zbuf {

// How scene and camera files are read: the legacy binary layout, the sphere tessellation,
// and the foreign-mesh loader (Assimp by default where zbuf::session is linked).
struct SceneLoadSettings {
  std::string binaryLayout = "be32";  // for binary Composer files older than 2.1
  int sphereSlices = 32, sphereStacks = 16;
  std::uint64_t maxTriangles = kDefaultMaxTriangles;  // scene/limits.h
  std::uint64_t maxFileBytes = kDefaultMaxFileBytes;
  LoadOptions loadOptions() const;    // throws SceneError for a bad layout name
  TessellationOptions tessellation() const { return {sphereSlices, sphereStacks, maxTriangles}; }
  bool operator==(const SceneLoadSettings&) const = default;
};

// A scene as loaded: immutable, shared by the state and every render in flight.
struct LoadedScene {
  std::string source;  // the file or generator spec it came from
  SceneLoadSettings settings;
  Scene scene;
  TriangleSoup soup;
  TriangleOrigins origins;
  // The hierarchy the scene was flattened from (glTF and other Assimp files, arm:, or an
  // edited graph), and per scene object its node; null and empty for a flat source (a
  // Composer file or a flat generator: graphFromScene(scene) is its hierarchy).
  std::shared_ptr<const SceneGraph> graph;
  std::vector<int> objectNode;
  // The soup's layout: which triangles it holds, in which slots, with which scene indices.
  // Every scene made takes a new one, and a copy keeps it; a scene patched from a copy
  // (session/edited_scene.h: vertices moved or repainted, no triangle gained or lost) keeps it
  // too. Whatever depends only on the layout (a renderer's preparation, the id colours)
  // outlives an edit by keying on it; a pointer would pin the scene and could be reused.
  std::uint64_t layout = newSceneLayout();
  static std::uint64_t newSceneLayout();
};

// Reporting progress (0..1) while loading; a front end may show it. May be empty.
using LoadProgress = std::function<void(double fraction, const std::string& stage)>;

// Throws SceneError naming the file and place, also for a budget the scene exceeds and for
// a camera in the file that no view can use (see checkCamera).
std::shared_ptr<const LoadedScene> loadSceneSource(const std::string& source, const SceneLoadSettings& settings,
                                                   const LoadProgress& progress = {});
// The camera of a .cam (or any Composer) file; throws SceneError when it has none or it
// fails checkCamera.
Camera loadCameraFile(const std::string& path, const SceneLoadSettings& settings);

// Throws SceneError ("FILE: the camera's focalDistance is -2: ...") for a camera no view can
// be made from: focalDistance not positive, verticalFOV not in (0, pi), a zero viewDirection,
// or an orthoUp that is zero or parallel to the viewDirection.
void checkCamera(const Camera& camera, const std::string& file);

// One render's inputs, complete and independent of the state that made it.
struct RenderRequest {
  std::uint64_t serial = 0;  // increases with every request a state hands out
  std::shared_ptr<const LoadedScene> scene;
  // 0xRRGGBB, one per soup triangle, or three (its vertices') when the shading is smooth
  std::shared_ptr<const std::vector<std::uint32_t>> colorTable;
  ColorMode colorMode = ColorMode::Random;
  Shading shading = Shading::Flat;
  DepthFormat depthFormat = DepthFormat::Z24;
  FrustumMode frustumMode = FrustumMode::Discard;
  ViewParams view;
  std::optional<Camera> camera;
  ViewMatrices matrices;           // the unshifted view
  RenderJob job;                   // the unshifted job
  int samples = 1;
  DepthOfField dof;
  double frame = 0, shutter = 0;   // the time drawn, and how long the shutter is open (frames)
  std::vector<RenderJob> passes;   // one per sample pass (just `job` for one sample)

  const TriangleSoup& soup() const { return scene->soup; }
  const std::vector<std::uint32_t>& colors() const { return *colorTable; }
};

class ViewingState {
 public:
  ViewingState();

  // Adopts a loaded scene. Its own camera is used unless a camera file is loaded (that one
  // wins, contract section 2); the sliders go to the camera's view (d2 fitted to the new
  // scene), or to the defaults without a camera. Canvas, samples and modes are kept.
  void setScene(std::shared_ptr<const LoadedScene> scene);
  // The same scene edited (its hierarchy changed): adopted with the view, camera, sliders
  // and modes as they are. Throws AnimationError, leaving the state as it was, when the
  // animation's targets are gone.
  void replaceScene(std::shared_ptr<const LoadedScene> scene);
  // A camera from a file: it wins over the scene's, and the sliders reset to its view.
  void setCameraFile(const std::string& path, const Camera& camera);
  // Back to the scene's own camera (or none).
  void clearCameraFile();
  // The sliders as a loaded camera (or the defaults) sets them, keeping the canvas size.
  void resetView();
  // The same for another canvas and projection: the view a load with them set would give.
  // Unchecked, as a load is: the view is checked when it is next set or drawn.
  void resetView(int width, int height, const ProjectionParams& projection);

  // Throws ViewError (and keeps the old values) for a view the contract calls impossible.
  void setView(const ViewParams& view);
  void setCanvasSize(int width, int height);
  // Perspective or a parallel projection (contract 2b); kept when the sliders reset.
  void setProjection(const ProjectionParams& projection);
  void setSamples(int samples);  // throws ViewError unless 1 <= samples <= kMaxSamples
  void setColorMode(ColorMode mode);
  // The light of colour mode shaded (the way it shines, world space); nullopt: the scene's.
  // Throws ViewError for a zero or non-finite direction.
  void setLightDirection(const std::optional<glm::vec3>& direction);
  void setDepthFormat(DepthFormat format) { depthFormat_ = format; }
  void setFrustumMode(FrustumMode mode) { frustumMode_ = mode; }
  void setShading(Shading shading) { shading_ = shading; }
  // Depth of field (view.h); throws ViewError for a bad aperture or focus, or a lens on a
  // parallel projection (then at request()).
  void setDepthOfField(const DepthOfField& dof);

  // An animation (animation/keyframes.h), bound to the scene now and to every scene set
  // later; `arguments` are the options that give it on the command line ({"--keys", FILE}
  // or {"--motion", SPEC, ...}). Throws AnimationError, leaving the state as it was, for a
  // target the scene does not have (setScene throws the same for a scene that lacks one), and
  // ViewError for keyed sliders that make an impossible view at the current frame.
  // Null clears it.
  void setAnimation(std::shared_ptr<const Animation> animation, std::vector<std::string> arguments);
  // The time drawn, in frames: the keyed sliders move to their values then.
  void setFrame(double frame);
  // How long the shutter stays open from the frame's time, in frames (0: no motion blur);
  // throws ViewError unless finite and 0 or more.
  void setShutter(double shutter);

  const std::shared_ptr<const LoadedScene>& scene() const { return scene_; }
  const ViewParams& view() const { return view_; }
  // The camera in force: the camera file's, else the scene's own, else none.
  std::optional<Camera> camera() const { return fileCamera_ ? fileCamera_ : scene_->scene.camera; }
  const std::string& cameraFile() const { return cameraFile_; }
  int samples() const { return samples_; }
  ColorMode colorMode() const { return colorMode_; }
  const std::optional<glm::vec3>& lightDirection() const { return light_; }
  DepthFormat depthFormat() const { return depthFormat_; }
  FrustumMode frustumMode() const { return frustumMode_; }
  Shading shading() const { return shading_; }
  const DepthOfField& depthOfField() const { return dof_; }
  const std::shared_ptr<const Animation>& animation() const { return animation_; }
  // The --motion and --keys arguments the animation was made from, for a command line.
  const std::vector<std::string>& animationArguments() const { return animationArguments_; }
  double frame() const { return frame_; }
  double shutter() const { return shutter_; }

  // Everything a render needs. Pass k draws at time frame + shutter * shutterTimes(N)[k]
  // (view/sample_offsets.h): the keyed sliders and the moving triangles as they are then.; throws ViewError if the view is impossible.
  RenderRequest request();

  // A Composer camera that gives the current view with no slider moved: the eye, the view
  // direction, the up vector and the focal distance d1 (for "Save camera").
  Camera currentCamera() const;

 private:
  std::shared_ptr<const LoadedScene> scene_;
  std::optional<Camera> fileCamera_;
  std::string cameraFile_;
  ViewParams view_;
  int samples_ = 1;
  ColorMode colorMode_ = ColorMode::Random;
  DepthFormat depthFormat_ = DepthFormat::Z24;
  FrustumMode frustumMode_ = FrustumMode::Discard;
  Shading shading_ = Shading::Flat, colorsShading_ = Shading::Flat;
  DepthOfField dof_;
  std::shared_ptr<const Animation> animation_;
  std::vector<std::string> animationArguments_;
  std::shared_ptr<const SceneAnimation> bound_;  // animation_ on scene_
  double frame_ = 0, shutter_ = 0;
  std::shared_ptr<const std::vector<std::uint32_t>> colors_;
  ColorMode colorsMode_ = ColorMode::Random;
  std::optional<glm::vec3> light_, colorsLight_;
  std::uint64_t serial_ = 0;
};

// A command line as one string, each argument quoted for a POSIX shell where it needs it.
std::string shellCommand(const std::vector<std::string>& arguments);


}  // namespace zbuf
