// Stage: harness, grading. In: a conformance run's result (harness/conformance_run.h) with its
// candidates' verdicts and its cases' weights; out: a score per candidate and case, and the
// files a course takes them in: Gradescope's autograder results.json and a CSV of scores.
// Nothing is rendered or judged here: a case is worth its weight when every comparison of it
// passed, nothing otherwise (docs/grading.md).
#pragma once

#include <string>
#include <vector>

#include "harness/conformance_run.h"

namespace zbuf {

struct CaseScore {
  std::string caseName, visibility;
  double score = 0, maxScore = 1, seconds = 0;
  bool passed = false;
  // One line per comparison ("PASS against llvmpipe", "FAIL against llvmpipe: ..."), or why the
  // case was not judged; every byte of it is printable (renderer/scene/printable.h).
  std::string output;
};

struct CandidateScore {
  std::string label;
  std::vector<CaseScore> cases;  // every case of the run, in its order
  double score = 0, maxScore = 0, seconds = 0;
  std::size_t passed = 0;
};

// Every candidate of the result, in the order they were run, scored over every case of the
// run: a case with no outcome for a candidate (it could not be drawn) scores 0, with the reason.
std::vector<CandidateScore> scoreCandidates(const ConformResult& result);

// Gradescope's autograder results.json for one candidate (one submission): a test per case
// with its score, max_score, status, output and visibility; the total score.
std::string gradescopeJson(const CandidateScore& candidate);

// One row per candidate, one column per case, then the total and the most it could be. Every
// field is quoted; a field that a spreadsheet would take for a formula (=, +, -, @ first) is
// written with a ' before it, since labels and case names are not the grader's to trust.
std::string scoresCsv(const std::vector<CandidateScore>& candidates);

// `--gradescope PATH` for these labels: PATH itself for one candidate; with several, PATH must
// hold "{label}", replaced by each label made safe for a file name. Throws std::invalid_argument
// when PATH has no "{label}" for several, or two labels would name the same file.
std::vector<std::string> gradescopePaths(const std::string& pattern, const std::vector<std::string>& labels);

}  // namespace zbuf
