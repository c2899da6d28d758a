// Stage: scene. The budgets that bound the work any input can cause, checked before the
// memory is allocated, and the one wording of each message's hint, so that a user who hits
// a limit reads what to change. docs/reliability.md says how they were chosen.
#pragma once

#include <cstdint>
#include <string>

namespace zbuf {

// The largest scene or camera file read (a 1 GiB binary file holds ~24 million triangles).
constexpr std::uint64_t kDefaultMaxFileBytes = std::uint64_t(1) << 30;

// The most triangles a scene may become, from a generator, spheres or polygons: about 1.1 GB
// of triangle soup and per-triangle state at ~110 bytes a triangle.
constexpr std::uint64_t kDefaultMaxTriangles = 10'000'000;

inline std::string fileLimitHint(std::uint64_t maxBytes) {
  return "the limit is " + std::to_string(maxBytes >> 20) + " MiB (--max-file-mb raises it)";
}

inline std::string triangleBudgetHint(std::uint64_t maxTriangles) {
  return "the budget of " + std::to_string(maxTriangles) + " triangles (--max-triangles raises it)";
}

}  // namespace zbuf
