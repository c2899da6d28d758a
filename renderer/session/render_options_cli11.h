// Stage: session, the command-line edge. The table of render_options.h given to CLI11, so that
// `zbuf render`, every other command that renders and zbuf-view take the same options with the
// same help, and read each value through the same setter (its mistakes thrown as UsageError,
// out of CLI::App::parse).
#pragma once

#include <CLI/CLI.hpp>

#include "renderer/session/render_options.h"

namespace zbuf {

// Every view option, read into `options`; SCENE required unless sceneRequired is false (the
// viewer opens the bundled example without one).
void addRenderOptions(CLI::App& app, RenderOptions& options, bool sceneRequired = true);

// --max-triangles and --max-file-mb alone, for a command that loads a scene without drawing it.
void addLimitOptions(CLI::App& app, LimitOptions& limits);

}  // namespace zbuf
