// Stage: render. The pass kernel's body, compiled once per CPU level into the namespace
// ZBUF_KERNEL_NAMESPACE (see pass_kernel.h and renderer/CMakeLists.txt).
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <memory>
#include <numeric>
#include <optional>
#include <vector>

#ifdef __AVX2__
#include <immintrin.h>
#endif

#include "renderer/framebuffer/framebuffer.h"
#include "renderer/framebuffer/sample_accumulator.h"
#include "renderer/pipeline/clip_triangle.h"
#include "renderer/pipeline/frustum_rule.h"
#include "renderer/pipeline/triangle_setup.h"
#include "renderer/pipeline/triangle_setup_x8.h"
#include "renderer/pipeline/vertex_raster.h"
#include "renderer/pipeline/vertex_transform.h"
#include "renderer/pipeline/viewport.h"
#include "renderer/raster/rasterize_smooth.h"
#include "renderer/raster/rasterize_triangle.h"
#include "renderer/render/pass_kernel.h"
#include "renderer/render/stripe_balance.h"
#include "renderer/render/worker_pool.h"
#include "renderer/io/stopwatch.h"

namespace zbuf::ZBUF_KERNEL_NAMESPACE {
namespace {

// body(i) for i in 0 .. n - 1, shared among the pool's threads (each taking the same part of
// the indices call after call: WorkerPool::forEachAffine), or on this thread alone.
void forEach(WorkerPool* pool, std::size_t n, const std::function<void(std::size_t)>& body) {
  if (pool) {
    pool->forEachAffine(n, body);
  } else {
    for (std::size_t i = 0; i < n; ++i) body(i);
  }
}

// Triangle t's three corners in clip space, from the world positions, with the vertex stage's
// arithmetic (transformToClip), so the same bits as the codes and raster positions it formed.
std::array<glm::vec4, 3> cornersInClip(const glm::mat4& clipFromWorld, const glm::vec3* positions, std::size_t t) {
  return {transformToClip(clipFromWorld, positions[3 * t]), transformToClip(clipFromWorld, positions[3 * t + 1]),
          transformToClip(clipFromWorld, positions[3 * t + 2])};
}

// Steps 4 to 6 for one triangle (or clipped piece): snap, cull, box; counted under its outcome.
template <typename Draw>
SetupOutcome setupAndDraw(const glm::vec3 pRaster[3], const RenderJob& job, std::size_t t, TriangleSetup& setup,
                          Draw& draw) {
  const SetupOutcome outcome = setupTriangle(pRaster, job.width, job.height, setup);
  if (outcome == SetupOutcome::Rasterize) draw(setup, t);
  return outcome;
}

// Mode clip (contract 4.3), a triangle with a corner outside some plane (masks: clipMask's;
// pRaster: the raster positions of the corners inside every plane): Mesa's clipper, into
// `poly`, whose fan's pieces are then each set up. Counts the triangle as clipped and its
// pieces; false, the triangle counted outside, if nothing is left.
bool clipCounted(const glm::vec4* c, const std::uint8_t masks[3], const glm::vec3 pRaster[3],
                 const RasterFromNdc& rasterFromNdc, Counts& counts, ClippedPolygon& poly) {
  if (clipTriangle(c, pRaster, masks, rasterFromNdc, poly) == ClipOutcome::Outside) {
    ++counts.outside;
    return false;
  }
  ++counts.clipped;
  if (poly.count < 3) {
    ++counts.outside;
    return false;
  }
  counts.pieces += std::uint64_t(poly.count - 2);
  return true;
}

// The same, then every piece of the fan that can be snapped (forEachSnappablePiece) through
// steps 4.5 to 4.9, one at a time; the triangle counted by its pieces' outcomes (countClipped).
template <typename Draw>
void drawClipped(const glm::vec4* c, const std::uint8_t masks[3], const glm::vec3 pRaster[3],
                 const RasterFromNdc& rasterFromNdc, const RenderJob& job, std::size_t t, Counts& counts,
                 TriangleSetup& setup, Draw& draw) {
  ClippedPolygon poly;
  if (!clipCounted(c, masks, pRaster, rasterFromNdc, counts, poly)) return;
  SetupOutcome outcomes[kMaxClippedVertices];
  int n = 0;
  forEachSnappablePiece(poly, [&](const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2) {
    const glm::vec3 piece[3] = {p0, p1, p2};
    outcomes[n++] = setupAndDraw(piece, job, t, setup, draw);
  });
  countClipped(outcomes, n, counts);
}

// Mode clip for one triangle from its clip-space corners alone: the clip codes and raster
// positions first, as the vertex stage forms them (eightClipped), then drawClipped if a
// corner is outside some plane.
template <typename Draw>
void clipAndDraw(const glm::vec4* c, const RasterFromNdc& rasterFromNdc, const RenderJob& job, std::size_t t,
                 Counts& counts, TriangleSetup& setup, Draw& draw) {
  const std::uint8_t masks[3] = {clipMask(c[0]), clipMask(c[1]), clipMask(c[2])};
  glm::vec3 pRaster[3] = {};
  for (int v = 0; v < 3; ++v)
    if (!masks[v]) pRaster[v] = rasterFromClip(rasterFromNdc, c[v]);  // the vertex stage's arithmetic
  if ((masks[0] | masks[1] | masks[2]) != 0) {
    drawClipped(c, masks, pRaster, rasterFromNdc, job, t, counts, setup, draw);
    return;
  }
  // Only the eye point itself (w = 0, on every plane) divides to a non-finite position.
  if (!snappable(pRaster[0]) || !snappable(pRaster[1]) || !snappable(pRaster[2])) {
    ++counts.outside;
    return;
  }
  countOutcome(setupAndDraw(pRaster, job, t, setup, draw), counts);
}

// Steps 3 to 6 for triangles [first, last): frustum rule (or clipping), divide and
// viewport, snap, cull. Each triangle is counted under its outcome; `draw(setup, t)` gets
// the ones to rasterize (several pieces of one triangle in mode clip). In mode discard the
// vertex stage (vertex_raster.h) has done the per-vertex part already; `corners` (SoupCorners
// or SharedCorners) finds its values.
//
// Mode clip transforms the corners of a triangle it clips (or, below the eight-at-a-time
// setup, judges) to clip space again, from `positions`, with the vertex stage's arithmetic
// (transformToClip, the same bits): why not keep the vertex stage's, a 16-byte record per
// corner of the soup, written to memory each pass for the few triangles that are clipped.
template <typename Corners, typename Draw>
void setupTriangles(const RenderJob& job, const std::vector<std::uint8_t>* discard, const glm::mat4& clipFromWorld,
                    const glm::vec3* positions, const Corners& corners, std::size_t first, std::size_t last,
                    Counts& counts, Draw&& draw) {
  TriangleSetup setup;
  if (job.frustumMode == FrustumMode::Clip) {
    const RasterFromNdc rasterFromNdc = RasterFromNdc::forCanvas(job.width, job.height);
    const auto clip = [&](std::size_t t) {
      clipAndDraw(cornersInClip(clipFromWorld, positions, t).data(), rasterFromNdc, job, t, counts, setup, draw);
    };
#ifdef __AVX2__
    // `corners` holds clipVertices' codes: the triangles inside every plane are set up eight
    // at a time; the ones to clip are handed back, and their pieces set up there too, eight
    // at a time. Each corner's planes and raster position come from the vertex stage.
    const auto clipCoded = [&](std::size_t t, FanPieces& pieces) {
      std::uint8_t masks[3];
      glm::vec3 pRaster[3];
      for (int k = 0; k < 3; ++k) {
        const CornerValues v = corners(3 * t + std::size_t(k));
        masks[k] = std::uint8_t(v.outcode & kClipPlaneBits);
        pRaster[k] = {v.x, v.y, v.z};
      }
      ClippedPolygon poly;
      if (!clipCounted(cornersInClip(clipFromWorld, positions, t).data(), masks, pRaster, rasterFromNdc, counts, poly))
        return;
      const int before = pieces.count;
      forEachSnappablePiece(poly, [&](const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2) {
        pieces.add(p0, p1, p2);
      });
      if (pieces.count == before) ++counts.outside;
    };
    first = setupEightAtATime(corners, nullptr, first, last, job.width, job.height, counts, draw, clipCoded);
#endif
    for (std::size_t t = first; t < last; ++t) clip(t);
    return;
  }
#ifdef __AVX2__
  first = setupEightAtATime(corners, discard ? discard->data() : nullptr, first, last, job.width, job.height, counts,
                            draw);
#endif
  for (std::size_t t = first; t < last; ++t) {
    const CornerValues c[3] = {corners(3 * t), corners(3 * t + 1), corners(3 * t + 2)};
    if ((discard && (*discard)[t]) || (c[0].outcode | c[1].outcode | c[2].outcode) != 0) {
      ++counts.outside;
      continue;
    }
    const glm::vec3 pRaster[3] = {{c[0].x, c[0].y, c[0].z}, {c[1].x, c[1].y, c[1].z}, {c[2].x, c[2].y, c[2].z}};
    const std::int32_t X[3] = {c[0].X, c[1].X, c[2].X}, Y[3] = {c[0].Y, c[1].Y, c[2].Y};
    const SetupOutcome outcome = setupSnapped(X, Y, pRaster, job.width, job.height, setup);
    if (outcome == SetupOutcome::Rasterize) draw(setup, t);
    countOutcome(outcome, counts);
  }
}

// Whether the pass reads the soup's shared form: every distinct position through the vertex
// stage once, into scratch.records, before any triangle. In mode clip only the eight-at-a-time
// setup reads the records; the portable kernel's clipper reads the corners' clip-space
// positions alone.
bool readsShared(const TriangleSoup& soup, [[maybe_unused]] const RenderJob& job) {
#ifdef __AVX2__
  return soup.hasSharedCorners();
#else
  return job.frustumMode != FrustumMode::Clip && soup.hasSharedCorners();
#endif
}

// The shared form's vertices [first, last) through the vertex stage, into `records`.
void sharedVertices(const RenderJob& job, const glm::mat4& clipFromWorld, const RasterFromNdc& rasterFromNdc,
                    const TriangleSoup& soup, std::size_t first, std::size_t last, VertexRecords& records) {
  if (job.frustumMode == FrustumMode::Clip)
    clipVertexRecords(clipFromWorld, rasterFromNdc, soup.sharedPositions.data(), first, last, records);
  else
    rasterizeVertices(clipFromWorld, rasterFromNdc, soup.sharedPositions.data(), first, last, records);
}

// The vertex stage's values for the corners of triangles [first, last), into `out` from 0:
// in mode discard from the world positions; in mode clip with the clip codes (clipVertices),
// which only the eight-at-a-time setup reads.
void batchVertices(const RenderJob& job, const glm::mat4& clipFromWorld, const RasterFromNdc& rasterFromNdc,
                   const TriangleSoup& soup, std::size_t first, std::size_t last, VertexRasterArrays& out) {
  const glm::vec3* positions = soup.positions.data() + 3 * first;
  if (job.frustumMode != FrustumMode::Clip)
    rasterizeVertices(clipFromWorld, rasterFromNdc, positions, 0, 3 * (last - first), out);
  else
    clipVertices(clipFromWorld, rasterFromNdc, positions, 0, 3 * (last - first), out);
}

// One thread: set up a batch of triangles, in order, into a list; then rasterize it; no
// binning. A batch's setups stay in cache (the whole of W4's took 100 MB).
Counts drawBatchByBatch(const TriangleSoup& soup, std::span<const std::uint32_t> colors, const RenderJob& job,
                        const std::vector<std::uint8_t>* discard, Framebuffer& fb, PassScratch& scratch,
                        StageClock& clock, RowRange& drawn) {
  const bool smooth = job.shading == Shading::Smooth;
  const glm::mat4 clipFromWorld = clipFromWorldFloat(job.clipFromEye, job.eyeFromWorld);
  const RasterFromNdc rasterFromNdc = RasterFromNdc::forCanvas(job.width, job.height);
  Counts counts;
  counts.input = soup.input;
  counts.degenerate3d = soup.degenerate3d;
  const bool shared = readsShared(soup, job);
  if (shared) {
    scratch.records.resize(soup.sharedPositions.size());
    sharedVertices(job, clipFromWorld, rasterFromNdc, soup, 0, soup.sharedPositions.size(), scratch.records);
    clock.lap(&StageTimes::vertex);
  }
  for (std::size_t first = 0; first < soup.size(); first += kChunkTriangles) {
    const std::size_t last = std::min(soup.size(), first + kChunkTriangles);
    if (!shared) {
      // The batch's vertices, into arrays that stay in the first-level cache.
      scratch.vertices.resize(3 * kChunkTriangles);
      batchVertices(job, clipFromWorld, rasterFromNdc, soup, first, last, scratch.vertices);
      clock.lap(&StageTimes::vertex);
    }
    // The triangles' setups, handed to `draw`, from the form the vertex stage wrote.
    const auto setUp = [&](auto&& draw) {
      const glm::vec3* positions = soup.positions.data();
      if (shared)
        setupTriangles(job, discard, clipFromWorld, positions,
                       SharedCorners{scratch.records, soup.sharedCorners.data()}, first, last, counts, draw);
      else
        setupTriangles(job, discard, clipFromWorld, positions, SoupCorners{scratch.vertices, 3 * first}, first,
                       last, counts, draw);
    };
    if (!smooth) {
      scratch.batch.clear();
      setUp(BatchSink{&scratch.batch, colors.data()});
      clock.lap(&StageTimes::setup);
      rasterizeBatch(scratch.batch, fb, job.width, counts, drawn);
      clock.lap(&StageTimes::raster);
      continue;
    }
    scratch.setups.clear();
    scratch.setupColors.clear();
    setUp([&](const TriangleSetup& setup, std::size_t t) {
      scratch.setups.push_back(setup);
      scratch.setupColors.push_back(std::uint32_t(t));  // the triangle, for its vertex colours
    });
    clock.lap(&StageTimes::setup);
    for (std::size_t k = 0; k < scratch.setups.size(); ++k) {
      const std::size_t t = scratch.setupColors[k];
      drawn.add(scratch.setups[k].minY, scratch.setups[k].maxY);
      const SmoothColors shade =
          smoothColors(cornersInClip(clipFromWorld, soup.positions.data(), t).data(), &colors[3 * t], job.width, job.height);
      rasterizeSmoothTriangle(scratch.setups[k], shade, fb, counts);
    }
    clock.lap(&StageTimes::raster);
  }
  return counts;
}

}  // namespace

Counts renderPass(const TriangleSoup& soup, std::span<const std::uint32_t> colors, const RenderJob& job,
                  const std::vector<std::uint8_t>* discard, Framebuffer& fb, PassScratch& scratch) {
  StageClock clock(scratch.times);
  const bool smooth = job.shading == Shading::Smooth;
  // Smooth shading is drawn by one thread (its raster is the scalar loop; speed is the flat
  // mode's concern).
  WorkerPool* pool = scratch.pool && scratch.pool->threads() > 1 && !smooth ? scratch.pool : nullptr;
  fb.resize(job.width, job.height, job.depthFormat);
  fb.startPass();
  // Several threads: the stripes of rows (pass_kernel.h), planned first, since the setup bins
  // its triangles by stripe (WorkerPool::forEachAffine gives a thread the same stripes, runs
  // and so cache lines redraw after redraw).
  const int threads = pool ? pool->threads() : 1;
  const std::size_t chunks = std::max<std::size_t>(1, (soup.size() + kChunkTriangles - 1) / kChunkTriangles);
  const std::size_t runs = std::min(chunks, kRunsPerThread * std::size_t(threads));
  std::size_t stripes = 1;
  const auto planStripes = [&](int rowsPerStripe) {
    scratch.stripes.plan(job.height, std::max(1, rowsPerStripe));
    stripes = std::size_t(scratch.stripes.count);
    if (scratch.bins.size() < runs * stripes) scratch.bins.resize(runs * stripes);
  };
  const std::size_t planeBytes = std::size_t(job.width) * (sizeof(std::uint32_t) + sizeof(float));
  const int rows = std::max(kMinStripeRows, int(kStripeBytes / planeBytes));
  // Several threads clear each stripe in phase 3, by the thread that draws it, just before.
  // Where each thread has only kStripesPerThread stripes (a small canvas), they are balanced by
  // the last pass's work; where the canvas has more, a thread done with its own helps with the
  // others', and no balance is needed (balanced, a 1080p canvas's dense rows took more and
  // narrower stripes, its triangles more records).
  const int rowsPerThreadsStripe = job.height / (kStripesPerThread * threads);
  const bool balance = pool && rowsPerThreadsStripe <= rows;
  if (pool) {
    planStripes(std::min(rows, rowsPerThreadsStripe));
    const std::vector<int>& balanced = scratch.nextStripeStarts;
    if (balance && balanced.size() == stripes + 1 && balanced.back() == job.height) scratch.stripes.plan(balanced);
  } else {
    fb.clearRows(0, job.height);
  }
  clock.lap(&StageTimes::clear);

  // Phase 1: a soup's shared form (every distinct position once) to raster space and snapped
  // (readsShared: in mode clip only in the AVX2 and AVX-512 kernels). A soup without one is
  // done batch by batch below, fused with the setup, as is the shared form with one thread.
  const glm::mat4 clipFromWorld = clipFromWorldFloat(job.clipFromEye, job.eyeFromWorld);
  constexpr std::size_t kVertexBlock = 16384;
  const RasterFromNdc rasterFromNdc = RasterFromNdc::forCanvas(job.width, job.height);
  const bool shared = readsShared(soup, job);
  if (shared && pool) {
    const std::size_t distinct = soup.sharedPositions.size();
    scratch.records.resize(distinct);
    forEach(pool, (distinct + kVertexBlock - 1) / kVertexBlock, [&](std::size_t b) {
      sharedVertices(job, clipFromWorld, rasterFromNdc, soup, b * kVertexBlock, std::min(distinct, (b + 1) * kVertexBlock),
                     scratch.records);
    });
  }
  clock.lap(&StageTimes::vertex);

  if (!pool) {
    const StageTimes before = scratch.times ? *scratch.times : StageTimes{};
    RowRange drawn;
    const Counts counts = drawBatchByBatch(soup, colors, job, discard, fb, scratch, clock, drawn);
    fb.finishPass(drawn);
    if (StageTimes* t = scratch.times) {
      t->setupThreads += (t->vertex - before.vertex) + (t->setup - before.setup);
      t->rasterThreads += t->raster - before.raster;
    }
    return counts;
  }
  // Each run's and stripe's own time, when timed: summed after its phase, so no thread
  // writes a shared total.
  const auto timed = [&](std::vector<double>& ms, std::size_t i, auto&& body) {
    if (!scratch.times) return body();
    const auto start = std::chrono::steady_clock::now();
    body();
    ms[i] += millisecondsSince(start);
  };
  const auto sum = [](const std::vector<double>& ms) { return std::accumulate(ms.begin(), ms.end(), 0.0); };

  // Phase 2: triangle setup in runs of consecutive chunks side by side, each run's triangles
  // in order, binned by stripe of rows. In mode discard each chunk's vertices are done
  // first, by the thread that sets it up, into arrays of its own that stay in its
  // first-level cache (all of W4's vertices at once took 63 MB), so the vertex stage's time
  // is counted here, under setup.
  // A triangle binned in every stripe it meets costs a record in each: a scene of long
  // slivers (a cone of two million, say) took 2.3 GB so. Past the budget (checked after each
  // batch of each run: kBinSlack and kBinRecordsPerTriangle records for each triangle set up
  // so far) the bins are given up: each run's triangles go into one batch, and one stripe a
  // thread reads them all.
  std::atomic<std::size_t> binnedBytes{0}, setUpTriangles{0};
  std::atomic<bool> overBudget{false};
  const auto withinBudget = [&](std::size_t addedBytes, std::size_t addedTriangles) {
    const std::size_t bytes = binnedBytes.fetch_add(addedBytes, std::memory_order_relaxed) + addedBytes;
    const std::size_t triangles = setUpTriangles.fetch_add(addedTriangles, std::memory_order_relaxed) + addedTriangles;
    const std::size_t budget = scratch.binBudgetBytes ? scratch.binBudgetBytes
                                                      : kBinSlack + kBinRecordsPerTriangle * sizeof(RasterTriangle) * triangles;
    return bytes <= budget;
  };
  // Returns false if the bins outgrew the budget (byStripe only).
  const auto setUp = [&](bool byStripe) {
    scratch.runCounts.assign(runs, Counts{});
    // One run of chunks, in order, into its bins; returns early once over the budget.
    const auto setUpRun = [&](std::size_t run) {
      RasterBatch* bins = &scratch.bins[run * stripes];
      for (std::size_t k = 0; k < stripes; ++k) bins[k].clear();
      const BatchSink sink{bins, colors.data(), byStripe ? scratch.stripes.ofRow.data() : nullptr};
      std::size_t runBytes = 0;
      for (std::size_t c = chunks * run / runs; c < chunks * (run + 1) / runs; ++c) {
        if (byStripe && c > chunks * run / runs) {
          if (overBudget.load(std::memory_order_relaxed)) return;
          std::size_t bytes = 0;
          for (std::size_t k = 0; k < stripes; ++k)
            bytes += bins[k].triangles.size() * sizeof(RasterTriangle) + bins[k].large.size() * sizeof(TriangleSetup);
          if (!withinBudget(bytes - runBytes, kChunkTriangles)) {
            overBudget.store(true, std::memory_order_relaxed);
            return;
          }
          runBytes = bytes;
        }
        const std::size_t first = c * kChunkTriangles, last = std::min(soup.size(), (c + 1) * kChunkTriangles);
        if (shared) {
          setupTriangles(job, discard, clipFromWorld, soup.positions.data(),
                         SharedCorners{scratch.records, soup.sharedCorners.data()}, first, last, scratch.runCounts[run],
                         sink);
          continue;
        }
        VertexRasterArrays& local = scratch.threadVertices[pool ? std::size_t(pool->place()) : 0];
        batchVertices(job, clipFromWorld, rasterFromNdc, soup, first, last, local);
        setupTriangles(job, discard, clipFromWorld, soup.positions.data(), SoupCorners{local, 3 * first}, first,
                       last, scratch.runCounts[run], sink);
      }
    };
    forEach(pool, runs, [&](std::size_t run) { timed(scratch.runMs, run, [&] { setUpRun(run); }); });
    return !overBudget.load();
  };
  scratch.runMs.assign(runs, 0.0);
  if (!shared) {
    scratch.threadVertices.resize(std::size_t(threads));
    for (VertexRasterArrays& local : scratch.threadVertices) local.resize(3 * kChunkTriangles);
  }
  const bool binned = setUp(true);
  if (!binned) {
    std::vector<RasterBatch>().swap(scratch.bins);  // their memory back
    ++scratch.binOverflows;
    planStripes((job.height + threads - 1) / threads);
    setUp(false);
  }
  clock.lap(&StageTimes::setup);
  if (scratch.times) scratch.times->setupThreads += sum(scratch.runMs);

  // Phase 3: the stripes side by side, each cleared and then drawn by one thread through every
  // run's bin (or unbinned, every run's batch) in run order, so the picture is one thread's.
  // Why the clear is here, not a phase of its own before the setup: a worker woken for the
  // redraw came late for that phase, the caller cleared the worker's stripes too, and the
  // worker then drew them out of the caller's cache.
  scratch.stripeCounts.assign(stripes, Counts{});
  scratch.stripeMs.assign(stripes, 0.0);
  scratch.stripeRows.assign(stripes, RowRange{});
  forEach(pool, stripes, [&](std::size_t k) {
    timed(scratch.stripeMs, k, [&] {
      fb.clearRows(scratch.stripes.first(k), scratch.stripes.end(k));
      rasterizeStripe(&scratch.bins[binned ? k : 0], runs, stripes, scratch.stripes.first(k), scratch.stripes.end(k) - 1,
                      fb, scratch.stripeCounts[k], scratch.stripeRows[k]);
    });
  });
  RowRange drawn;
  for (const RowRange& rows : scratch.stripeRows) drawn.add(rows);
  fb.finishPass(drawn);
  // The next pass's stripes, from this one's work in each (binned only: unbinned, the stripes
  // are one a thread, and every one read every record).
  scratch.nextStripeStarts.clear();
  if (balance && binned) {
    std::vector<double> work(stripes, 0.0);
    for (std::size_t k = 0; k < stripes; ++k) {
      std::size_t records = 0;
      for (std::size_t run = 0; run < runs; ++run) records += scratch.bins[run * stripes + k].triangles.size();
      work[k] = double(scratch.stripeCounts[k].fragmentsTested + kRecordWeightInFragments * records);
    }
    scratch.nextStripeStarts = balancedStripeStarts(scratch.stripes.starts, work, kMinBalancedStripeRows);
  }
  clock.lap(&StageTimes::raster);
  if (scratch.times) scratch.times->rasterThreads += sum(scratch.stripeMs);

  Counts total;
  total.input = soup.input;
  total.degenerate3d = soup.degenerate3d;
  for (const Counts& c : scratch.runCounts) total += c;
  for (const Counts& c : scratch.stripeCounts) total += c;
  return total;
}

void outsideInAnyPass(const TriangleSoup& soup, std::span<const RenderJob> passes, std::vector<std::uint8_t>& outside,
                      PassScratch& scratch) {
  outside.assign(soup.size(), 0);
  struct Pass {
    glm::mat4 clipFromWorld;
    std::shared_ptr<const TriangleSoup> drawn;  // where the triangles are in this pass
    std::uint8_t* sharedCodes = nullptr;  // its soup's shared form: each distinct position's outcode
  };
  std::vector<Pass> discarding;
  for (const RenderJob& job : passes)
    if (job.frustumMode != FrustumMode::Clip)  // each pass in mode clip clips on its own
      discarding.push_back({clipFromWorldFloat(job.clipFromEye, job.eyeFromWorld), passSoup(job, soup)});
  if (discarding.empty()) return;
  // A soup with a shared form (a still one: a moving scene's pass soups have none): each
  // distinct position's outcode once per pass, before the triangles read them by index.
  std::vector<Pass*> shared;
  std::size_t codes = 0;
  for (Pass& pass : discarding)
    if (pass.drawn->hasSharedCorners()) {
      shared.push_back(&pass);
      codes += pass.drawn->sharedPositions.size();
    }
  scratch.sharedCodes.resize(codes);
  codes = 0;
  for (Pass* pass : shared) {
    pass->sharedCodes = scratch.sharedCodes.data() + codes;
    codes += pass->drawn->sharedPositions.size();
  }
  forEach(scratch.pool, shared.size(), [&](std::size_t p) {
    const TriangleSoup& drawn = *shared[p]->drawn;
    outcodeVertices(shared[p]->clipFromWorld, drawn.sharedPositions.data(), 0, drawn.sharedPositions.size(),
                    shared[p]->sharedCodes);
  });
  // Blocks of triangles side by side, each through every pass: a block's outcodes stay in
  // the first-level cache, and each triangle's flag is one thread's.
  const std::size_t blocks = (soup.size() + kChunkTriangles - 1) / kChunkTriangles;
  scratch.threadCodes.resize(scratch.pool ? std::size_t(scratch.pool->threads()) : 1);
  for (std::vector<std::uint8_t>& codes : scratch.threadCodes) codes.resize(3 * kChunkTriangles);
  forEach(scratch.pool, blocks, [&](std::size_t b) {
    const std::size_t first = b * kChunkTriangles, last = std::min(soup.size(), first + kChunkTriangles);
    std::vector<std::uint8_t>& codes = scratch.threadCodes[scratch.pool ? std::size_t(scratch.pool->place()) : 0];
    for (const Pass& pass : discarding) {
      if (const std::uint8_t* c = pass.sharedCodes) {
        const std::uint32_t* corner = pass.drawn->sharedCorners.data();
        for (std::size_t t = first; t < last; ++t)
          outside[t] |= std::uint8_t((c[corner[3 * t]] | c[corner[3 * t + 1]] | c[corner[3 * t + 2]]) != 0);
        continue;
      }
      outcodeVertices(pass.clipFromWorld, pass.drawn->positions.data() + 3 * first, 0, 3 * (last - first), codes.data());
      for (std::size_t t = first; t < last; ++t) {
        const std::size_t i = 3 * (t - first);
        outside[t] |= std::uint8_t((codes[i] | codes[i + 1] | codes[i + 2]) != 0);
      }
    }
  });
}

void toRgb8Pixels(const Framebuffer& fb, std::uint8_t* rgb, std::size_t first, std::size_t last);

void toRgb8(const Framebuffer& fb, std::vector<std::uint8_t>& rgb) {
  rgb.resize(3 * fb.color.size());
  toRgb8Pixels(fb, rgb.data(), 0, fb.color.size());
}

void toRgb8Pixels(const Framebuffer& fb, std::uint8_t* rgb, std::size_t first, std::size_t last) {
  const std::size_t n = last - first;
  const std::uint32_t* in = fb.color.data() + first;
  std::uint8_t* out = rgb + 3 * first;
  std::size_t i = 0;
#ifdef __AVX2__
  // Four pixels per shuffle: 12 bytes of each 16-byte store are theirs, the other 4 are
  // overwritten by the next store (the compiler's own loop moved a byte at a time: 6% of W1).
  const __m128i toRgb = _mm_setr_epi8(2, 1, 0, 6, 5, 4, 10, 9, 8, 14, 13, 12, -1, -1, -1, -1);
  for (; i + 6 <= n; i += 4) {  // the store reaches 16 bytes: 5 pixels and a third, so stop 6 before the end
    const __m128i packed = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + i));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 3 * i), _mm_shuffle_epi8(packed, toRgb));
  }
#endif
  for (; i < n; ++i) {
    out[3 * i + 0] = std::uint8_t(in[i] >> 16);
    out[3 * i + 1] = std::uint8_t(in[i] >> 8);
    out[3 * i + 2] = std::uint8_t(in[i]);
  }
}

void addPlanes(const Framebuffer& fb, std::size_t first, std::size_t last, std::uint64_t* colorSum, double* depthSum,
               bool start) {
  addPlanesToSums(fb, first, last, colorSum, depthSum, start);
}

void resolvePasses(const std::uint64_t* colorSum, const double* depthSum, std::size_t n, std::uint32_t passes,
                   std::uint8_t* rgb, float* depth) {
  resolveSums(colorSum, depthSum, n, passes, rgb, depth);
}

}  // namespace zbuf::ZBUF_KERNEL_NAMESPACE
