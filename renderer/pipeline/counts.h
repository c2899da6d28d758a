// Stage: pipeline. The per-render counters of contract section 4: every triangle that
// enters is counted once under the reason it was dropped, or as rasterized.
#pragma once

#include <cstdint>

namespace zbuf {

struct Counts {
  std::uint64_t input = 0;             // every triangle of the scene
  std::uint64_t degenerate3d = 0;      // zero area or non-finite, dropped on load
  std::uint64_t outside = 0;           // failed the frustum rule (mode discard)
  std::uint64_t backfacing = 0;        // clockwise in GL window coordinates
  std::uint64_t degenerate2d = 0;      // zero area after snapping (seen edge-on)
  std::uint64_t rasterized = 0;
  std::uint64_t clipped = 0;           // mode clip: triangles that were cut (each counted above too)
  std::uint64_t pieces = 0;            // mode clip: the triangles their fans emitted
  std::uint64_t fragmentsTested = 0;   // covered pixels that reached the depth test
  std::uint64_t fragmentsWritten = 0;  // of those, the ones that passed

  Counts& operator+=(const Counts& o) {
    input += o.input;
    degenerate3d += o.degenerate3d;
    outside += o.outside;
    backfacing += o.backfacing;
    degenerate2d += o.degenerate2d;
    rasterized += o.rasterized;
    clipped += o.clipped;
    pieces += o.pieces;
    fragmentsTested += o.fragmentsTested;
    fragmentsWritten += o.fragmentsWritten;
    return *this;
  }
  bool operator==(const Counts&) const = default;
};

}  // namespace zbuf
