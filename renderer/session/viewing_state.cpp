// Stage: session. See viewing_state.h.
#include "renderer/session/viewing_state.h"

#include <atomic>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "renderer/scene/assimp_mesh.h"
#include "renderer/scene/generators.h"
#include "renderer/scene/gltf_hierarchy.h"
#include "renderer/view/sample_offsets.h"

namespace zbuf {

LoadOptions SceneLoadSettings::loadOptions() const {
  const auto layout = BinaryLayout::parse(binaryLayout);
  if (!layout) throw SceneError("binary layout: expected be32, le32, be64 or le64, found '" + binaryLayout + "'");
  LoadOptions options;
  options.legacyLayout = *layout;
  options.foreignMeshes = loadAssimpScene;
  options.maxFileBytes = maxFileBytes;
  options.maxTriangles = maxTriangles;
  return options;
}

std::shared_ptr<const LoadedScene> loadSceneSource(const std::string& source, const SceneLoadSettings& settings,
                                                   const LoadProgress& progress) {
  if (settings.sphereSlices < 3 || settings.sphereStacks < 2)
    throw SceneError("sphere resolution: expected at least 3 slices and 2 stacks");
  auto loaded = std::make_shared<LoadedScene>();
  loaded->source = source;
  loaded->settings = settings;
  if (progress) progress(0.0, "reading " + source);
  if (source.starts_with("arm:")) {
    // A generated hierarchy: kept, so that its joints can be edited.
    loaded->graph = std::make_shared<const SceneGraph>(generateGraph(source, settings.maxTriangles));
  } else {
    LoadOptions options = settings.loadOptions();
    // A foreign file's node tree is read once and kept beside the scene flattened from it.
    std::shared_ptr<const SceneGraph> graph;
    options.foreignMeshes = [&graph](const std::string& path) {
      graph = std::make_shared<const SceneGraph>(importAssimpHierarchy(path));
      return Scene{};
    };
    loaded->scene = loadScene(source, options);
    loaded->graph = std::move(graph);
  }
  if (loaded->graph) {
    FlatScene flat = flatten(*loaded->graph);
    loaded->scene = std::move(flat.scene);
    loaded->objectNode = std::move(flat.objectNode);
  }
  if (loaded->scene.camera) checkCamera(*loaded->scene.camera, source);
  if (progress) progress(0.5, "triangulating");
  try {
    loaded->soup = triangulate(loaded->scene, settings.tessellation());
  } catch (const TriangleBudgetError& e) {
    throw SceneError(source + ": " + e.what());
  }
  if (progress) progress(0.9, "indexing triangles");
  loaded->origins = TriangleOrigins(loaded->scene, settings.tessellation());
  if (progress) progress(1.0, "loaded");
  return loaded;
}

Camera loadCameraFile(const std::string& path, const SceneLoadSettings& settings) {
  const Scene scene = loadScene(path, settings.loadOptions());
  if (!scene.camera) throw SceneError(path + ": holds no camera");
  checkCamera(*scene.camera, path);
  return *scene.camera;
}

void checkCamera(const Camera& c, const std::string& file) {
  auto fail = [&](const std::string& what) { throw SceneError(file + ": the camera's " + what); };
  auto num = [](float v) { return roundTripDecimal(double(v)); };
  if (!(c.focalDistance > 0))
    fail("focalDistance is " + num(c.focalDistance) +
         ": it must be positive (it is the distance from the eye to the centre of the view)");
  if (!(c.verticalFov > 0 && double(c.verticalFov) < std::numbers::pi))
    fail("verticalFOV is " + num(c.verticalFov) + " radians: it must be between 0 and pi, exclusive");
  const glm::dvec3 dir(c.viewDirection), up(c.orthoUp);
  if (!(glm::length(dir) > 0)) fail("viewDirection is zero: it must point where the camera looks");
  if (!(glm::length(glm::cross(glm::normalize(dir), up)) > 1e-6 * glm::length(up)) || !(glm::length(up) > 0))
    fail("orthoUp is zero or parallel to the viewDirection: it must say which way is up in the picture");
}

std::uint64_t LoadedScene::newSceneLayout() {
  static std::atomic<std::uint64_t> next{1};
  return next++;
}

ViewingState::ViewingState() : scene_(std::make_shared<LoadedScene>()) {}

namespace {

std::shared_ptr<const SceneAnimation> bindAnimation(const std::shared_ptr<const Animation>& animation,
                                           const std::shared_ptr<const LoadedScene>& scene) {
  // The animation shares the loaded scene's soup (an aliasing pointer keeps the scene alive).
  return std::make_shared<const SceneAnimation>(animation, scene->scene,
                                                std::shared_ptr<const TriangleSoup>(scene, &scene->soup), scene->origins);
}

}  // namespace

void ViewingState::setScene(std::shared_ptr<const LoadedScene> scene) {
  replaceScene(std::move(scene));
  resetView();
}

void ViewingState::replaceScene(std::shared_ptr<const LoadedScene> scene) {
  std::shared_ptr<const SceneAnimation> bound;
  if (animation_) bound = bindAnimation(animation_, scene);
  scene_ = std::move(scene);
  bound_ = std::move(bound);
  colors_.reset();
}

void ViewingState::setDepthOfField(const DepthOfField& dof) {
  validate(dof);
  dof_ = dof;
}

void ViewingState::setAnimation(std::shared_ptr<const Animation> animation, std::vector<std::string> arguments) {
  if (!animation) {
    animation_.reset();
    bound_.reset();
    animationArguments_.clear();
    return;
  }
  std::shared_ptr<const SceneAnimation> bound = bindAnimation(animation, scene_);
  const ViewParams v = animation->viewAt(view_, frame_);
  validate(v);  // keyed sliders that make an impossible view at this frame
  bound_ = std::move(bound);
  animation_ = std::move(animation);
  animationArguments_ = std::move(arguments);
  view_ = v;
}

void ViewingState::setFrame(double frame) {
  if (!std::isfinite(frame)) throw ViewError("the frame must be a finite number");
  if (animation_) {
    const ViewParams v = animation_->viewAt(view_, frame);
    validate(v);
    view_ = v;
  }
  frame_ = frame;
}

void ViewingState::setShutter(double shutter) {
  if (!std::isfinite(shutter) || shutter < 0)
    throw ViewError("--shutter: the shutter must be open 0 frames or more (it is " + roundTripDecimal(shutter) + ")");
  shutter_ = shutter;
}

void ViewingState::setCameraFile(const std::string& path, const Camera& camera) {
  fileCamera_ = camera;
  cameraFile_ = path;
  resetView();
}

void ViewingState::clearCameraFile() {
  fileCamera_.reset();
  cameraFile_.clear();
  resetView();
}

void ViewingState::resetView() { resetView(view_.width, view_.height, view_.projection); }

void ViewingState::resetView(int width, int height, const ProjectionParams& projection) {
  ViewParams base;  // the sliders reset
  base.width = width;
  base.height = height;
  base.projection = projection;
  const std::optional<Camera> cam = camera();
  view_ = cam ? viewForCamera(*cam, scene_->soup.bounds, base) : base;
  if (animation_) view_ = animation_->viewAt(view_, frame_);
}

void ViewingState::setView(const ViewParams& view) {
  validate(view);
  view_ = view;
}

void ViewingState::setProjection(const ProjectionParams& projection) {
  ViewParams v = view_;
  v.projection = projection;
  setView(v);
}

void ViewingState::setCanvasSize(int width, int height) {
  ViewParams v = view_;
  v.width = width;
  v.height = height;
  setView(v);
}

void ViewingState::setSamples(int samples) {
  if (samples < 1 || samples > kMaxSamples)
    throw ViewError("samples per pixel must be 1 to " + std::to_string(kMaxSamples) + " (it is " +
                    std::to_string(samples) + ")");
  samples_ = samples;
}

void ViewingState::setColorMode(ColorMode mode) { colorMode_ = mode; }

void ViewingState::setLightDirection(const std::optional<glm::vec3>& direction) {
  if (direction && (!std::isfinite(direction->x) || !std::isfinite(direction->y) || !std::isfinite(direction->z) ||
                    (direction->x == 0 && direction->y == 0 && direction->z == 0)))
    throw ViewError("the light direction must be finite and not zero");
  light_ = direction;
}

RenderRequest ViewingState::request() {
  RenderRequest r;
  r.scene = scene_;
  if (!colors_ || colorsMode_ != colorMode_ || colorsShading_ != shading_ ||
      (colorMode_ == ColorMode::Shaded && colorsLight_ != light_)) {
    colors_ = std::make_shared<const std::vector<std::uint32_t>>(renderColors(scene_->soup, colorMode_, shading_, light_));
    colorsMode_ = colorMode_;
    colorsShading_ = shading_;
    colorsLight_ = light_;
  }
  r.colorTable = colors_;
  r.colorMode = colorMode_;
  r.shading = shading_;
  r.depthFormat = depthFormat_;
  r.frustumMode = frustumMode_;
  r.view = view_;
  r.camera = camera();
  r.matrices = makeViewMatrices(view_, r.camera);  // validates
  r.samples = samples_;
  r.dof = dof_;
  r.frame = frame_;
  r.shutter = animation_ ? shutter_ : 0;
  const bool movesGeometry = bound_ && bound_->movesGeometry();
  r.job = RenderJob{view_.width, view_.height, r.matrices.eyeFromWorld, r.matrices.clipFromEye, depthFormat_,
                    frustumMode_,   movesGeometry ? bound_ : nullptr, frame_};
  if (!animation_ || r.shutter == 0) {
    r.passes = samplePasses(view_, r.camera, samples_, depthFormat_, frustumMode_, dof_);
    for (RenderJob& pass : r.passes) pass.motion = r.job.motion, pass.time = frame_;
  } else {
    // Motion blur: every pass at its own time, the sliders and the triangles as they are then.
    validate(dof_);
    const std::vector<glm::dvec2> offsets = sampleOffsets(samples_);
    const std::vector<glm::dvec2> lens = lensOffsets(samples_);
    const std::vector<double> times = shutterTimes(samples_);
    for (std::size_t k = 0; k < offsets.size(); ++k) {
      const double t = frame_ + r.shutter * times[k];
      RenderJob pass = samplePass(animation_->viewAt(view_, t), r.camera, offsets[k], lens[k], dof_, depthFormat_,
                                  frustumMode_);
      pass.motion = r.job.motion, pass.time = t;
      r.passes.push_back(std::move(pass));
    }
  }
  for (RenderJob& pass : r.passes) pass.shading = shading_;
  r.job.shading = shading_;
  if (samples_ == 1) {
    // One pass is the picture: the job, the sliders and the matrices are that pass's (with a
    // shutter open, its time is the middle of the shutter, not the frame).
    r.job = r.passes.front();
    if (animation_) r.view = animation_->viewAt(view_, r.job.time);
    r.matrices = makeViewMatrices(r.view, r.camera);
  }
  r.serial = ++serial_;
  return r;
}

Camera ViewingState::currentCamera() const {
  const ViewMatrices m = makeViewMatrices(view_, camera());
  // The eye frame in world space: V is rigid, so its inverse carries the eye's origin and
  // axes back into the world.
  const glm::dmat4 worldFromEye = glm::inverse(m.eyeFromWorld);
  Camera c;
  c.position = glm::vec3(worldFromEye * glm::dvec4(0, 0, 0, 1));
  c.viewDirection = glm::vec3(glm::normalize(glm::dvec3(worldFromEye * glm::dvec4(0, 0, -1, 0))));
  c.orthoUp = glm::vec3(glm::normalize(glm::dvec3(worldFromEye * glm::dvec4(0, 1, 0, 0))));
  c.focalDistance = float(view_.d1);
  c.verticalFov = float(view_.fov * std::numbers::pi / 180.0);
  return c;
}

std::string shellCommand(const std::vector<std::string>& arguments) {
  std::string out;
  for (const std::string& arg : arguments) {
    if (!out.empty()) out += ' ';
    const bool plain = !arg.empty() && arg.find_first_not_of(
                                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                           "-_./:=+,@%") == std::string::npos;
    if (plain) {
      out += arg;
      continue;
    }
    out += '\'';
    for (char c : arg) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    out += '\'';
  }
  return out;
}

}  // namespace zbuf
