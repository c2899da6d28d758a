// `zbuf reference` (render with OSMesa), `zbuf compare` (two renders, pixel by pixel) and
// `zbuf conform` (the conformance run, its report, shards and merges) and `zbuf golden`.
#pragma once

#include <CLI/CLI.hpp>

namespace zbuf::cli {

void addReferenceCommand(CLI::App& app, int& exitCode);
void addCompareCommand(CLI::App& app, int& exitCode);
void addConformCommand(CLI::App& app, int& exitCode);
void addHistoryCommand(CLI::App& app, int& exitCode);  // zbuf history FILE [--html DIR]
void addGoldenCommand(CLI::App& app, int& exitCode);

}  // namespace zbuf::cli
