// `zbuf info` (what a scene file holds), `zbuf convert` (Composer ASCII <-> binary, and
// any readable scene to Composer) and `zbuf generate` (a generator's scene to Composer).
#pragma once

#include <CLI/CLI.hpp>

namespace zbuf::cli {

void addInfoCommand(CLI::App& app, int& exitCode);
void addConvertCommand(CLI::App& app, int& exitCode);
void addGenerateCommand(CLI::App& app, int& exitCode);

}  // namespace zbuf::cli
