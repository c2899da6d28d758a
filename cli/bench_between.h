// `zbuf bench --between`: what runs between two of zbuf's redraws, on every core, so that each
// redraw meets the state another program's work leaves behind. Why: with `--reference`
// llvmpipe's frame comes between, and zbuf's redraw takes a quarter to a third longer after it
// than back to back; these separate the causes, run after run, without llvmpipe's own fast and
// slow modes.
// - caches: 64 MB written, so that the data caches hold none of zbuf's lines;
// - branches: a few milliseconds of branches on pseudo-random outcomes, so that the branch
//   predictor has forgotten zbuf's (redrawn back to back, the same frame's per-triangle
//   branches are learnt by heart, which no Redraw after a change of view, and no frame
//   after another program's, finds).
#pragma once

#include <string>

namespace zbuf::cli {

enum class Between { Nothing, Caches, Branches };

// "nothing", "caches" or "branches"; anything else throws UsageError naming --between.
Between parseBetween(const std::string& name);
const char* betweenName(Between b);
// What the output says runs between the redraws.
std::string describeBetween(Between b);

// Makes the 64 MB that `caches` writes resident now, so that no workload's peak counts them.
void prepareBetween(Between b);
// The work, on as many threads as the machine has cores (the caller one of them), joined.
void runBetween(Between b);

}  // namespace zbuf::cli
