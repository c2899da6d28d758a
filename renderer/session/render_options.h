// Stage: session (beside viewing_state.h). `zbuf render`'s scene and view options: text in
// (a command line's arguments, a suite case's "view", the viewer's command line), checked
// values out, applied to a ViewingState. Every front end reads them through this one table,
// so an option means the same in `zbuf render`, in a suite case and in zbuf-view, and a
// picture's command line (renderArguments, below) reads back to the same picture.
// The binding to CLI11 is session/render_options_cli11.h; this file needs no CLI library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "renderer/session/viewing_state.h"

namespace zbuf {

// A bad option value or a bad combination: "--size: expected WIDTHxHEIGHT such as 400x300,
// found '4x'". The command line reports it and exits 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The same, placed: `argument` is the index, in the list parsed, of the argument at fault.
struct RenderArgumentError : UsageError {
  RenderArgumentError(std::size_t argument, const std::string& message) : UsageError(message), argument(argument) {}
  std::size_t argument;
};

// --max-triangles and --max-file-mb: the budgets of scene/limits.h, for every command that
// loads a scene.
struct LimitOptions {
  std::uint64_t maxTriangles = kDefaultMaxTriangles;
  std::uint64_t maxFileMb = kDefaultMaxFileBytes >> 20;
  void applyTo(SceneLoadSettings& settings) const;
};

// The options as parsed: every value already checked on its own (a name from its table, a
// number in range); what needs two options or the scene is checked by check() and applyTo().
struct RenderOptions {
  std::string scene;    // a file or a generator spec
  std::string camFile;  // --cam
  int width = 400, height = 300;
  std::optional<double> d1, d2, fov, rx, ry, rz, tx, ty, tz;  // the sliders given
  ColorMode colorMode = ColorMode::Random;
  std::optional<glm::vec3> light;
  DepthFormat depthFormat = DepthFormat::Z24;
  int samples = 1;
  ProjectionParams projection;  // --projection, --axonometric, --oblique, --face
  FrustumMode frustumMode = FrustumMode::Discard;
  Shading shading = Shading::Flat;
  std::optional<DepthOfField> dof;
  std::vector<std::string> motion;  // --motion specs (animation/keyframes.h), in order
  std::string keys;                 // --keys: a keyframe file
  double frame = 0;
  std::optional<double> shutter;  // default: 1 with --motion (its whole interval), else 0
  int sphereSlices = 32, sphereStacks = 16;
  std::string binaryLayout = "be32";
  LimitOptions limits;

  // The rules between options that need no file: --motion or --keys, not both; --frame and
  // --shutter only with one of them. Throws UsageError.
  void check() const;
  // What moves (--motion, or --keys read now), and the arguments that give it; null when
  // nothing does. Throws UsageError, AnimationError or SceneError for a bad spec or file.
  std::shared_ptr<const Animation> animation() const;
  std::vector<std::string> animationArguments() const;
  // How the scene and camera are read: --sphere-res, --binary-layout and the budgets.
  SceneLoadSettings loadSettings() const;
  // The sliders given (--d1 ... --tz) written over v; the others left as they are.
  void applySliders(ViewParams& v) const;
  // True when any of --d1 ... --tz is given (zbuf-view fits a scene without a camera otherwise).
  bool givesSliders() const;

  // Makes `state`, which holds the scene and camera to draw, draw what `zbuf render` with
  // these options draws: the canvas and modes, the sliders from the camera's view (as at a
  // load) with the given ones over them, the light, the lens, what moves and the time.
  // Throws UsageError, ViewError or AnimationError; the state may then be partly changed.
  void applyTo(ViewingState& state) const;
};

// One of `zbuf render`'s options: its name, its help, how its value is read into RenderOptions
// (throws UsageError naming the option) and, for the help, its default.
struct RenderOptionSpec {
  std::string name;  // "--d1"; "SCENE" for the positional argument
  std::string help;
  void (*set)(RenderOptions&, const std::string& value);
  std::string defaultText;  // empty: no default shown
  bool repeatable = false;  // --motion: each value adds one
  bool limit = false;       // --max-triangles, --max-file-mb: also on commands that only load
  std::string valueName;  // what the help shows for the value: NUMBER, WxH, FILE, ...
};

// Every view option, in the order the help lists them, SCENE first.
const std::vector<RenderOptionSpec>& renderOptionSpecs();

// SCENE, then options as "--x V" or "--x=V", as a suite case's "view" or a copied command line
// holds them. Throws RenderArgumentError naming the argument: an unknown option, a value
// missing or wrong, an option given twice that takes one value.
RenderOptions parseRenderArguments(const std::vector<std::string>& arguments);

// The scene and camera loaded and the options applied: the one state every front end drives.
// Throws UsageError for a bad option value, SceneError for a bad scene, ViewError for a bad view.
ViewingState makeViewingState(const RenderOptions& options);

// The `zbuf render` arguments (without "zbuf render") that reproduce state.request()'s picture
// exactly, every slider as its shortest round-trip decimal: what parseRenderArguments reads
// back to the same state, and the viewer's "Copy command line".
std::vector<std::string> renderArguments(const ViewingState& state);

// makeViewingState(options).request(): everything a render needs.
RenderRequest prepare(const RenderOptions& options);

// "AxB" as two whole numbers; `what` is the message's start ("--size: expected WIDTHxHEIGHT").
std::pair<int, int> parseDims(const std::string& text, const std::string& what);

}  // namespace zbuf
