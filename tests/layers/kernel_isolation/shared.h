// tests/layers/check_kernel_isolation.py's own fixture: an inline function outside any
// kernel's namespace, compiled both for x86-64-v3 (kernel_v3.cpp) and for the baseline
// (main.cpp), of which the linker keeps the first copy, kernel_v3.cpp's, for both callers.
#pragma once

[[gnu::noinline]] inline float scaled(float x, float by) { return x * by + 1.0f; }
