// Options that only the zbuf command's subcommands take (the view options are the library's:
// renderer/session/render_options.h).
#pragma once

#include <string>
#include <utility>

#include "renderer/scene/load_scene.h"
#include "renderer/session/render_options.h"

namespace zbuf::cli {

// --shard K/N: 1 <= K <= N; throws UsageError naming --shard.
std::pair<int, int> parseShard(const std::string& text);

// A scene or camera file (or generator) with the loaders the CLI has: Composer, Assimp for
// foreign meshes; legacyLayout for binary files older than 2.1 (checked: a UsageError names
// --binary-layout).
LoadedSource loadAnySource(const std::string& name, const std::string& legacyLayout, const LimitOptions& limits);

}  // namespace zbuf::cli
