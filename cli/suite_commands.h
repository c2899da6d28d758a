// `zbuf suite add` (write a case file from a view given as `zbuf render` takes it) and
// `zbuf suite check` (validate a suite, naming the file and place of every mistake).
#pragma once

#include <CLI/CLI.hpp>

namespace zbuf::cli {

void addSuiteCommand(CLI::App& app, int& exitCode);

}  // namespace zbuf::cli
