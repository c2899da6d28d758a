// What the program was built from: its version and git commit (written at each build by
// cmake/ZbufBuildInfo.cmake). A run's manifest and history record them, so that shards built
// from different commits are not merged as one run, and a trend names its commits.
#pragma once

namespace zbuf {

const char* buildVersion();  // "0.1.0"
// The full commit hash, with "-dirty" when tracked files differed from it at build time;
// "unknown" when built outside a git checkout.
const char* buildCommit();

}  // namespace zbuf
