// The conformance patterns (see conformance_patterns.cpp): hand-built scenes named
// "pattern:NAME", registered as scene generators so that every front end loads them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "renderer/scene/scene.h"

namespace zbuf {

struct PatternInfo {
  std::string name, description;
};
std::vector<PatternInfo> conformancePatterns();

// "pattern:NAME"; throws GeneratorError for an unknown name.
Scene makePattern(std::string_view spec);

// Registers "pattern:" with the scene generators (scene/generators.h). Call once at start-up.
void registerConformancePatterns();

}  // namespace zbuf
