// `zbuf info` (what a scene file holds), `zbuf convert` (Composer ASCII <-> binary, and
// any readable scene to Composer or glTF), `zbuf generate` (a generator's scene to a file) and
// `zbuf tree` (a scene's transformation hierarchy).
#pragma once

#include <CLI/CLI.hpp>

namespace zbuf::cli {

void addInfoCommand(CLI::App& app, int& exitCode);
void addConvertCommand(CLI::App& app, int& exitCode);
void addGenerateCommand(CLI::App& app, int& exitCode);
void addTreeCommand(CLI::App& app, int& exitCode);

}  // namespace zbuf::cli
