// `zbuf animate`: a keyframed animation (docs/animation.md) rendered frame by frame.
#pragma once

#include <CLI/CLI.hpp>

namespace zbuf::cli {

// Adds the subcommand; its callback sets `exitCode`.
void addAnimateCommand(CLI::App& app, int& exitCode);

}  // namespace zbuf::cli
