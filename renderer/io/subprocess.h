// Stage: io. One way to run another program: an argument vector in (built before anything
// starts), the child's exit, its time and its captured output out. Used by the candidate
// runner and the reference children of the conformance run and by the Assimp sandbox.
//
// The child is always a new program (posix_spawn, which execs at once): a bare fork of a
// process that has threads copies locks that no thread of the child will ever release (an
// allocator's, OpenEXR's thread pool's), and the child hangs. It runs in a process group of
// its own (unless asked otherwise), so that a time limit stops whatever it started too; its standard input is
// /dev/null, and its output is read through pipes into memory or a file, up to a cap, so a
// child that prints without end neither fills the disk nor blocks on a full pipe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <sys/types.h>

namespace zbuf {

struct SpawnOptions {
  // argv[0] is the program: a path (run as it is) or a bare name (looked up on PATH).
  std::vector<std::string> argv;
  // Wall-clock limit in seconds; 0: none. Past it the child's whole group is killed.
  double timeoutSeconds = 0;
  // Where standard output and standard error go: kept in memory (the result's output and
  // errors) unless a log file is named, which then receives both, in the order written.
  std::string logFile;
  std::size_t outputCap = std::size_t(1) << 20;  // bytes kept of each stream (or of the log)
  // Past the cap, keep the stream's last quarter of the cap too, after a line that says how
  // many bytes were cut there: for a log a person reads, whose end says why the child failed.
  // Off: the first outputCap bytes only (a result read as data).
  bool keepHeadAndTail = false;
  // Called about ten times a second while the child runs; false stops it (a memory cap).
  std::function<bool(pid_t)> keepGoing;
  // The child's working folder; empty: this process's.
  std::string workingDirectory;
  // A process group of its own, so that the time limit stops what it started too and what it
  // left running is stopped when it exits (a candidate). Off: it stays in this process's
  // group, and a Ctrl+C at the terminal reaches it as it reaches this process (a helper).
  bool ownGroup = true;
};

struct SpawnResult {
  enum class End { Exited, Signalled, TimedOut, Stopped, NotStarted };
  End end = End::NotStarted;
  int exitCode = -1;  // End::Exited
  int signal = 0;     // End::Signalled
  double seconds = 0;
  std::string output, errors;  // in memory, each at most outputCap bytes
  std::uint64_t outputBytes = 0, errorBytes = 0;  // what the child wrote, kept or not
  bool truncated = false;                          // some of it was past the cap
  std::string startError;                          // End::NotStarted: why

  bool succeeded() const { return end == End::Exited && exitCode == 0; }
  // "exit status 3", "killed by signal 11 (Segmentation fault)", "stopped after the 300 s
  // time limit", "stopped", "not started: ...".
  std::string describe() const;
};

// Runs the child to its end. Never throws for the child's behaviour; a child that cannot be
// started is End::NotStarted. The log file, when named, is created (truncated) by the parent.
SpawnResult runProcess(const SpawnOptions& options);

// The same watch over a child started otherwise (the Assimp sandbox's forked last resort):
// `outputFd` (closed here) is read into the result's output, the limits apply, and it is reaped.
SpawnResult watchProcess(pid_t pid, int outputFd, const SpawnOptions& options);

// Makes this process the reaper of its descendants' orphans (PR_SET_CHILD_SUBREAPER): a
// grandchild whose parent exits, even one that left the process group in a session of its
// own (setsid), becomes this process's child instead of init's, where killDescendants finds it.
// Returns false where the kernel has no such thing.
bool becomeSubreaper();

// Kills every process descended from this one (its children, theirs, and the orphans it
// adopted as a subreaper) and reaps its children; returns how many it killed. Only for a
// caller that knows none of them should be running: after an untrusted child has exited, with
// no other child of this process at work (the conformance run between two candidates).
std::size_t killDescendants();

// This program's own path (/proc/self/exe), for a program that runs itself in a worker mode.
std::string currentExecutable();

}  // namespace zbuf
