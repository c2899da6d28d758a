// Stage: render. Picks the pass kernel the CPU can run. See pass_kernel.h.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "renderer/render/pass_kernel.h"

// Each build of render/pass_kernel.cpp defines these in its own namespace.
#define ZBUF_DECLARE_KERNEL(ns)                                                                                    \
  namespace ns {                                                                                                   \
  Counts renderPass(const TriangleSoup&, std::span<const std::uint32_t>, const RenderJob&,                         \
                    const std::vector<std::uint8_t>*, Framebuffer&, PassScratch&);                                 \
  void toRgb8(const Framebuffer&, std::vector<std::uint8_t>&);                                                     \
  void toRgb8Pixels(const Framebuffer&, std::uint8_t*, std::size_t, std::size_t);                                  \
  void outsideInAnyPass(const TriangleSoup&, std::span<const RenderJob>, std::vector<std::uint8_t>&, PassScratch&); \
  void addPlanes(const Framebuffer&, std::size_t, std::size_t, std::uint64_t*, double*, bool);                     \
  void resolvePasses(const std::uint64_t*, const double*, std::size_t, std::uint32_t, std::uint8_t*, float*);      \
  }
#define ZBUF_KERNEL(name, ns) \
  PassKernel { name, &ns::renderPass, &ns::toRgb8, &ns::outsideInAnyPass, &ns::addPlanes, &ns::resolvePasses, &ns::toRgb8Pixels }

namespace zbuf {

ZBUF_DECLARE_KERNEL(kernel_portable)
#ifdef ZBUF_HAVE_X86_64_V3
ZBUF_DECLARE_KERNEL(kernel_x86_64_v3)
#endif
#ifdef ZBUF_HAVE_X86_64_V4
ZBUF_DECLARE_KERNEL(kernel_x86_64_v4)
#endif

const PassKernel& portablePassKernel() {
  static const PassKernel k = ZBUF_KERNEL("portable", kernel_portable);
  return k;
}

const PassKernel* x86_64_v3PassKernel() {
#ifdef ZBUF_HAVE_X86_64_V3
  static const PassKernel k = ZBUF_KERNEL("x86-64-v3", kernel_x86_64_v3);
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2")) return &k;
#endif
  return nullptr;
}

const PassKernel* x86_64_v4PassKernel() {
#ifdef ZBUF_HAVE_X86_64_V4
  static const PassKernel k = ZBUF_KERNEL("x86-64-v4", kernel_x86_64_v4);
  __builtin_cpu_init();
  // x86-64-v4 is v3 and AVX-512 F, BW, CD, DQ and VL (the runtime checks the OS saves the
  // AVX-512 state too).
  if (x86_64_v3PassKernel() && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
      __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl"))
    return &k;
#endif
  return nullptr;
}

const PassKernel* passKernelNamed(const char* name) {
  if (std::strcmp(name, "portable") == 0) return &portablePassKernel();
  if (std::strcmp(name, "x86-64-v3") == 0) return x86_64_v3PassKernel();
  if (std::strcmp(name, "x86-64-v4") == 0) return x86_64_v4PassKernel();
  return nullptr;
}

const PassKernel& passKernel() {
  static const PassKernel* chosen = [] {
    if (const char* forced = std::getenv("ZBUF_KERNEL"); forced && *forced) {
      // A kernel the CPU or the build lacks (or a misspelt name) is not silently replaced:
      // a run that asked for it would measure or check another one.
      if (const PassKernel* k = passKernelNamed(forced)) return k;
      std::fprintf(stderr, "zbuf: ZBUF_KERNEL=%s: no such kernel here (portable, x86-64-v3, x86-64-v4 where the CPU has it)\n",
                   forced);
      std::exit(2);
    }
    if (const PassKernel* k = x86_64_v4PassKernel()) return k;
    if (const PassKernel* k = x86_64_v3PassKernel()) return k;
    return &portablePassKernel();
  }();
  return *chosen;
}

}  // namespace zbuf
