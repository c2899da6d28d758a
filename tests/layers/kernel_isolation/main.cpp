// Compiled for the baseline: its call of scaled() reaches kernel_v3.cpp's copy (shared.h).
#include <cstdio>

#include "tests/layers/kernel_isolation/shared.h"

namespace kernel_x86_64_v3 {
float run(float x);
}

int main(int argc, char**) {
  std::printf("%g %g\n", double(scaled(float(argc), 2.0f)), double(kernel_x86_64_v3::run(float(argc))));
}
