// Stage: render. Picks the pass kernel the CPU can run. See pass_kernel.h.
#include <cstdlib>
#include <cstring>

#include "renderer/render/pass_kernel.h"

namespace zbuf {

namespace kernel_portable {
Counts renderPass(const TriangleSoup&, std::span<const std::uint32_t>, const RenderJob&, const std::vector<std::uint8_t>*,
                  Framebuffer&, PassScratch&);
void toRgb8(const Framebuffer&, std::vector<std::uint8_t>&);
void toRgb8Pixels(const Framebuffer&, std::uint8_t*, std::size_t, std::size_t);
void outsideInAnyPass(const TriangleSoup&, std::span<const RenderJob>, std::vector<std::uint8_t>&, PassScratch&);
void addPlanes(const Framebuffer&, std::size_t, std::size_t, std::uint64_t*, double*, bool);
void resolvePasses(const std::uint64_t*, const double*, std::size_t, std::uint32_t, std::uint8_t*, float*);
}
#ifdef ZBUF_HAVE_X86_64_V3
namespace kernel_x86_64_v3 {
Counts renderPass(const TriangleSoup&, std::span<const std::uint32_t>, const RenderJob&, const std::vector<std::uint8_t>*,
                  Framebuffer&, PassScratch&);
void toRgb8(const Framebuffer&, std::vector<std::uint8_t>&);
void toRgb8Pixels(const Framebuffer&, std::uint8_t*, std::size_t, std::size_t);
void outsideInAnyPass(const TriangleSoup&, std::span<const RenderJob>, std::vector<std::uint8_t>&, PassScratch&);
void addPlanes(const Framebuffer&, std::size_t, std::size_t, std::uint64_t*, double*, bool);
void resolvePasses(const std::uint64_t*, const double*, std::size_t, std::uint32_t, std::uint8_t*, float*);
}
#endif

const PassKernel& portablePassKernel() {
  static const PassKernel k{"portable", &kernel_portable::renderPass, &kernel_portable::toRgb8,
                               &kernel_portable::outsideInAnyPass, &kernel_portable::addPlanes,
                            &kernel_portable::resolvePasses, &kernel_portable::toRgb8Pixels};
  return k;
}

const PassKernel* x86_64_v3PassKernel() {
#ifdef ZBUF_HAVE_X86_64_V3
  static const PassKernel k{"x86-64-v3", &kernel_x86_64_v3::renderPass, &kernel_x86_64_v3::toRgb8,
                               &kernel_x86_64_v3::outsideInAnyPass, &kernel_x86_64_v3::addPlanes,
                            &kernel_x86_64_v3::resolvePasses, &kernel_x86_64_v3::toRgb8Pixels};
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2")) return &k;
#endif
  return nullptr;
}

const PassKernel& passKernel() {
  static const PassKernel* chosen = [] {
    const char* forced = std::getenv("ZBUF_KERNEL");
    if (forced && std::strcmp(forced, "portable") == 0) return &portablePassKernel();
    const PassKernel* fast = x86_64_v3PassKernel();
    return fast ? fast : &portablePassKernel();
  }();
  return *chosen;
}

}  // namespace zbuf
