// Stage: harness, the candidate's sandbox (zbuf conform --sandbox). In: what the machine has
// (bubblewrap, util-linux's prlimit) and the run's limits; out: the words put before a
// candidate's /bin/sh command line, and what the run says it gives and lacks. Nothing here
// runs a candidate (conformance_run.cpp does).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace zbuf {

struct SandboxRequest {
  std::uint64_t memoryBytes = std::uint64_t(4) << 30;  // address space of each process
  double cpuSeconds = 300;                              // processor time of each process
  std::vector<std::string> hidden;                      // folders shown to the candidate empty
};

struct Sandbox {
  SandboxRequest request;
  bool bubblewrap = false;  // bwrap made its namespaces here
  bool limits = false;      // prlimit is here
  // One line each: what the candidate is given, and what it is not for want of a tool.
  std::vector<std::string> gives, lacks;

  // The argument vector that runs `argv` (/bin/sh -c ...) inside, in `work` (the candidate's
  // scratch folder, the one it may write). `programFolder`, when not empty, is the folder of
  // the candidate's own program, shown to it read-only even where it would be hidden (under
  // /tmp, say): a student's renderer may read the files it came with.
  std::vector<std::string> wrap(const std::vector<std::string>& argv, const std::string& work,
                                const std::string& programFolder = "") const;
  // A candidate killed by signal N inside bubblewrap is reported by it as the status 128 + N.
  bool reportsSignalsAsStatus() const { return bubblewrap; }
};

// Finds what this machine gives (it runs bwrap and prlimit once each, briefly).
Sandbox makeSandbox(const SandboxRequest& request);

}  // namespace zbuf
