// For the fuzz targets (tests/fuzz/README.md): a broken property aborts, so libFuzzer keeps
// the input and the replay fails.
#pragma once

#include <cstdlib>

namespace zbuf::fuzz {

inline void require(bool ok) {
  if (!ok) std::abort();
}

}  // namespace zbuf::fuzz
