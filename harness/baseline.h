// Stage: harness, a run against an earlier one. In: the results of a baseline run (a previous
// --out, read as untrusted data) and of this run; out: what changed, case by case, as piglit's
// summary of two runs gives it: still passing, still failing, regressed, fixed, new or gone.
// `zbuf conform --baseline` prints it first, opens the report with it, and exits 1 on
// regressions (and, asked with --strict, on any failure).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "harness/conformance_run.h"

namespace zbuf {

enum class Change { Regressed, Fixed, New, Gone, StillFailing, StillPassing };
const char* toString(Change change);  // "regressed", "still failing", ...

// One case as judged for one renderer ("zbuf", or a candidate's label): it passed when it was
// drawn and every one of its comparisons passed; it failed when one did not, or the case could
// not be drawn at all (one of the run's errors names it).
struct CaseChange {
  std::string caseName, renderer;
  Change change = Change::StillPassing;
  std::string was, now;  // "PASS", or the first failing comparison's verdict ("" where absent)
};

struct BaselineDiff {
  std::string source;       // the folder or file given
  std::string description;  // what the baseline was: its manifest's run, commit and time, when it has one
  std::vector<CaseChange> changes;  // regressions first, then fixed, new, gone, still failing, still passing
  std::size_t count(Change c) const;
  // "2 regressed, 1 fixed, 1 new, 0 gone, 3 still failing, 70 still passing".
  std::string counts() const;
};

// Each (case, renderer) a run judged, in the run's order: passed when it was drawn and every
// comparison passed; failed, with the first failing verdict or the error, when not. A case with
// neither comparisons nor an error (all its drivers left out) is not listed.
struct CaseVerdict {
  std::string caseName, renderer;
  bool passed = true;
  std::string text = "PASS";
  std::size_t comparisons = 0;
};
std::vector<CaseVerdict> caseVerdicts(const ConformResult& result);

// `inScope(name)`: whether this run would have run a case of that name (its filter matches it and
// it is in the run's shard): a baseline case out of scope is not "gone", only not compared.
BaselineDiff compareRuns(const ConformResult& baseline, const ConformResult& now,
                         const std::function<bool(const std::string&)>& inScope);

// A baseline as `--baseline` takes it: a previous --out folder, or its results.json (any name).
// Throws std::runtime_error naming the file when it does not read (harness/conformance_report.h).
ConformResult readBaseline(const std::string& path, std::string& description);

// For the terminal: the counts, then every regressed, fixed, new and gone case on a line.
std::string baselineSummary(const BaselineDiff& diff);

}  // namespace zbuf
