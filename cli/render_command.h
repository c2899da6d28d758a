// `zbuf render`: the software renderer from the command line.
#pragma once

#include <CLI/CLI.hpp>

namespace zbuf::cli {

// Adds the subcommand; its callback sets `exitCode`.
void addRenderCommand(CLI::App& app, int& exitCode);

}  // namespace zbuf::cli
