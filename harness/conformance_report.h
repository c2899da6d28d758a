// The conformance run's outputs: results.json (what --merge reads back), the HTML report
// that opens from disk, JUnit XML for CI systems, and the summary table for a terminal.
#pragma once

#include <string>
#include <vector>

#include "harness/baseline.h"
#include "harness/conformance_run.h"

namespace zbuf {

// Per renderer judged by commands (candidates): comparisons passed and the times per case.
struct CandidateSummary {
  std::string label;
  std::size_t comparisons, passed;
  double totalSeconds, medianSeconds;
  std::vector<double> times;
};
std::vector<CandidateSummary> candidateSummaries(const ConformResult& result);

// Text for HTML and XML: made printable (renderer/scene/printable.h), then & < > " escaped.
std::string escapeMarkup(const std::string& text);

void writeResultsJson(const ConformResult& result, const std::string& outDir);
// Reads a run's results.json, which may come from anywhere (a shard, a baseline): throws
// std::runtime_error naming the file for one that is not a regular file, too large, or not
// results (a field missing or of the wrong type, a folder or picture outside the case's folder).
// The outcomes' folders are relative to `runDir`, as written.
ConformResult readResultsJson(const std::string& runDir);
// The same for a results file of any name (a CI artifact).
ConformResult readResultsFile(const std::string& path);
// Its two steps, for a caller that needs the bytes too (a merge checks their fingerprint):
// the bytes, read only from a regular file of at most kResultsMaxBytes (throws naming it),
// and the results they hold (throws naming `path`).
// results.json of the bundled suite is under a megabyte; a far larger one is not ours.
constexpr std::size_t kResultsMaxBytes = std::size_t(256) << 20;
std::string readResultsText(const std::string& path);
ConformResult parseResults(const std::string& text, const std::string& path);

// With a baseline (harness/baseline.h), the report opens with what changed since it.
void writeHtmlReport(const ConformResult& result, const std::string& outDir, const BaselineDiff* baseline = nullptr);
void writeJunit(const ConformResult& result, const std::string& path);
std::string summaryTable(const ConformResult& result);

}  // namespace zbuf
