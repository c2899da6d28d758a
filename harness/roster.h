// Stage: harness, the candidates of a run. In: a roster file, one candidate a line (a label,
// then the command); out: the candidates (harness/conformance_run.h). A roster is a grader's
// file of students' commands: every byte is data, and a mistake is reported as FILE:LINE:COL.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "harness/conformance_run.h"

namespace zbuf {

struct RosterError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// `LABEL COMMAND...` a line; blank lines and lines whose first non-blank is '#' are skipped;
// a line may end in CR LF. Throws RosterError at the first mistake: no command after the
// label, a label used twice, a NUL byte, a file that is not there or is larger than 16 MiB.
std::vector<Candidate> readRoster(const std::string& path);

// The k-th of n slices of the candidates (k from 1), as --shard slices cases: every n-th one.
std::vector<Candidate> shardCandidates(const std::vector<Candidate>& all, int k, int n);

}  // namespace zbuf
