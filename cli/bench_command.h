// `zbuf bench`: redraw timings of the documented workloads, with OSMesa llvmpipe beside
// them in the same run (--reference) and the ratio.
#pragma once

#include <CLI/CLI.hpp>

namespace zbuf::cli {

void addBenchCommand(CLI::App& app, int& exitCode);

}  // namespace zbuf::cli
