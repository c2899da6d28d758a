// The --json document of a render: size, view parameters, the modelview and the unshifted
// projection (column-major, 16 numbers each), the counts (summed, and per sample pass), the
// sample offsets and the redraw times. Shared by every
// subcommand that renders, so their results read the same.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/session/viewing_state.h"
#include "renderer/pipeline/counts.h"
#include "renderer/io/machine_info.h"

namespace zbuf::cli {

nlohmann::json countsJson(const Counts& counts);
nlohmann::json renderJson(const RenderRequest& prepared, const std::string& sceneName,
                          const Counts& counts, const std::string& renderer,
                          const std::vector<double>& redrawMs, const std::vector<Counts>& passCounts = {});

// What a benchmark ran on (machine_info.h): the processor, its family and the instruction
// sets that choose the kernel, the operating system's kernel and clock source.
nlohmann::json machineJson(const MachineInfo& machine);

// Writes the document, or throws std::runtime_error naming the file.
void writeJson(const std::string& path, const nlohmann::json& doc);

// Median and minimum of redraw times.
double median(std::vector<double> values);

}  // namespace zbuf::cli
