// Stage: render. The software renderer: a triangle soup, its colours and the render job of
// each sample pass in; the picture, the depth and the counts out. One redraw is the whole
// job of contract section 4, once per pass: clear, transform every vertex, frustum rule,
// divide and viewport, snap, cull, rasterize with the depth test, conversion to RGB8; with
// several passes, the box-filtered average of contract section 6.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include <glm/vec4.hpp>

#include "renderer/framebuffer/framebuffer.h"
#include "renderer/framebuffer/sample_accumulator.h"
#include "renderer/render/pass_kernel.h"
#include "renderer/render/render_job.h"
#include "renderer/render/worker_pool.h"
#include "renderer/scene/triangle_soup.h"

namespace zbuf {

class SoftwareRenderer {
 public:
  // threads: how many may render, this one included; the picture does not depend on it.
  // With several passes (and no PassObserver) the threads draw whole passes side by side;
  // with one, they share it in stripes of rows (pass_kernel.h). 0 chooses: one per hardware
  // thread, but a single pass of a scene under kShareTriangles triangles on a canvas under
  // kSharePixels is drawn by one: there a second thread's wake-up and its share of the
  // setup cost as much as it draws (the measurements: docs/performance-history.md), and
  // `--threads 0` must never be slower than one thread. One is the default.
  //
  // And a pass that is small by its last redraw's fragments (under kColdShareFragments, with
  // under kColdShareTriangles triangles and kSharePixels pixels) is drawn by one thread when
  // the pool's workers are asleep and no redraw came just before (as at a Redraw button's
  // press, or between llvmpipe's frames in `zbuf bench --reference`): a worker that slept
  // does its first work slowly (its caches and its core's frequency are cold), slowly enough
  // that sharing a small pass loses to one warm thread. W1 (110,000 fragments) still shares.
  explicit SoftwareRenderer(int threads = 1);
  int threads() const { return pool_ ? pool_->threads() : 1; }
  bool choosesThreads() const { return choose_; }
  // How many threads drew the last redraw.
  int threadsUsed() const { return threadsUsed_; }
  // Passes so far whose stripe bins outgrew their budget and were drawn unbinned (a scene
  // of long slivers: render/pass_kernel.cpp).
  std::size_t binOverflows() const { return scratch_.binOverflows; }
  // The rows where the last pass shared among threads started its stripes (0 first, the
  // height last; {0, 0} before any such pass), and whether the next one will plan them the
  // same (stripe_balance.h).
  const std::vector<int>& stripeStarts() const { return scratch_.stripes.starts; }
  bool stripesSettled() const {
    return scratch_.nextStripeStarts.empty() || scratch_.nextStripeStarts == scratch_.stripes.starts;
  }
  static constexpr std::size_t kShareTriangles = 2000;
  static constexpr long kSharePixels = 1000000;
  static constexpr std::uint64_t kColdShareFragments = 50000;
  static constexpr std::size_t kColdShareTriangles = 50000;

  // colors holds one 0xRRGGBB per soup triangle (scene/triangle_colors.h). Storage is kept
  // between redraws, so a redraw of the same size allocates nothing.
  const Counts& redraw(const TriangleSoup& soup, std::span<const std::uint32_t> colors, const RenderJob& job);
  const Counts& redraw(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                       std::span<const RenderJob> passes, const PassObserver& observer = {});

  // What the first redraw of a scene at a size would pay for besides its work, done now, at
  // load or resize time: the first touch of the planes and the scratch (page faults, most of
  // a cold redraw's time) and the kernel's code paged in, by a
  // redraw of the scene's first triangles (all of them with several threads or a moving
  // scene). Leaves that redraw's result behind; the next redraw replaces it.
  void prepare(const TriangleSoup& soup, std::span<const std::uint32_t> colors, std::span<const RenderJob> passes);

  // The render threads stop spinning and sleep until the next redraw (WorkerPool::rest):
  // for a caller that gives the cores to other work at once.
  void rest() {
    if (pool_) pool_->rest();
  }
  // The render threads, asleep since the last redraw, are woken now, and this returns once
  // each runs (WorkerPool::wake), if a redraw of these passes would share them: for a caller
  // that redraws next (the viewer's render thread as it takes a request), whose redraw would
  // otherwise start alone while the kernel schedules them, and be timed with their waking in
  // it. A pass the cold rule above would draw alone is left so (no one is woken).
  void wake(const TriangleSoup& soup, std::span<const RenderJob> passes);
  // True while the render threads are all blocked (after rest(), or kSpin after a redraw once
  // each has been scheduled): the next redraw may then be drawn cold, by one thread.
  bool workersAsleep() const { return !pool_ || pool_->asleep(); }

  // Called after every pass of a redraw with (passes done, passes in all); cheap, unlike a
  // PassObserver, which gets each pass's planes. For a front end's progress display.
  void setProgress(std::function<void(int done, int total)> progress) { progress_ = std::move(progress); }

  const Framebuffer& framebuffer() const { return fb_; }  // the last pass's
  const std::vector<std::uint8_t>& rgb() const { return rgb_; }
  std::vector<float> depth() const;  // window z: the last pass's, or the mean over the passes
  const Counts& counts() const { return counts_; }
  const std::vector<Counts>& passCounts() const { return passCounts_; }
  // Where the last redraw's time went (pass_kernel.h).
  const StageTimes& stageTimes() const { return times_; }

  // The last redraw as a RenderResult (copies the planes).
  RenderResult result() const;
  // The last pass alone (its framebuffer and counts), as the observer sees it.
  RenderResult passResult(const Counts& counts) const;

 private:
  RenderResult resultHeader(const Counts& counts) const;  // size, format and counts, no planes
  // body(a, b) on the pool's threads, pixels [first, last) shared out among them.
  void forPixelRanges(std::size_t first, std::size_t last, const SampleAccumulator::PixelRangeBody& body);
  // One pass where it is drawn (passSoup: a moving scene's triangles at the pass's time).
  static Counts renderPass(const TriangleSoup& soup, std::span<const std::uint32_t> colors, const RenderJob& job,
                           const std::vector<std::uint8_t>* discard, Framebuffer& fb, PassScratch& scratch);

  std::unique_ptr<WorkerPool> pool_;
  bool choose_ = false;  // threads 0: a single pass uses the pool only when it is big enough
  // Fragments tested per pass by the last redraw (none yet: as many as could be), and when
  // it ended.
  std::uint64_t lastPassFragments_ = ~std::uint64_t(0);
  std::chrono::steady_clock::time_point lastRedrawEnd_{};
  void finishRedraw(std::size_t passes);
  // Whether a redraw now would share this single pass among the pool's threads (the rule above).
  bool sharesPass(const TriangleSoup& soup, const RenderJob& job) const;
  bool sharesPass(const TriangleSoup& soup, const RenderJob& job, bool cold) const;
  int threadsUsed_ = 1;
  Framebuffer fb_;
  PassScratch scratch_;
  std::vector<std::uint8_t> rgb_;
  // rgb_'s width, and its rows that may hold other bytes than the background's zeros.
  int rgbWidth_ = 0;
  RowRange rgbDirty_;
  SampleAccumulator accumulator_;
  std::vector<float> meanDepth_;  // when there were several passes
  Counts counts_;
  StageTimes times_;
  std::vector<std::uint8_t> discard_;  // several passes: outside in some pass
  // Several threads and passes: what each thread draws its passes with.
  struct PassLane {
    Framebuffer fb;
    PassScratch scratch;
    StageTimes times;
    Counts counts;
  };
  std::vector<PassLane> lanes_;
  std::vector<Counts> passCounts_;
  std::function<void(int, int)> progress_;
};

// One render, for callers that draw once (one thread: no pool to start).
RenderResult renderSoftware(const TriangleSoup& soup, std::span<const std::uint32_t> colors, const RenderJob& job);
RenderResult renderSoftware(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                            std::span<const RenderJob> passes);

}  // namespace zbuf
