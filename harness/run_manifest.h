// Stage: harness, what a conformance run was asked and whether it finished. In: the run's
// options and suites; out: run.json in its --out folder, written before the run starts
// (finished: false) and again once its results are on disk (finished: true, with their hash).
// A merge checks its shards against each other by their manifests (harness/shard_merge.h), and
// a run refuses an --out folder that holds another run's results by the manifest it finds there.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/suite.h"

namespace zbuf {

constexpr const char* kManifestFile = "run.json";
constexpr int kManifestFormatVersion = 1;  // "zbuf-run" in run.json

// A manifest that cannot be read, a folder a run may not write to, shards that do not make one
// run: the message names the folder.
struct ManifestError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A suite as its bytes: two suites with the same fingerprint hold the same cases, scenes and
// cameras. Not a cryptographic hash: a shard folder is untrusted and can write any fingerprint
// it likes, so the hash only tells honest runs of different suites apart (FNV-1a, 64 bits).
struct SuiteFingerprint {
  std::string path, name;
  std::string hash;        // 16 hex digits
  std::size_t files = 0;   // how many files went into it
};
SuiteFingerprint fingerprintSuite(const Suite& suite);
// FNV-1a over bytes, or over a file's bytes (16 hex digits; throws when it cannot be read).
std::string fingerprintBytes(const std::string& bytes);
std::string fingerprintFile(const std::string& path);

struct RunManifest {
  std::string kind = "run";  // "run", or "merge" for the output of --merge
  std::vector<SuiteFingerprint> suites;
  std::string filter = "*";
  int shardIndex = 1, shardCount = 1;
  std::string shardBy = "cases";       // or "candidates"
  std::vector<std::string> drivers;    // in the run's order
  // Every candidate's label, in roster order (the whole roster, before --shard-by candidates
  // slices it), and a fingerprint of the labels and commands together.
  std::vector<std::string> candidates;
  std::string candidatesHash;
  std::vector<std::string> shardCandidates;  // --shard-by candidates: this shard's labels
  std::size_t matching = 0;  // cases the filter matches over the suites, before sharding
  std::string version, commit, host, started;
  long long pid = 0;
  bool finished = false;
  std::string resultsHash;  // fingerprintFile of results.json as this run wrote it
  std::vector<std::string> mergedFrom;  // a merge: its shard folders, in shard order

  // "bundled (filter 'fill/*', llvmpipe and softpipe)": what was asked, the shard aside.
  std::string request() const;
  // "shard 2/4 of bundled (filter 'fill/*', llvmpipe and softpipe)".
  std::string describe() const;
};

void writeManifest(const RunManifest& manifest, const std::string& outDir);
// Throws ManifestError ("DIR/run.json: ...") when there is none, it is not a regular file, or
// it does not read as a manifest; every field is checked for its type.
RunManifest readManifest(const std::string& dir);

// Two manifests that ask the same thing: same kind, suites (by fingerprint), filter, shard
// count, slicing, drivers and candidates. Not compared: the shard index, times, hosts, builds.
bool sameRequest(const RunManifest& a, const RunManifest& b);

// Holds an --out folder for one run: an exclusive flock on DIR/.zbuf-lock, released when the
// run's process ends (however it ends), so a killed run leaves no stale lock.
class OutFolderLock {
 public:
  OutFolderLock() = default;
  OutFolderLock(const OutFolderLock&) = delete;
  OutFolderLock& operator=(const OutFolderLock&) = delete;
  ~OutFolderLock();
  int fd = -1;
};

// Makes `dir` ready for the run that `ours` describes, or throws ManifestError saying why not:
//   - another zbuf conform is writing to it now (always refused, --force or not);
//   - it holds the results of a run that asked something else (another shard, suite, filter,
//     roster...), or results without a manifest, unless `force`. Two plain runs of zbuf itself
//     (one shard, no candidates) replace each other's results, as rerunning a build does.
// On success the lock is held, the old results.json is gone and `ours` is written unfinished.
// Returns a note when it replaced an earlier run's results ("" when the folder held none).
std::string claimOutFolder(const std::string& dir, const RunManifest& ours, bool force, OutFolderLock& lock);

// The run's results are written: records that it finished, with results.json's fingerprint.
void finishManifest(RunManifest& manifest, const std::string& outDir);

// "2026-12-23T18:40:00Z" now, and this machine's host name.
std::string utcNow();
std::string hostName();

}  // namespace zbuf
