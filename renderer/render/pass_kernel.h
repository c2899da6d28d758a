// Stage: render. The pass kernel: one sample pass of contract section 4, from the world-space
// vertices to the filled framebuffer (transform, frustum rule, viewport and snap, setup,
// rasterization and depth test). It is compiled three times, for any x86-64 (portable), for
// x86-64-v3 (AVX2, FMA) and for x86-64-v4 (AVX-512), and picked at run time by what the CPU
// supports (ZBUF_KERNEL overrides): the fused multiply-adds and roundings that the contract
// fixes are single instructions on v3 and v4 and library calls on the portable build. All
// three give the same bits (a test checks it).
//
// With several threads the pass runs in phases, each split among them: clear the planes by
// stripe of rows; set up the triangles in runs of consecutive chunks (in mode discard each
// chunk's vertices first), each run binning them by stripe; draw the stripes, each by one
// thread, through every run's bin in order. A pixel belongs to one stripe and sees its
// triangles in the order they were submitted, so the picture is the same for any number of
// threads. Each thread takes the same part of every phase's work redraw after redraw
// (WorkerPool::forEachAffine), so its stripes and chunks are still in its own cache. On a
// small canvas (two stripes a thread) the stripes' rows follow the last pass's work
// (stripe_balance.h), so that each thread's part holds about the same.
#pragma once

#include <chrono>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec4.hpp>

#include "renderer/framebuffer/framebuffer.h"
#include "renderer/framebuffer/sample_accumulator.h"
#include "renderer/pipeline/counts.h"
#include "renderer/pipeline/raster_batch.h"
#include "renderer/pipeline/vertex_raster.h"
#include "renderer/pipeline/triangle_setup.h"
#include "renderer/render/render_job.h"
#include "renderer/scene/triangle_soup.h"
#include "renderer/io/stopwatch.h"

namespace zbuf {

class WorkerPool;

// Where a redraw's time went, in milliseconds, summed over its passes (docs/performance.md).
// With several threads each phase is timed from the calling thread, start to finish.
struct StageTimes {
  double clear = 0;    // the framebuffer's planes
  double frustum = 0;  // several passes: the frustum rule judged in every pass (frustum_rule.h)
  double vertex = 0;   // transform; in mode discard also outcode, divide, viewport, snap
  double setup = 0;    // frustum rule, cull, box, edges, depth plane (and the clipper; binning)
  double raster = 0;   // coverage, depth test and writes
  double resolve = 0;  // to RGB8, and with several passes the accumulation and average
  // The thread time of the triangle phases: the setup (with its vertex stage in mode discard)
  // and the raster, each summed over the threads that ran it. With one thread they are
  // vertex + setup and raster; beside them they show what a second thread cost in all.
  double setupThreads = 0, rasterThreads = 0;

  double total() const { return clear + frustum + vertex + setup + raster + resolve; }  // wall time
  StageTimes& operator+=(const StageTimes& o) {
    clear += o.clear, frustum += o.frustum, vertex += o.vertex;
    setup += o.setup, raster += o.raster, resolve += o.resolve;
    setupThreads += o.setupThreads, rasterThreads += o.rasterThreads;
    return *this;
  }
};

// Adds the time since the last lap to a field of `times`; does nothing without `times`.
class StageClock {
 public:
  explicit StageClock(StageTimes* times) : times_(times) {
    if (times_) last_ = std::chrono::steady_clock::now();
  }
  void lap(double StageTimes::*field) {
    if (!times_) return;
    const auto now = std::chrono::steady_clock::now();
    times_->*field += millisecondsOf(now - last_);
    last_ = now;
  }
  // Starts the next lap now, counting the time since the last one nowhere.
  void restart() {
    if (times_) last_ = std::chrono::steady_clock::now();
  }

 private:
  StageTimes* times_;
  std::chrono::steady_clock::time_point last_{};
};

// What a pass reuses from the last one, and the threads it may use.
struct PassScratch {
  VertexRasterArrays vertices;   // a soup's own order, one thread
  VertexRecords records;         // a soup's shared form (TriangleSoup::sharedCorners)
  std::vector<std::uint8_t> sharedCodes;  // outsideInAnyPass: each pass's outcodes of the shared form's positions
  // Each thread's own, by WorkerPool::place(): a chunk's vertices (mode discard, several
  // threads, no shared form) and a block's outcodes (outsideInAnyPass). Why not thread_local:
  // those were the worker's own allocations, made and first touched in its first redraw, and
  // a worker woken too late to take a share of prepare's redraw made them in the user's first
  // one, and a thread's first allocation (a new arena) and a page's first touch cost several
  // times a small redraw. The caller sizes these, so they are made and touched before prepare
  // returns.
  std::vector<VertexRasterArrays> threadVertices;
  std::vector<std::vector<std::uint8_t>> threadCodes;
  RasterBatch batch;                  // one thread: a batch of triangles to rasterize, in order
  std::vector<TriangleSetup> setups;  // the same for smooth shading, with each one's triangle
  std::vector<std::uint32_t> setupColors;
  StageTimes* times = nullptr;   // null: not timed
  // Several threads: bins[run * stripes.count + k] holds the triangles of a run of chunks
  // (set up side by side) that meet stripe k, in draw order.
  RowStripes stripes;
  // The starts of the next pass's stripes, balanced by this pass's work (stripe_balance.h);
  // empty, or another count or height than the next pass plans: stripes of equal rows.
  std::vector<int> nextStripeStarts;
  std::vector<RasterBatch> bins;
  std::vector<Counts> runCounts, stripeCounts;
  std::vector<double> runMs, stripeMs;  // timed: each run's and stripe's thread time
  std::vector<RowRange> stripeRows;     // the rows each stripe drew
  std::size_t binBudgetBytes = 0;  // the bins' memory at most (0: as kBinSlack and kBinRecordsPerTriangle say)
  std::size_t binOverflows = 0;    // passes drawn unbinned because the bins outgrew it
  WorkerPool* pool = nullptr;  // null: this thread alone
};

// Several threads: a stripe's two planes fill about kStripeBytes, in at least kMinStripeRows
// rows, and each thread has at least kStripesPerThread of them to draw (two, since each
// thread keeps its own part of the stripes and helps with the others' when done: fewer
// triangles straddle two stripes. One balanced worse; docs/performance-history.md).
// Why 1 MiB, where a stripe once had to fit a core's second-level cache (256 KiB): fewer
// stripes give fewer records (a triangle's record goes into every stripe it meets) and fewer
// bins for each run's setup to write into, and that measured more than the cache's fit:
// stripes of 2 and 4 MiB drew W3 and W4 as fast as 1 MiB, 512 KiB and 256 KiB slower
// (docs/performance.md, "Big scenes").
constexpr std::size_t kStripeBytes = 1024 * 1024;
constexpr int kMinStripeRows = 16, kStripesPerThread = 2;
// The fewest rows a stripe balanced by the last pass's work (stripe_balance.h) is given.
constexpr int kMinBalancedStripeRows = 8;
// Several threads: the stripe bins' memory budget (pass_kernel.cpp).
constexpr std::size_t kBinSlack = std::size_t(8) << 20, kBinRecordsPerTriangle = 2;
constexpr std::size_t kRunsPerThread = 8;  // runs of chunks set up (and binned), per thread: enough to share them out evenly
constexpr std::size_t kChunkTriangles = 1024;  // triangles set up and binned together

using PassKernelFn = Counts (*)(const TriangleSoup& soup, std::span<const std::uint32_t> colors, const RenderJob& job,
                                const std::vector<std::uint8_t>* discard, Framebuffer& fb, PassScratch& scratch);

// The framebuffer's packed colour to RGB8, top row first: the last step of a redraw.
using ResolveFn = void (*)(const Framebuffer& fb, std::vector<std::uint8_t>& rgb);

// outsideInAnyPass of frustum_rule.h, the same flags, with this kernel's vertex stage.
using FrustumFn = void (*)(const TriangleSoup& soup, std::span<const RenderJob> passes,
                           std::vector<std::uint8_t>& outside, PassScratch& scratch);

struct PassKernel {
  const char* name;  // "x86-64-v4", "x86-64-v3" or "portable"
  PassKernelFn run;
  ResolveFn toRgb8;
  FrustumFn outsideInAnyPass;
  SampleAccumulator::AddPlanesFn addPlanesToSums;  // supersampling's per-pass add and
  SampleAccumulator::ResolveSumsFn resolveSums;    // final average (sample_accumulator.h)
  // toRgb8 of pixels [first, last) into rgb (3 bytes a pixel), for threads sharing the work.
  void (*toRgb8Pixels)(const Framebuffer& fb, std::uint8_t* rgb, std::size_t first, std::size_t last);
};

// The fastest kernel this CPU runs; ZBUF_KERNEL=portable (or x86-64-v3, x86-64-v4) in the
// environment forces that one, and a name the CPU or the build lacks stops the process with
// a message (exit 2) rather than measure another kernel.
const PassKernel& passKernel();
const PassKernel& portablePassKernel();
// Null where the CPU or the build lacks it.
const PassKernel* x86_64_v3PassKernel();
const PassKernel* x86_64_v4PassKernel();
// By name ("portable", "x86-64-v3", "x86-64-v4"); null where absent.
const PassKernel* passKernelNamed(const char* name);

}  // namespace zbuf
