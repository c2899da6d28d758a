// Stage: scene. Built-in scenes that need no file, named on the command line:
//   random:N[:seed=S][:size=X]  N triangles; triangle t's centre is uniform in [-1, 1]^3 and
//                               each vertex is the centre plus size * (a point uniform in
//                               [-1, 1]^3); size defaults to 0.1, seed to 1. Roughly half face
//                               away from the observer.
//   sphere:SLICESxSTACKS        a closed unit sphere, tessellated as triangulate.h documents
//   grid:NxM                    a flat grid of N x M squares on [-1, 1]^2 at z = 0, each cut
//                               into (a, b, c), (a, c, d), all facing +z
// The numbers come from SplitMix64, so every platform draws the same scene.
// Layers above the scene may add generators of their own under a prefix (the conformance
// patterns, "pattern:NAME", are built with the view package, which the scene must not use).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "renderer/scene/limits.h"
#include "renderer/scene/scene.h"
#include "renderer/scene/scene_graph.h"

namespace zbuf {

struct GeneratorError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// True when `spec` names a generator (it starts with "random:", "sphere:", "grid:" or a
// registered prefix).
bool isGeneratorSpec(std::string_view spec);

// A generator registered under `prefix` (which ends with ':') gets the whole spec and the
// triangle budget and throws GeneratorError for what it cannot make. Register before any
// thread loads a scene; a second registration of a prefix replaces the first.
using SceneGenerator = std::function<Scene(std::string_view spec, std::uint64_t maxTriangles)>;
void registerSceneGenerator(const std::string& prefix, SceneGenerator generator);

// Throws GeneratorError with a one-line message for a malformed spec or one that asks for
// more than maxTriangles (checked before anything is allocated).
Scene generateScene(std::string_view spec, std::uint64_t maxTriangles = kDefaultMaxTriangles);

// The generator's scene as a hierarchy: arm:... is built as one (a robot arm whose joints
// are nodes: arm:turn=T,shoulder=S,elbow=E,wrist=W,slices=N, angles in degrees); every
// other generator gives its flat hierarchy (graphFromScene). generateScene(spec) is the
// flattened graph's scene.
SceneGraph generateGraph(std::string_view spec, std::uint64_t maxTriangles = kDefaultMaxTriangles);

}  // namespace zbuf
