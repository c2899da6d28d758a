// Stage: pipeline, shared by the vertex stage, the setup and the raster. In: the address of a
// line that a loop will read or write soon; out, nothing but the line on its way to the cache.
// Why integer addresses: the lines fetched lie some way ahead of the loop, maybe past the end
// of its array (a prefetch never faults), where no pointer may be formed.
#pragma once

#include <cstdint>

#ifdef __AVX2__
#include <cpuid.h>
#endif

#include "renderer/pipeline/kernel_abi.h"

namespace zbuf {

inline namespace ZBUF_KERNEL_ABI {

// The line at `address`, fetched for reading. Why: a loop that streams an array front to back
// waits at every 4 KiB page, where the hardware's prefetchers stop (W4's positions in the
// vertex stage and its records in the raster: docs/performance.md, "Big scenes").
inline void prefetchForRead(std::uintptr_t address) { __builtin_prefetch(reinterpret_cast<const void*>(address)); }

#ifdef __AVX2__
// Whether the CPU has PREFETCHW (CPUID 0x80000001, ECX bit 8: every AMD CPU of this kernel's
// level, Intel's from Broadwell on). x86-64-v3 does not promise it, and without it gcc makes
// __builtin_prefetch(p, 1) a read prefetch.
inline const bool kHasPrefetchW = [] {
  unsigned a = 0, b = 0, c = 0, d = 0;
  return __get_cpuid(0x80000001u, &a, &b, &c, &d) != 0 && (c & bit_PRFCHW) != 0;
}();

// The line at `address`, fetched for writing. Why not a read prefetch: a bin's line was last
// read by the thread that drew its stripe, often on the other core; fetched for reading it
// came shared, and the store then asked that core for it a second time (measured on two
// threads: docs/performance-history.md).
inline void prefetchForWrite(std::uintptr_t address) {
  if (kHasPrefetchW) asm volatile("prefetchw (%0)" : : "r"(address));
  else __builtin_prefetch(reinterpret_cast<const void*>(address), 1);
}
#endif

}  // inline namespace ZBUF_KERNEL_ABI

}  // namespace zbuf
