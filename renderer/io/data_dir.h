// Stage: io. Where zbuf's data lives (examples/, golden/): the folder that `zbuf conform`, `zbuf golden`
// and zbuf-view read the bundled scenes and golden images from. In order:
//   1. $ZBUF_DATA_DIR, when set;
//   2. PREFIX/share/zbuf beside an installed binary (PREFIX/bin/zbuf), when it holds the data;
//   3. the source tree the binary was built from (a build folder's binary).
// Throws std::runtime_error naming the three places when none holds examples/table.sc.
#pragma once

#include <string>

namespace zbuf {

std::string dataDirectory();

}  // namespace zbuf
