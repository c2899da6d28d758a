// Stage: pipeline. The pass kernel (render/pass_kernel.h) is compiled once per CPU level,
// and the stages' inline functions with it. Each compilation puts them in an inline
// namespace of its own, so that an out-of-line copy made for x86-64-v3 and one made for
// the portable build never share a name and the linker cannot swap one for the other
// (it did: W1 ran the portable raster loop, libm's fmaf and all, inside the v3 kernel).
// What no namespace can hold (std::vector's members for the pipeline's types, say) is still
// compiled per kernel and shared by name: tests/layers/check_kernel_isolation.py reads the
// linked programs and fails where such a copy needs a CPU level above its lowest caller's.
#pragma once

#ifndef ZBUF_KERNEL_ABI
#define ZBUF_KERNEL_ABI abi_portable
#endif

// For the raster's and setup's inner lambdas: gcc 12 inlines them by a budget that the rest
// of the translation unit shares, and once the shared-corner setup grew the pass kernel it
// stopped inlining the v3 kernel's span lambda: a call and its spilled vectors per span, which
// more than doubled the small-triangle raster's time.
#define ZBUF_ALWAYS_INLINE __attribute__((always_inline))
