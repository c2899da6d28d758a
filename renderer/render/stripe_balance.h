// Stage: render, the plan of the multi-thread raster's stripes. In: where the last pass's
// stripes started and the work each held; out: where the next pass's should start so that
// each holds about the same.
//
// Why: with stripes of equal rows, a scene that fills some rows more than others gives one
// thread more to draw. W1's triangles crowd the middle rows: of four stripes of 75 rows the
// middle two held 47,000 and 49,000 of 110,000 fragments, so one thread drew one of them while
// the other drew the rest and then the last stripe, out of the first thread's cache. A still
// view (a Redraw pressed again, a benchmark) draws the same rows every time, so the last
// pass's work says where the next one's is; a changed view is planned from the one before it
// and set right by the redraw after.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace zbuf {

// A stripe's work as the balance weighs it: its covered pixels, and eight more for each
// triangle record in its bins (a rough price of a record's own part of the raster, its row
// loop and set-up, in covered pixels; most of what a stripe of tiny triangles spends). Counts,
// not the stripes' times: the plan is then the same from run to run, and a stripe whose thread
// was preempted is not taken for a heavy one.
constexpr std::uint64_t kRecordWeightInFragments = 8;

// The starts (0 first, the height last, increasing) of as many stripes as `starts` has, so
// that each holds about the same share of `work`, taken as spread evenly over each old stripe's
// rows; every stripe at least minRows rows where the height allows. `starts` back unchanged
// where there is nothing to go by (no work, or a value not finite or negative).
std::vector<int> balancedStripeStarts(std::span<const int> starts, std::span<const double> work, int minRows);

}  // namespace zbuf
