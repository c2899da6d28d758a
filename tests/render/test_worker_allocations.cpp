// The render threads after SoftwareRenderer::prepare (renderer/render/software_renderer.h):
// a worker allocates nothing in a redraw. Why it matters: on this project's VMs a thread's
// first allocation and a fresh page's first touch cost far more than a redraw (a thread's
// first 36 KB took 90-380 us, W1's whole redraw 0.14 ms), and a worker that made its own
// arrays in its first redraw made them in the user's first one whenever it had been woken too
// late to take a share of prepare's.
//
// This file replaces the global operator new of the test_pipeline binary, to count the
// allocations made on a pool's worker threads (WorkerPool::slot() != 0); the caller's own
// (Catch's among them) are not counted.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>
#include <optional>
#include <thread>
#include <vector>

#include "renderer/render/software_renderer.h"
#include "renderer/render/worker_pool.h"
#include "renderer/scene/generators.h"
#include "renderer/scene/triangle_colors.h"
#include "renderer/scene/triangulate.h"
#include "renderer/view/sample_offsets.h"
#include "renderer/view/view.h"

namespace {
std::atomic<long> workerAllocations{0};

void* allocate(std::size_t size, std::size_t alignment) {
  if (zbuf::WorkerPool::slot() != 0) workerAllocations.fetch_add(1, std::memory_order_relaxed);
  if (size == 0) size = 1;
  void* p = alignment <= alignof(std::max_align_t) ? std::malloc(size)
                                                   : std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
  if (!p) throw std::bad_alloc();
  return p;
}
}  // namespace

// Every form, so that whatever this binary allocates (Catch's nothrow news among it) is freed by
// the same pair; under AddressSanitizer malloc and free are still its own.
void* operator new(std::size_t size) { return allocate(size, alignof(std::max_align_t)); }
void* operator new[](std::size_t size) { return allocate(size, alignof(std::max_align_t)); }
void* operator new(std::size_t size, std::align_val_t a) { return allocate(size, std::size_t(a)); }
void* operator new[](std::size_t size, std::align_val_t a) { return allocate(size, std::size_t(a)); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size, alignof(std::max_align_t));
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t& t) noexcept { return operator new(size, t); }
void* operator new(std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept {
  try {
    return allocate(size, std::size_t(a));
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, std::align_val_t a, const std::nothrow_t& t) noexcept { return operator new(size, a, t); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

using namespace zbuf;

TEST_CASE("after prepare, a render thread allocates nothing in a redraw, whether or not it drew a share of prepare's", "[render][threads][prepare]") {
  if (SoftwareRenderer(0).threads() < 2) {
    WARN("skipped: one hardware thread here: no worker threads");
    return;
  }
  // W1 (random triangles, each chunk's vertices in a thread's own arrays), a closed sphere
  // (its shared form), and W1 at 8 samples (passes side by side, each pass's outcodes).
  for (const auto& [spec, samples] : {std::pair{"random:10000:seed=1", 1}, std::pair{"sphere:100x51", 1},
                                      std::pair{"random:10000:seed=1", 8}}) {
    CAPTURE(spec, samples);
    const TriangleSoup soup = triangulate(generateScene(spec));
    const std::vector<std::uint32_t> colors = triangleColors(soup, ColorMode::Random);
    ViewParams view;
    view.width = 300, view.height = 300;
    const std::vector<RenderJob> passes = samplePasses(view, std::nullopt, samples, DepthFormat::Z24);
    // A new renderer each time, so that its worker sometimes comes too late for prepare's
    // redraw. A chance, not a proof: before the fix (a chunk's vertex arrays and a block's
    // outcodes were thread_local, made by the worker in its first redraw) 4 of 12 runs of this
    // test failed on the 2-core VM, counting 6 or 12 allocations (a try's six vertex arrays) or
    // 1 (the outcodes, at 8 samples).
    long counted = 0;
    for (int attempt = 0; attempt < 40; ++attempt) {
      SoftwareRenderer renderer(2);
      std::this_thread::sleep_for(WorkerPool::kSpin * 3);  // its worker asleep, as at a scene's load
      renderer.prepare(soup, colors, passes);
      workerAllocations = 0;
      for (int redraw = 0; redraw < 3; ++redraw) renderer.redraw(soup, colors, passes);
      counted += workerAllocations.load();
    }
    CHECK(counted == 0);
  }
}
