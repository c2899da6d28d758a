// Compiled with -march=x86-64-v3 and linked first (tests/CMakeLists.txt): see shared.h.
#include "tests/layers/kernel_isolation/shared.h"

namespace kernel_x86_64_v3 {
float run(float x) { return scaled(x, 3.0f); }
}  // namespace kernel_x86_64_v3
