// The CLI's scene and view options, shared by every subcommand that renders (render now;
// reference, compare and bench share them too): SCENE, --cam, --size, the sliders, the
// colour mode and the depth format, resolved into what the renderer takes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "renderer/session/viewing_state.h"

namespace zbuf::cli {

// --max-triangles and --max-file-mb: the budgets of scene/limits.h, for every command that
// loads a scene.
struct LimitOptions {
  std::uint64_t maxTriangles = kDefaultMaxTriangles;
  std::uint64_t maxFileMb = kDefaultMaxFileBytes >> 20;
  void addTo(CLI::App& app);
  void applyTo(SceneLoadSettings& settings) const;
};

struct ViewOptions {
  std::string scene;
  std::string camFile;
  std::string size = "400x300";
  std::optional<double> d1, d2, fov, rx, ry, rz, tx, ty, tz;
  std::string colors = "random";
  std::string depthFormat = "z24";
  std::string sphereRes = "32x16";
  std::string binaryLayout = "be32";
  int samples = 1;
  std::string projection = "perspective";
  std::string axonometric = "isometric";
  std::string oblique = "cavalier";
  std::string face = "xy";
  std::string frustum = "discard";
  std::string shading = "flat";
  std::string dof;                  // APERTURE,FOCUS
  std::string light;                // X,Y,Z: colour mode shaded's light direction
  std::vector<std::string> motion;  // --motion specs (animation/keyframes.h)
  std::string keys;                 // a keyframe file
  double frame = 0;
  std::optional<double> shutter;    // default: 1 with --motion (its whole interval), else 0
  LimitOptions limits;

  // sceneRequired: false for the viewer, which opens the bundled example without one.
  void addTo(CLI::App& app, bool sceneRequired = true);
  // The sliders given (--d1 ... --tz) written over v; the others left as they are.
  void applySliders(ViewParams& v) const;
  // How the scene and camera are read: --sphere-res, --binary-layout and the budgets
  // (checked: throws UsageError).
  SceneLoadSettings loadSettings() const;
};

// A scene or camera file (or generator) with the loaders the CLI has: Composer, Assimp for
// foreign meshes; legacyLayout for binary files older than 2.1 (checked: a UsageError names
// --binary-layout).
LoadedSource loadAnySource(const std::string& name, const std::string& legacyLayout, const LimitOptions& limits);

// --shard K/N: 1 <= K <= N; throws UsageError naming --shard.
std::pair<int, int> parseShard(const std::string& text);

// "AxB" as two positive whole numbers; `what` names the option in the message.
std::pair<int, int> parseDims(const std::string& text, const std::string& what);

// The options as a viewing state (session/viewing_state.h), loaded and checked: the one
// type every front end drives. Throws UsageError for a bad option value, SceneError for a
// bad scene, ViewError for a bad view.
ViewingState makeViewingState(const ViewOptions& options);

// makeViewingState(options).request(): everything a render needs.
RenderRequest prepare(const ViewOptions& options);

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace zbuf::cli
