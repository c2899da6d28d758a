// Stage: harness, joining shards. In: the --out folders of the shards of one run (each with
// its manifest, harness/run_manifest.h, and results.json); out: one result in suite order, as
// the unsharded run would have given it, and the shards' pictures copied beside it, so that the
// merged report opens after the shards' folders are gone. Shards that do not make one complete
// run are refused before anything is written, every problem named with its folder.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "harness/conformance_run.h"
#include "harness/run_manifest.h"

namespace zbuf {

struct MergedShards {
  RunManifest manifest;  // kind "merge": what the shards were asked, and their folders
  ConformResult result;
  // Where each outcome's pictures are: (shard folder, case folder within it).
  std::vector<std::pair<std::string, std::string>> pictureFolders;
};

// Throws ManifestError, one line per problem, when the shards are not one run's: a folder
// without a manifest or results, a run that did not finish or whose results changed after it
// finished, a merge given as a shard, shards of different suites (by content), filters, shard
// counts, slicing, drivers, candidates or builds, a shard given twice, a shard missing, results
// that do not hold what their shard holds, or `outDir` being one of the shards.
MergedShards readShards(const std::vector<std::string>& shardDirs, const std::string& outDir);

// Copies every outcome's pictures from its shard into `outDir` (regular files only: a shard's
// links are not followed). Returns how many files were copied.
std::size_t copyShardPictures(const MergedShards& shards, const std::string& outDir);

}  // namespace zbuf
