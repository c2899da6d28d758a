// Stage: harness, results kept over time. In: a finished conformance run (its manifest and
// result) or a benchmark's timings; out: rows appended to an SQLite file (--history), and a
// trend page drawn from it: conformance per family over commits, each workload's time and
// its ratio to llvmpipe over commits, and the commits where something changed beyond the
// noise. SQLite through its C library: one file a CI job can keep as an artifact, appended to
// safely by runs that finish at once.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "harness/conformance_run.h"
#include "harness/run_manifest.h"
#include "renderer/io/machine_info.h"

namespace zbuf {

struct HistoryError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What every recorded run carries: the build and the machine.
struct RunStamp {
  std::string commit, version, time;  // time: utcNow()
  MachineInfo machine;
};
RunStamp stampNow();  // this build (renderer/io/build_info.h), now, this machine

// One workload's timings in a `zbuf bench` run; referenceMedianMs < 0 when llvmpipe was not timed.
struct BenchTiming {
  std::string workload;
  double medianMs = 0, minMs = 0, referenceMedianMs = -1;
};

// Append a run; the file (and its tables) is made when absent. Throws HistoryError naming the
// file when it cannot be opened or written, or is not a zbuf history.
void recordConformance(const std::string& file, const RunStamp& stamp, const RunManifest& manifest,
                       const ConformResult& result);
void recordBench(const std::string& file, const RunStamp& stamp, const std::vector<BenchTiming>& timings);

// What the file holds, read back (in the order recorded).
struct HistoryRun {
  long long id = 0;
  std::string kind;  // "conform" or "bench"
  RunStamp stamp;
  std::string request;  // a conformance run's RunManifest::describe(), "" for a bench run
};
struct FamilyCount {
  long long run = 0;
  std::string family;
  int passed = 0, cases = 0;
};
struct WorkloadPoint {
  long long run = 0;
  BenchTiming timing;
};
// A commit where something moved beyond the noise: a family's passing cases, or a workload's
// time (its ratio to llvmpipe when both were timed, which the machine's own noise moves less).
struct TrendChange {
  long long run = 0;
  std::string commit, what;  // what: "W1: 31% slower (ratio to llvmpipe 0.52 -> 0.68)"
  bool worse = false;
};
struct HistoryTrend {
  std::vector<HistoryRun> runs;
  std::vector<FamilyCount> families;
  std::vector<WorkloadPoint> workloads;
  std::vector<TrendChange> changes;
};
HistoryTrend readTrend(const std::string& file);

// How many case rows (one per case, renderer and run) the file holds for `caseName`.
std::size_t historyCaseRows(const std::string& file, const std::string& caseName);

// The trend page: DIR/index.html, its charts inline SVG (nothing to fetch, and it opens from disk).
void writeTrendPage(const HistoryTrend& trend, const std::string& dir);
// For the terminal: the runs, then the changes.
std::string trendSummary(const HistoryTrend& trend);

}  // namespace zbuf
