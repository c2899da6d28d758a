// Stage: render. See software_renderer.h.
#include "renderer/render/software_renderer.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

#include "renderer/pipeline/frustum_rule.h"
#include "renderer/render/pass_kernel.h"
#include "renderer/view/sample_offsets.h"

namespace zbuf {

static_assert(kMaxSamples <= kMaxAccumulatedPasses, "a redraw's passes must fit the accumulator's 16-bit sums");

SoftwareRenderer::SoftwareRenderer(int threads) : choose_(threads <= 0) {
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  const int n = threads > 0 ? threads : cores;
  if (n > 1) {
    pool_ = std::make_unique<WorkerPool>(n);
    scratch_.pool = pool_.get();
  }
}

Counts SoftwareRenderer::renderPass(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                                    const RenderJob& job, const std::vector<std::uint8_t>* discard, Framebuffer& fb,
                                    PassScratch& scratch) {
  return passKernel().run(*passSoup(job, soup), colors, job, discard, fb, scratch);
}

void SoftwareRenderer::prepare(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                               std::span<const RenderJob> passes) {
  if (passes.empty()) return;
  const bool moving = std::any_of(passes.begin(), passes.end(), [](const RenderJob& j) { return j.motion != nullptr; });
  discard_.assign(soup.size(), 0);
  scratch_.setups.reserve(kChunkTriangles);
  scratch_.setupColors.reserve(kChunkTriangles);
  scratch_.records.resize(soup.sharedPositions.size());
  // Passes drawn side by side leave the last lane's framebuffer in fb_ and take fb_'s in
  // exchange: sized and touched now, it is not a fresh allocation, cleared page by page for
  // the first time, in the first redraw.
  fb_.resize(passes[0].width, passes[0].height, passes[0].depthFormat);
  if (pool_ || moving || soup.size() <= kChunkTriangles) {
    // The first redraw comes when the user asks for it, and finds the workers asleep: spinning
    // on after load would only let a redraw right after prepare (`zbuf render`'s first) find
    // them awake, which no Redraw button's press does (and two threads then drew a small
    // first redraw slower than the cold rule's one thread).
    // For the cold rule (software_renderer.h) prepare's redraw is not one that came just before.
    const auto redrawThenRest = [&] {
      redraw(soup, colors, passes);
      rest();
      lastRedrawEnd_ = {};
    };
    redrawThenRest();
    // A small canvas's stripes are planned by the last pass's work (stripe_balance.h): drawn
    // again while they move (twice at most), so that the first redraw finds its bins grown
    // for the rows it will give each stripe.
    for (int i = 0; i < 2 && !stripesSettled(); ++i) redrawThenRest();
    // By that rule a small pass's first redraw is drawn by one thread, whose scratch (its
    // batch, its vertex arrays) the shared redraw above left untouched: draw it so too, or
    // the first redraw pays for them.
    if (pool_ && passes.size() == 1 && !sharesPass(soup, passes[0])) redrawThenRest();
    return;
  }
  TriangleSoup head;
  head.positions.assign(soup.positions.begin(), soup.positions.begin() + 3 * kChunkTriangles);
  head.index.assign(soup.index.begin(), soup.index.begin() + kChunkTriangles);
  head.materialRgb.assign(soup.materialRgb.begin(), soup.materialRgb.begin() + kChunkTriangles);
  head.input = kChunkTriangles;
  if (soup.hasSharedCorners()) head.shareCorners();  // so the shared form's code is paged in too
  redraw(head, colors.first(kChunkTriangles * colorsPerTriangle(passes[0])), passes);
}

bool SoftwareRenderer::sharesPass(const TriangleSoup& soup, const RenderJob& job) const {
  // Cold: the workers asleep, and no redraw just before this one (after which a redraw
  // would share, and so keep them spinning, in a loop of redraws).
  const bool cold = pool_ && pool_->asleep() && std::chrono::steady_clock::now() - lastRedrawEnd_ > WorkerPool::kSpin;
  return sharesPass(soup, job, cold);
}

bool SoftwareRenderer::sharesPass(const TriangleSoup& soup, const RenderJob& job, bool cold) const {
  if (!choose_) return true;
  const long pixels = long(job.width) * long(job.height);
  if (soup.size() < kShareTriangles && pixels < kSharePixels) return false;
  const bool small =
      lastPassFragments_ < kColdShareFragments && soup.size() < kColdShareTriangles && pixels < kSharePixels;
  return !(cold && small);
}

void SoftwareRenderer::wake(const TriangleSoup& soup, std::span<const RenderJob> passes) {
  if (!pool_ || passes.empty()) return;
  // Several passes go side by side on every thread; one goes on them if it would even cold.
  if (passes.size() == 1 && !sharesPass(soup, passes[0], /*cold=*/true)) return;
  pool_->wake();
}

void SoftwareRenderer::finishRedraw(std::size_t passes) {
  lastPassFragments_ = counts_.fragmentsTested / std::max<std::size_t>(1, passes);
  lastRedrawEnd_ = std::chrono::steady_clock::now();
}

const Counts& SoftwareRenderer::redraw(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                                       const RenderJob& job) {
  return redraw(soup, colors, std::span<const RenderJob>(&job, 1));
}

const Counts& SoftwareRenderer::redraw(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                                       std::span<const RenderJob> passes, const PassObserver& observer) {
  for (const RenderJob& job : passes)
    if (colors.size() < soup.size() * colorsPerTriangle(job))
      throw std::invalid_argument(std::to_string(colors.size()) + " colours for " + std::to_string(soup.size()) +
                                  " triangles, " + std::string(toString(job.shading)) + " shading");
  counts_ = Counts{};
  passCounts_.clear();
  meanDepth_.clear();
  times_ = StageTimes{};
  scratch_.times = &times_;
  // A pass drawn alone (one pass, or passes one after another for an observer) shares out
  // its rows if the pool may and the pass is big enough.
  if (!passes.empty()) {
    scratch_.pool = sharesPass(soup, passes[0]) ? pool_.get() : nullptr;
    // Several passes with a pool and no observer go side by side (below), else each shares.
    threadsUsed_ = (passes.size() > 1 && pool_ && !observer) || scratch_.pool ? threads() : 1;
  }
  if (passes.size() == 1) {
    counts_ = renderPass(soup, colors, passes[0], nullptr, fb_, scratch_);
    passCounts_.push_back(counts_);
    StageClock clock(&times_);
    // Only the rows where rgb_ or the planes may differ from the background (rgb_'s zeros, as
    // the clear's colour converts): as the clear, the resolve costs what the scene covers.
    RowRange rows = fb_.dirty;
    if (rgb_.size() != 3 * fb_.color.size() || rgbWidth_ != fb_.width) {
      rgb_.resize(3 * fb_.color.size());
      rgbWidth_ = fb_.width;
      rows = RowRange::all(fb_.height);
    } else {
      rows.add(rgbDirty_);  // rows of the same canvas
    }
    rgbDirty_ = fb_.dirty;
    if (!rows.empty()) {
      const auto [first, last] = rows.pixels(fb_.width);
      if (scratch_.pool)
        forPixelRanges(first, last,
                       [&](std::size_t a, std::size_t b) { passKernel().toRgb8Pixels(fb_, rgb_.data(), a, b); });
      else
        passKernel().toRgb8Pixels(fb_, rgb_.data(), first, last);
    }
    clock.lap(&StageTimes::resolve);
    if (observer) observer(1, passResult(counts_));
    if (progress_) progress_(1, 1);
    finishRedraw(1);
    return counts_;
  }
  StageClock clock(&times_);
  passKernel().outsideInAnyPass(soup, passes, discard_, scratch_);
  const std::vector<std::uint8_t>& discard = discard_;
  clock.lap(&StageTimes::frustum);
  accumulator_.reset(passes[0].width, passes[0].height);
  clock.lap(&StageTimes::clear);
  if (pool_ && !observer) {
    // Several threads: whole passes side by side, each thread drawing one alone (no tiles)
    // into a framebuffer of its own, added to the average in pass order, so the sums and the
    // picture are those of one thread. The stage times are then summed over the threads.
    const std::size_t lanes = std::size_t(pool_->threads());
    if (lanes_.size() < lanes) lanes_.resize(lanes);
    // The sums are added and resolved by all threads too, each in its own range of pixels.
    const SampleAccumulator::ForPixelRanges shareOut = [this](std::size_t first, std::size_t last,
                                                              const SampleAccumulator::PixelRangeBody& body) {
      forPixelRanges(first, last, body);
    };
    for (std::size_t k0 = 0; k0 < passes.size(); k0 += lanes) {
      const std::size_t n = std::min(lanes, passes.size() - k0);
      pool_->forEachAffine(n, [&](std::size_t j) {  // lane j's framebuffer stays on thread j
        PassLane& lane = lanes_[j];
        lane.scratch.pool = nullptr;
        lane.scratch.times = &lane.times;
        lane.counts = renderPass(soup, colors, passes[k0 + j], &discard, lane.fb, lane.scratch);
      });
      clock.restart();
      std::vector<const Framebuffer*> drawn;
      for (std::size_t j = 0; j < n; ++j) {
        passCounts_.push_back(lanes_[j].counts);
        counts_ += lanes_[j].counts;
        drawn.push_back(&lanes_[j].fb);
      }
      accumulator_.add(drawn, passKernel().addPlanesToSums, shareOut);
      if (progress_)
        for (std::size_t j = 0; j < n; ++j) progress_(int(k0 + j + 1), int(passes.size()));
      clock.lap(&StageTimes::resolve);
      if (k0 + n == passes.size()) std::swap(fb_, lanes_[n - 1].fb);  // framebuffer(): the last pass's
    }
    for (PassLane& lane : lanes_) {
      times_ += lane.times;
      lane.times = StageTimes{};
    }
    accumulator_.resolve(rgb_, meanDepth_, passKernel().resolveSums, shareOut);
    rgbDirty_ = RowRange::all(passes[0].height);  // every pixel written
    rgbWidth_ = passes[0].width;
    clock.lap(&StageTimes::resolve);
    finishRedraw(passes.size());
    return counts_;
  }
  for (std::size_t k = 0; k < passes.size(); ++k) {
    const Counts c = renderPass(soup, colors, passes[k], &discard, fb_, scratch_);
    passCounts_.push_back(c);
    counts_ += c;
    clock.restart();  // renderPass timed its own stages
    accumulator_.add(fb_, passKernel().addPlanesToSums);
    clock.lap(&StageTimes::resolve);
    if (observer) observer(int(k + 1), passResult(c));
    if (progress_) progress_(int(k + 1), int(passes.size()));
  }
  accumulator_.resolve(rgb_, meanDepth_, passKernel().resolveSums);
  rgbDirty_ = RowRange::all(passes[0].height);
  rgbWidth_ = passes[0].width;
  clock.lap(&StageTimes::resolve);
  finishRedraw(passes.size());
  return counts_;
}

void SoftwareRenderer::forPixelRanges(std::size_t first, std::size_t last,
                                      const SampleAccumulator::PixelRangeBody& body) {
  // Cut at multiples of 16 pixels, so that no two threads write one cache line of sums or
  // RGB8; range b on thread b, as the pass kernel gives thread b the b-th part of the rows.
  const std::size_t blocks = std::size_t(pool_->threads()), unit0 = first / 16, units = (last + 15) / 16 - unit0;
  const auto cut = [&](std::size_t b) { return std::clamp(16 * (unit0 + units * b / blocks), first, last); };
  pool_->forEachShare([&](int share) {
    const std::size_t b = std::size_t(share);
    body(cut(b), cut(b + 1));
  });
}

std::vector<float> SoftwareRenderer::depth() const {
  return passCounts_.size() > 1 ? meanDepth_ : fb_.depthAsFloat();
}

RenderResult SoftwareRenderer::result() const {
  if (passCounts_.empty()) return passResult(counts_);
  if (passCounts_.size() == 1) {  // rgb_ is the pass's picture already: copied, not converted again
    RenderResult r = resultHeader(counts_);
    r.rgb = rgb_;
    r.depth = fb_.depthAsFloat();
    r.depthZ24 = fb_.depthZ24;
    return r;
  }
  // Several passes: the averaged picture and mean depth, no integer depth (and none of the last
  // pass's planes, which would be converted only to be replaced: a copy of the whole canvas).
  RenderResult r = resultHeader(counts_);
  r.rgb = rgb_;
  r.depth = meanDepth_;
  r.passCounts = passCounts_;
  return r;
}

RenderResult SoftwareRenderer::resultHeader(const Counts& counts) const {
  RenderResult r;
  r.width = fb_.width;
  r.height = fb_.height;
  r.depthFormat = fb_.depthFormat;
  r.counts = counts;
  r.passCounts = {counts};
  r.renderer = "zbuf";
  return r;
}

RenderResult SoftwareRenderer::passResult(const Counts& counts) const {
  RenderResult r = resultHeader(counts);
  passKernel().toRgb8(fb_, r.rgb);
  r.depth = fb_.depthAsFloat();
  r.depthZ24 = fb_.depthZ24;
  return r;
}

RenderResult renderSoftware(const TriangleSoup& soup, std::span<const std::uint32_t> colors, const RenderJob& job) {
  SoftwareRenderer renderer(1);
  renderer.redraw(soup, colors, job);
  return renderer.result();
}

RenderResult renderSoftware(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                            std::span<const RenderJob> passes) {
  SoftwareRenderer renderer(1);
  renderer.redraw(soup, colors, passes);
  return renderer.result();
}

}  // namespace zbuf
