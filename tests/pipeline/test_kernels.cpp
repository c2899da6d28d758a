// The pass kernel is compiled once per CPU level (render/pass_kernel.h): the x86-64-v3 build
// (AVX2 and FMA, eight pixels at a time) and the x86-64-v4 build (the same source for AVX-512)
// must give the portable build's bits exactly, in every depth format.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <limits>
#include <random>
#include <thread>
#include <tuple>

#include "renderer/pipeline/frustum_rule.h"
#include "renderer/pipeline/raster_batch.h"
#include "renderer/render/pass_kernel.h"
#include "renderer/render/software_renderer.h"
#include "renderer/scene/generators.h"
#include "renderer/scene/triangle_colors.h"
#include "renderer/scene/triangulate.h"
#include "renderer/view/sample_offsets.h"
#include "renderer/view/view.h"
#include "renderer/io/stopwatch.h"

using namespace zbuf;

namespace {

// The x86-64-v3 and v4 kernels this CPU runs; a test that compares them with the portable
// kernel and finds none says so with kNoFastKernel.
std::vector<const PassKernel*> fastKernels() {
  std::vector<const PassKernel*> fast;
  for (const PassKernel* k : {x86_64_v3PassKernel(), x86_64_v4PassKernel()})
    if (k) fast.push_back(k);
  return fast;
}
constexpr const char* kNoFastKernel =
    "skipped: this CPU has no x86-64-v3 (AVX2, FMA): only the portable kernel exists here";

// Two passes that must agree: counts, colour and both depth planes, bit for bit.
void checkSamePass(const Counts& ca, const Framebuffer& a, const Counts& cb, const Framebuffer& b) {
  CHECK(ca == cb);
  CHECK(a.color == b.color);
  CHECK(a.depthZ24 == b.depthZ24);
  CHECK(a.depthF32 == b.depthF32);
}

// `spec` seen by `view`, drawn by the portable kernel and by `fast`: the two passes must agree,
// and the fast one must have written more than `minWritten` fragments; its framebuffer back.
Framebuffer drawAndCompare(const PassKernel* fast, const char* spec, const ViewParams& view, DepthFormat format,
                           std::uint64_t minWritten) {
  CAPTURE(spec, toString(format));
  const TriangleSoup soup = triangulate(generateScene(spec));
  const std::vector<std::uint32_t> colors = triangleColors(soup, ColorMode::Random);
  const ViewMatrices m = makeViewMatrices(view, std::nullopt);
  const RenderJob job{view.width, view.height, m.eyeFromWorld, m.clipFromEye, format};
  Framebuffer a, b;
  PassScratch sa, sb;
  const Counts ca = portablePassKernel().run(soup, colors, job, nullptr, a, sa);
  const Counts cb = fast->run(soup, colors, job, nullptr, b, sb);
  checkSamePass(ca, a, cb, b);
  CHECK(cb.fragmentsWritten > minWritten);
  return b;
}

void checkFramebuffersAgree(const PassKernel* fast) {
  const char* specs[] = {"random:20000:seed=4", "random:3000:seed=5:size=0.6", "sphere:80x40", "grid:30x20"};
  ViewParams view;
  view.width = 333, view.height = 217, view.rx = 20, view.ry = 40;
  for (const char* spec : specs) {
    for (DepthFormat format : {DepthFormat::Z24, DepthFormat::F32}) {
      const Framebuffer b = drawAndCompare(fast, spec, view, format, 1000);
      std::vector<std::uint8_t> rgbA, rgbB;  // 333 x 217 pixels: the four-at-a-time loop has a tail
      portablePassKernel().toRgb8(b, rgbA);
      fast->toRgb8(b, rgbB);
      CHECK(rgbA == rgbB);
    }
  }
}

void checkFrustumStraddlersAgree(const PassKernel* fast) {
  // 10,007 triangles: the eight-at-a-time setup and its scalar tail both run, in batches.
  const TriangleSoup soup = triangulate(generateScene("random:10007:seed=12:size=0.4"));
  const std::vector<std::uint32_t> colors = triangleColors(soup, ColorMode::Random);
  ViewParams view;
  view.width = 203, view.height = 151, view.fov = 18, view.rz = 30;
  const std::vector<RenderJob> passes = samplePasses(view, std::nullopt, 4, DepthFormat::Z24);
  std::vector<std::uint8_t> discard;
  PassScratch flags;
  portablePassKernel().outsideInAnyPass(soup, passes, discard, flags);
  const std::vector<std::uint8_t>* none = nullptr;
  for (const std::vector<std::uint8_t>* d : {none, static_cast<const std::vector<std::uint8_t>*>(&discard)}) {
    CAPTURE(d != nullptr);
    Framebuffer a, b;
    PassScratch sa, sb;
    const Counts ca = portablePassKernel().run(soup, colors, passes[1], d, a, sa);
    const Counts cb = fast->run(soup, colors, passes[1], d, b, sb);
    checkSamePass(ca, a, cb, b);
    CHECK(cb.outside > 1000);
    CHECK(cb.rasterized > 1000);
    CHECK(cb.backfacing > 1000);
  }
}

// Triangles whose boxes are 17 to 63 pixels wide, many of them cut by the canvas's right
// edge: the x86-64-v3 raster shades only each row's covered run, in spans that start anywhere
// in the box and end past it or past the canvas; the x86-64-v4 one goes sixteen pixels a step.
void checkWideSmallBoxesAgree(const PassKernel* fast) {
  ViewParams view;
  view.width = 301, view.height = 199, view.tx = 1.5, view.ry = 15;  // the scene across the right edge
  for (const char* spec : {"random:3000:seed=12:size=0.25", "random:1200:seed=13:size=0.4"})
    for (DepthFormat format : {DepthFormat::Z24, DepthFormat::F32}) drawAndCompare(fast, spec, view, format, 10000);
}

// A point of the cube [-1, 1]^3 for the seeded cases, x, y and z drawn in that order (one draw
// per statement: the order of a call's arguments is unspecified).
glm::vec3 pointInCube(std::mt19937& rng) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  const float x = unit(rng), y = unit(rng), z = unit(rng);
  return {x, y, z};
}

}  // namespace

TEST_CASE("the x86-64-v3 kernel and the portable kernel give identical framebuffers", "[raster][kernels]") {
  if (const PassKernel* fast = x86_64_v3PassKernel()) return checkFramebuffersAgree(fast);
  WARN(kNoFastKernel);
}

TEST_CASE("the x86-64-v4 kernel and the portable kernel give identical framebuffers", "[raster][kernels]") {
  if (const PassKernel* fast = x86_64_v4PassKernel()) return checkFramebuffersAgree(fast);
  WARN("skipped: this CPU has no x86-64-v4 (AVX-512): that kernel cannot run here");
}

TEST_CASE("the x86-64-v3 kernel draws boxes 17 to 63 pixels wide as the portable kernel does, at the canvas's right edge too", "[raster][kernels]") {
  if (const PassKernel* fast = x86_64_v3PassKernel()) return checkWideSmallBoxesAgree(fast);
  WARN(kNoFastKernel);
}

TEST_CASE("the x86-64-v4 kernel draws boxes 17 to 63 pixels wide as the portable kernel does, at the canvas's right edge too", "[raster][kernels]") {
  if (const PassKernel* fast = x86_64_v4PassKernel()) return checkWideSmallBoxesAgree(fast);
  WARN("skipped: this CPU has no x86-64-v4 (AVX-512): that kernel cannot run here");
}

TEST_CASE("the x86-64-v3 kernel agrees where many triangles straddle the frustum, with sample passes' discard flags", "[raster][kernels][frustum]") {
  if (const PassKernel* fast = x86_64_v3PassKernel()) return checkFrustumStraddlersAgree(fast);
  WARN(kNoFastKernel);
}

TEST_CASE("the x86-64-v4 kernel agrees where many triangles straddle the frustum, with sample passes' discard flags", "[raster][kernels][frustum]") {
  if (const PassKernel* fast = x86_64_v4PassKernel()) return checkFrustumStraddlersAgree(fast);
  WARN("skipped: this CPU has no x86-64-v4 (AVX-512): that kernel cannot run here");
}

TEST_CASE("the picture and the counts are identical for 1, 2, 4 and 8 threads, and across runs", "[raster][threads]") {
  // One pass: the threads share it in stripes of rows; three: they draw whole passes side
  // by side.
  for (const char* spec : {"random:30000:seed=8", "sphere:120x60", "random:2000:seed=9:size=0.8"})
  for (int samples : {1, 3}) {
    CAPTURE(spec, samples);
    const TriangleSoup soup = triangulate(generateScene(spec));
    const std::vector<std::uint32_t> colors = triangleColors(soup, ColorMode::Random);
    ViewParams view;
    view.width = 517, view.height = 301, view.ry = 33;
    const std::vector<RenderJob> passes = samplePasses(view, std::nullopt, samples, DepthFormat::Z24);
    SoftwareRenderer one(1);
    one.redraw(soup, colors, passes);
    const RenderResult reference = one.result();
    for (int threads : {2, 4, 8}) {
      CAPTURE(threads);
      SoftwareRenderer many(threads);
      REQUIRE(many.threads() == threads);
      for (int run = 0; run < 3; ++run) {
        many.redraw(soup, colors, passes);
        const RenderResult r = many.result();
        CHECK(r.rgb == reference.rgb);
        CHECK(many.rgb() == one.rgb());  // the redraw's own RGB8, converted by the threads too
        CHECK(r.depth == reference.depth);
        CHECK(r.counts == reference.counts);
        CHECK(r.passCounts == reference.passCounts);
        CHECK(many.framebuffer().depthZ24 == one.framebuffer().depthZ24);  // the last pass's
      }
    }
  }
}

TEST_CASE("a small canvas's stripes move to where the last redraw's work was, and the picture stays the same", "[raster][threads][stripes]") {
  // W1's scene at 300 x 300: its triangles crowd the middle rows, so four stripes of 75 rows
  // hold very different work; balanced, the middle ones narrow.
  const TriangleSoup soup = triangulate(generateScene("random:10000:seed=1"));
  const std::vector<std::uint32_t> colors = triangleColors(soup, ColorMode::Random);
  ViewParams first, second;
  first.width = second.width = first.height = second.height = 300;
  second.rx = 40, second.ry = 25;  // a turned view: its work elsewhere
  for (const ViewParams* view : {&first, &second}) {
    CAPTURE(view == &second);
    const RenderJob job = samplePasses(*view, std::nullopt, 1, DepthFormat::Z24)[0];
    SoftwareRenderer one(1);
    one.redraw(soup, colors, job);
    SoftwareRenderer two(2);
    const std::vector<int> uniform{0, 75, 150, 225, 300};
    two.redraw(soup, colors, job);
    CHECK(two.stripeStarts() == uniform);  // the first redraw has nothing to go by
    for (int redraw = 0; redraw < 3; ++redraw) {
      CAPTURE(redraw);
      two.redraw(soup, colors, job);
      CHECK(two.stripeStarts() != uniform);
      CHECK(two.rgb() == one.rgb());
      CHECK(two.framebuffer().depthZ24 == one.framebuffer().depthZ24);
      CHECK(two.result().counts == one.result().counts);
    }
    CHECK(two.stripesSettled());  // the same view planned the same way from the third redraw on
    const std::vector<int>& s = two.stripeStarts();
    CHECK(s[2] - s[1] < 75);  // a middle stripe narrowed
  }
}

TEST_CASE("a 1080p canvas shared in more stripes than two a thread draws the one-thread picture, depth and counts", "[raster][threads][stripes]") {
  // W3's scene: at 1920 x 1080 a stripe holds about kStripeBytes of the planes, so each thread
  // has several stripes of equal rows, unbalanced, and takes the others' when done with its
  // own; many triangles straddle two stripes.
  const TriangleSoup soup = triangulate(generateScene("random:100000:seed=3:size=0.03"));
  const std::vector<std::uint32_t> colors = triangleColors(soup, ColorMode::Random);
  ViewParams view;
  view.width = 1920, view.height = 1080;
  const RenderJob job = samplePasses(view, std::nullopt, 1, DepthFormat::Z24)[0];
  SoftwareRenderer one(1);
  one.redraw(soup, colors, job);
  for (int threads : {2, 3}) {
    CAPTURE(threads);
    SoftwareRenderer many(threads);
    for (int redraw = 0; redraw < 2; ++redraw) {
      many.redraw(soup, colors, job);
      const std::vector<int>& starts = many.stripeStarts();
      CHECK(int(starts.size()) - 1 > kStripesPerThread * threads);
      CHECK(starts[1] == starts[2] - starts[1]);  // equal rows: not balanced
      CHECK(many.rgb() == one.rgb());
      CHECK(many.framebuffer().depthZ24 == one.framebuffer().depthZ24);
      CHECK(many.result().counts == one.result().counts);
    }
  }
}

// A canvas as wide as makes a stripe 64 rows (kStripeBytes of the two planes), so that one 601
// rows high has ten stripes whatever that size: the sliver tests below need them.
constexpr int kTenStripesWidth = int(kStripeBytes / (64 * (sizeof(std::uint32_t) + sizeof(float))));

TEST_CASE("a scene of long slivers that outgrows the stripe bins is drawn by one thread, to the same picture and counts", "[raster][threads]") {
  // A cone of 100,000 slices seen from the side: each side triangle is a sliver from the base
  // to the apex across most of the ten stripes, binned in each. With fewer stripes the slivers'
  // records come near the budget, and whether a check before some batch finds them over it
  // depends on how the two threads' setups interleave.
  const TriangleSoup slivers = triangulate(generateScene("cone:1,2,100000x1"));
  const TriangleSoup ordinary = triangulate(generateScene("random:30000:seed=8"));
  ViewParams view;
  view.width = kTenStripesWidth, view.height = 601, view.rx = 80;
  const RenderJob job = samplePasses(view, std::nullopt, 1, DepthFormat::Z24)[0];
  for (const TriangleSoup* soup : {&slivers, &ordinary}) {
    const bool fan = soup == &slivers;
    CAPTURE(fan);
    const std::vector<std::uint32_t> colors = triangleColors(*soup, ColorMode::Random);
    SoftwareRenderer one(1), two(2);
    one.redraw(*soup, colors, job);
    two.redraw(*soup, colors, job);
    CHECK(two.binOverflows() == (fan ? 1u : 0u));
    CHECK(two.rgb() == one.rgb());
    CHECK(two.framebuffer().depthZ24 == one.framebuffer().depthZ24);
    CHECK(two.result().counts == one.result().counts);
    CHECK(one.result().counts.fragmentsTested > 10000);  // it drew something
  }
}

TEST_CASE("a redraw leaves nothing of the one before it, binned or not, on one to three threads", "[raster][threads]") {
  // Each stripe is cleared by the thread that draws it, in the raster phase: a stripe left
  // uncleared would keep the first view's pixels and depths. The slivers overflow the bins
  // (on a canvas of ten stripes, as in the test above), so their stripes are planned a second
  // time.
  const TriangleSoup slivers = triangulate(generateScene("cone:1,2,100000x1"));
  const TriangleSoup ordinary = triangulate(generateScene("random:30000:seed=8"));
  ViewParams first, second;
  first.width = second.width = kTenStripesWidth, first.height = second.height = 601;
  first.rx = 80, second.rx = 10, second.ry = 70;
  const RenderJob a = samplePasses(first, std::nullopt, 1, DepthFormat::Z24)[0];
  const RenderJob b = samplePasses(second, std::nullopt, 1, DepthFormat::Z24)[0];
  for (const TriangleSoup* soup : {&slivers, &ordinary}) {
    CAPTURE(soup == &slivers);
    const std::vector<std::uint32_t> colors = triangleColors(*soup, ColorMode::Random);
    SoftwareRenderer fresh(1);
    fresh.redraw(*soup, colors, b);
    for (int threads : {1, 2, 3}) {
      CAPTURE(threads);
      SoftwareRenderer r(threads);
      r.redraw(*soup, colors, a);
      const std::vector<std::uint8_t> firstRgb = r.rgb();
      r.redraw(*soup, colors, b);
      CHECK(r.rgb() != firstRgb);  // the views differ
      CHECK(r.rgb() == fresh.rgb());
      CHECK(r.framebuffer().depthZ24 == fresh.framebuffer().depthZ24);
      CHECK(r.counts() == fresh.counts());
      // The first view's pass at least (the side view of the test above) was drawn unbinned.
      if (threads > 1) CHECK((soup == &slivers ? r.binOverflows() >= 1 : r.binOverflows() == 0));
    }
  }
}

TEST_CASE("a redraw clears and converts only the rows the one before drew, and leaves none of them behind", "[raster][clear]") {
  // A sphere moved up, down, out of sight and back, so that each redraw's rows differ from the
  // last one's (Framebuffer::dirty): any row a redraw failed to clear or to convert would keep
  // the earlier view's colour or depth, where a fresh renderer draws the background.
  // The accumulator adds undrawn rows as kClearDepth, unread: a cleared pixel's in either format.
  for (DepthFormat format : {DepthFormat::Z24, DepthFormat::F32}) {
    Framebuffer cleared;
    cleared.reset(3, 2, format);
    for (float z : cleared.depthAsFloat()) CHECK(double(z) == kClearDepth);
  }
  const TriangleSoup soup = triangulate(generateScene("sphere:40x20"));
  ViewParams view;
  view.width = 201, view.height = 157;
  const double heights[] = {1.3, -1.4, 0, 9, -1.2, 1.3};  // 9: nothing in sight
  for (Shading shading : {Shading::Flat, Shading::Smooth})
    for (DepthFormat format : {DepthFormat::Z24, DepthFormat::F32})
      for (int samples : {1, 3})
        for (int threads : {1, 2, 3}) {
          CAPTURE(shading == Shading::Smooth, toString(format), samples, threads);
          const std::vector<std::uint32_t> colors = shading == Shading::Smooth ? vertexColors(soup, ColorMode::Random)
                                                                               : triangleColors(soup, ColorMode::Random);
          SoftwareRenderer r(threads);
          std::vector<int> litRows;  // per view, how many rows hold a drawn pixel
          for (double ty : heights) {
            CAPTURE(ty);
            view.ty = ty;
            std::vector<RenderJob> passes = samplePasses(view, std::nullopt, samples, format);
            for (RenderJob& p : passes) p.shading = shading;
            r.redraw(soup, colors, passes);
            SoftwareRenderer fresh(1);
            fresh.redraw(soup, colors, passes);
            REQUIRE(r.rgb() == fresh.rgb());
            CHECK(r.depth() == fresh.depth());
            CHECK(r.framebuffer().depthZ24 == fresh.framebuffer().depthZ24);
            CHECK(r.framebuffer().depthF32 == fresh.framebuffer().depthF32);
            CHECK(r.framebuffer().color == fresh.framebuffer().color);
            if (samples > 1) {
              // The average as the reference takes it, from each pass's whole RGB8 and depth
              // (SampleAccumulator::add of images), which reads no dirty rows; each pass
              // with the flags of the frustum rule across passes, as the renderer draws it.
              std::vector<std::uint8_t> outside;
              PassScratch flags;
              portablePassKernel().outsideInAnyPass(soup, passes, outside, flags);
              SampleAccumulator whole;
              whole.reset(view.width, view.height);
              for (const RenderJob& p : passes) {
                Framebuffer fb;
                PassScratch scratch;
                portablePassKernel().run(soup, colors, p, &outside, fb, scratch);
                std::vector<std::uint8_t> passRgb;
                portablePassKernel().toRgb8(fb, passRgb);
                whole.add(passRgb, fb.depthAsFloat());
              }
              std::vector<std::uint8_t> rgb;
              std::vector<float> depth;
              whole.resolve(rgb, depth);
              CHECK(r.rgb() == rgb);
              CHECK(r.depth() == depth);
            }
            int lit = 0;
            for (int y = 0; y < view.height; ++y) {
              const auto row = r.rgb().begin() + 3 * std::ptrdiff_t(y) * view.width;
              lit += std::any_of(row, row + 3 * view.width, [](std::uint8_t c) { return c != 0; });
            }
            litRows.push_back(lit);
          }
          // The views are what they are meant to be: bands of rows, and one of none.
          CHECK(litRows[0] > 20);
          CHECK(litRows[0] < view.height / 2);
          CHECK(litRows[1] > 20);
          CHECK(litRows[1] < view.height / 2);
          CHECK(litRows[3] == 0);
        }
  // The planes' shape changes: the new rows of a larger canvas, or the other depth plane,
  // hold nothing the clear did not write.
  SoftwareRenderer r(1);
  const std::vector<std::uint32_t> colors = triangleColors(soup, ColorMode::Random);
  for (auto [width, height, format] : {std::tuple{201, 157, DepthFormat::Z24}, std::tuple{157, 201, DepthFormat::Z24},
                                       std::tuple{157, 201, DepthFormat::F32}, std::tuple{300, 250, DepthFormat::F32},
                                       std::tuple{300, 250, DepthFormat::Z24}}) {
    CAPTURE(width, height, toString(format));
    view.width = width, view.height = height, view.ty = 0.5;
    const std::vector<RenderJob> passes = samplePasses(view, std::nullopt, 1, format);
    r.redraw(soup, colors, passes);
    SoftwareRenderer fresh(1);
    fresh.redraw(soup, colors, passes);
    CHECK(r.rgb() == fresh.rgb());
    CHECK(r.framebuffer().depthZ24 == fresh.framebuffer().depthZ24);
    CHECK(r.framebuffer().depthF32 == fresh.framebuffer().depthF32);
  }
}

TEST_CASE("each kernel's frustum rule across passes flags exactly the triangles the core's flags", "[pipeline][frustum][kernels]") {
  // Triangles straddling the frustum, behind the eye, and with NaN and infinite vertices; a
  // count that is not a multiple of eight, so the kernels' scalar tails run too.
  TriangleSoup soup = triangulate(generateScene("random:3001:seed=9:size=0.8"));
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  soup.positions[4].y = nan;
  soup.positions[17].z = inf;
  soup.positions[30] = {0, 0, 4.99f};  // about the eye point of the default view
  ViewParams view;
  view.width = 120, view.height = 90, view.fov = 30;
  const std::vector<RenderJob> passes = samplePasses(view, std::nullopt, 8, DepthFormat::Z24);
  const std::vector<std::uint8_t> expected = outsideInAnyPass(soup, passes);
  std::size_t flagged = 0;
  for (std::uint8_t f : expected) flagged += f;
  CHECK(flagged > 100);
  CHECK(flagged < soup.size() - 100);
  std::vector<const PassKernel*> kernels = {&portablePassKernel()};
  for (const PassKernel* fast : {x86_64_v3PassKernel(), x86_64_v4PassKernel()})
    if (fast) kernels.push_back(fast);
  TriangleSoup shared = soup;
  shared.shareCorners(1.0);  // the same positions, NaN and infinity too, read through the index
  REQUIRE(shared.hasSharedCorners());
  WorkerPool pool(2);
  for (const PassKernel* k : kernels)
    for (const TriangleSoup* s : {&soup, &shared})
      for (WorkerPool* threads : {static_cast<WorkerPool*>(nullptr), &pool}) {
        CAPTURE(k->name, s == &shared, threads != nullptr);
        PassScratch scratch;
        scratch.pool = threads;
        std::vector<std::uint8_t> outside;
        k->outsideInAnyPass(*s, passes, outside, scratch);
        CHECK(outside == expected);
      }
}

TEST_CASE("preparing at load changes no picture, count or depth of the redraws after it", "[render][prepare]") {
  const TriangleSoup soup = triangulate(generateScene("random:5000:seed=2"));
  const std::vector<std::uint32_t> colors = triangleColors(soup, ColorMode::Random);
  ViewParams view;
  view.width = 150, view.height = 110;
  for (int samples : {1, 4}) {
    for (FrustumMode mode : {FrustumMode::Discard, FrustumMode::Clip}) {
      CAPTURE(samples, int(mode));
      std::vector<RenderJob> passes = samplePasses(view, std::nullopt, samples, DepthFormat::Z24);
      for (RenderJob& p : passes) p.frustumMode = mode;
      SoftwareRenderer cold, prepared;
      cold.redraw(soup, colors, passes);
      prepared.prepare(soup, colors, passes);
      prepared.redraw(soup, colors, passes);
      CHECK(prepared.counts() == cold.counts());
      CHECK(prepared.rgb() == cold.rgb());
      CHECK(prepared.depth() == cold.depth());
      CHECK(prepared.counts().rasterized > 1000);
    }
  }
}

// The stage-time tests' scene: 20,000 random triangles at 300 x 300, in `samples` passes.
struct TimedScene {
  TriangleSoup soup = triangulate(generateScene("random:20000:seed=1"));
  std::vector<std::uint32_t> colors = triangleColors(soup, ColorMode::Random);
  std::vector<RenderJob> passes;
  explicit TimedScene(int samples) {
    ViewParams view;
    view.width = 300, view.height = 300;
    passes = samplePasses(view, std::nullopt, samples, DepthFormat::Z24);
  }
  const Counts& redraw(SoftwareRenderer& r) const { return r.redraw(soup, colors, passes); }
};

TEST_CASE("a redraw's stage times are each non-negative and together within its wall time", "[render][stages]") {
  const TimedScene scene(3);
  SoftwareRenderer r;
  const auto t0 = std::chrono::steady_clock::now();
  scene.redraw(r);
  const double wallMs = millisecondsSince(t0);
  const StageTimes& s = r.stageTimes();
  for (double v : {s.clear, s.frustum, s.vertex, s.setup, s.raster, s.resolve}) CHECK(v >= 0);
  CHECK(s.raster > 0);
  CHECK(s.setup > 0);
  CHECK(s.total() <= wallMs);
}

TEST_CASE("the setup's and raster's thread times are their stage times with one thread, and within threads x wall with two", "[render][stages][threads]") {
  const TimedScene scene(1);
  SoftwareRenderer one(1);
  scene.redraw(one);
  const StageTimes& s1 = one.stageTimes();
  // setupThreads is the batches' vertex laps and the setup: a lap of the vertex stage before
  // the batches (mode clip's transform; next to nothing here, 14 us under the sanitizers) is
  // in vertex but not in setupThreads. Bounds, not a margin, so no clock's noise can fail it.
  REQUIRE(s1.setup > 0);
  CHECK(s1.setupThreads >= s1.setup - 1e-9);
  CHECK(s1.setupThreads <= s1.vertex + s1.setup + 1e-9);
  CHECK(s1.rasterThreads == Approx(s1.raster).margin(1e-9));
  SoftwareRenderer two(2);
  scene.redraw(two);
  const StageTimes& s2 = two.stageTimes();
  REQUIRE(two.threadsUsed() == 2);
  // Every run and stripe is timed inside its phase, so two threads' sum can not pass twice
  // the phase's wall time (a small allowance for the clock's reads).
  CHECK(s2.setupThreads > 0);
  CHECK(s2.rasterThreads > 0);
  CHECK(s2.setupThreads <= 2 * s2.setup + 0.01);
  CHECK(s2.rasterThreads <= 2 * s2.raster + 0.01);
}

// The thread-choice tests' scenes at 300 x 300: W2 (a closed sphere: 22,000 fragments, small
// by kColdShareFragments) and W1 (random triangles: 110,000), each with one thread's picture.
struct ChoiceScene {
  const char* spec;
  bool small = spec[0] == 's';
  TriangleSoup soup = triangulate(generateScene(spec));
  std::vector<std::uint32_t> colors = triangleColors(soup, ColorMode::Random);
  RenderJob job = [] {
    ViewParams view;
    view.width = 300, view.height = 300;
    return samplePasses(view, std::nullopt, 1, DepthFormat::Z24)[0];
  }();
  SoftwareRenderer one{1};
  explicit ChoiceScene(const char* s) : spec(s) { one.redraw(soup, colors, job); }
  void redraw(SoftwareRenderer& r) const { r.redraw(soup, colors, job); }
  void prepare(SoftwareRenderer& r) const { r.prepare(soup, colors, std::span<const RenderJob>(&job, 1)); }
  void checkSameAsOneThread(const SoftwareRenderer& r) const {
    CHECK(r.rgb() == one.rgb());
    CHECK(r.counts() == one.counts());
  }
};

// body(scene, a renderer with threads 0) for each scene; skipped with one hardware thread.
template <typename Body>
void forEachChoiceScene(Body&& body) {
  if (SoftwareRenderer(0).threads() < 2) {
    WARN("skipped: one hardware thread here: threads 0 means one thread");
    return;
  }
  for (const char* spec : {"sphere:100x51", "random:10000:seed=1"}) {
    CAPTURE(spec);
    const ChoiceScene s(spec);
    SoftwareRenderer chooser(0);
    body(s, chooser);
  }
}

TEST_CASE("with threads 0 a pass small by its last redraw's fragments is drawn by one thread when the workers sleep", "[render][threads]") {
  forEachChoiceScene([](const ChoiceScene& s, SoftwareRenderer& chooser) {
    s.redraw(chooser);
    CHECK(chooser.threadsUsed() == 2);  // the first redraw: nothing known yet, 10,000 triangles share
    CHECK((chooser.counts().fragmentsTested < SoftwareRenderer::kColdShareFragments) == s.small);
    chooser.rest();  // as after a while with nothing to draw
    // rest() asks the workers to sleep; on a loaded machine one may take a while to be
    // scheduled and block, so wait until they all have (a fixed sleep was flaky under
    // sanitizers with other tests on both cores).
    for (int wait = 0; wait < 5000 && !chooser.workersAsleep(); ++wait)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    REQUIRE(chooser.workersAsleep());
    std::this_thread::sleep_for(WorkerPool::kSpin * 3);
    s.redraw(chooser);
    CHECK(chooser.threadsUsed() == (s.small ? 1 : 2));
    // Right after another: shared, as in a loop of redraws. A few tries, since a test thread
    // preempted for longer than the spin between the two would rightly be cold.
    bool shared = false;
    for (int attempt = 0; attempt < 5 && !shared; ++attempt) {
      s.redraw(chooser);
      shared = chooser.threadsUsed() == 2;
    }
    CHECK(shared);
    s.checkSameAsOneThread(chooser);
  });
}

TEST_CASE("waking the threads before a redraw leaves a pass small by the cold rule to one thread", "[render][threads]") {
  // The viewer's render thread wakes the workers before it times a redraw
  // (SoftwareRenderer::wake): only where the redraw would share them anyway, so that a small
  // pass is drawn as a Redraw press finds it (by one thread), not by a second thread still cold.
  forEachChoiceScene([](const ChoiceScene& s, SoftwareRenderer& chooser) {
    s.redraw(chooser);
    chooser.rest();
    for (int wait = 0; wait < 5000 && !chooser.workersAsleep(); ++wait)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    REQUIRE(chooser.workersAsleep());
    std::this_thread::sleep_for(WorkerPool::kSpin * 3);
    chooser.wake(s.soup, std::span<const RenderJob>(&s.job, 1));
    if (s.small) CHECK(chooser.workersAsleep());  // a small pass wakes no one
    s.redraw(chooser);
    CHECK(chooser.threadsUsed() == (s.small ? 1 : 2));
    s.checkSameAsOneThread(chooser);
  });
}

TEST_CASE("after preparing at load the workers sleep, and the first redraw is drawn as a Redraw button's press would be", "[render][threads][prepare]") {
  forEachChoiceScene([](const ChoiceScene& s, SoftwareRenderer& chooser) {
    s.prepare(chooser);
    CHECK(chooser.threadsUsed() == (s.small ? 1 : 2));  // prepare's last redraw: the path the next one takes
    // Asleep at once (WorkerPool::rest), not after their spin: the redraw after prepare is
    // cold. A few tries, since a worker woken spuriously would be awake for it.
    bool asExpected = false;
    for (int attempt = 0; attempt < 5 && !asExpected; ++attempt) {
      if (attempt > 0) s.prepare(chooser);
      s.redraw(chooser);  // not right after another: prepare's does not count
      asExpected = chooser.threadsUsed() == (s.small ? 1 : 2);
    }
    CHECK(asExpected);
    s.checkSameAsOneThread(chooser);
  });
}

TEST_CASE("mode clip and an f32 depth buffer give the same picture and counts for 1, 2 and 3 threads", "[raster][threads][clipping]") {
  // The observer inside the scene (W6's view): clipped pieces, large triangles split between
  // stripes, and three threads, so that stripes are not dealt out in pairs.
  const TriangleSoup soup = triangulate(generateScene("random:20000:seed=6:size=0.3"));
  const std::vector<std::uint32_t> colors = triangleColors(soup, ColorMode::Random);
  ViewParams view;
  view.width = 331, view.height = 257, view.d1 = 1, view.d2 = 1.9, view.fov = 60;
  for (DepthFormat format : {DepthFormat::F32, DepthFormat::Z24}) {
    CAPTURE(toString(format));
    const ViewMatrices m = makeViewMatrices(view, std::nullopt);
    RenderJob job{view.width, view.height, m.eyeFromWorld, m.clipFromEye, format};
    job.frustumMode = FrustumMode::Clip;
    SoftwareRenderer one(1);
    one.redraw(soup, colors, job);
    const RenderResult reference = one.result();
    REQUIRE(reference.counts.clipped > 100);
    for (int threads : {2, 3}) {
      CAPTURE(threads);
      SoftwareRenderer many(threads);
      many.redraw(soup, colors, job);
      const RenderResult r = many.result();
      CHECK(r.rgb == reference.rgb);
      CHECK(many.rgb() == one.rgb());
      CHECK(r.depth == reference.depth);
      CHECK(r.counts == reference.counts);
    }
  }
}

TEST_CASE("in mode clip every kernel draws the portable kernel's picture, depth and counts, NaN and infinite vertices too",
          "[raster][kernels][clipping]") {
  // The observer inside the scene (W6's view), so that a third of the triangles that reach the
  // frustum are clipped and the eight-at-a-time setup hands them back in order among the
  // others; NaN, infinite and huge vertices (masks of NaN distances, raster positions that do
  // not snap); 20,003 triangles, so the scalar tails run too; smooth shading's unbinned path.
  TriangleSoup soup = triangulate(generateScene("random:20003:seed=6:size=0.3"));
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  for (std::size_t v : {4u, 100u, 2000u}) soup.positions[v].y = nan;
  for (std::size_t v : {17u, 301u}) soup.positions[v].z = inf;
  soup.positions[3000] = {-inf, inf, 0};
  soup.positions[3003] = {1e30f, 1e30f, -1e30f};
  soup.positions[5004] = {nan, nan, nan};
  ViewParams view;
  view.width = 331, view.height = 257, view.d1 = 1, view.d2 = 1.9, view.fov = 60;
  const ViewMatrices m = makeViewMatrices(view, std::nullopt);
  const std::vector<const PassKernel*> fast = fastKernels();
  if (fast.empty()) {
    WARN(kNoFastKernel);
    return;
  }
  WorkerPool pool(2);
  for (Shading shading : {Shading::Flat, Shading::Smooth}) {
    const std::vector<std::uint32_t> colors = shading == Shading::Smooth ? vertexColors(soup, ColorMode::Random)
                                                                         : triangleColors(soup, ColorMode::Random);
    for (DepthFormat format : {DepthFormat::Z24, DepthFormat::F32}) {
      RenderJob job{view.width, view.height, m.eyeFromWorld, m.clipFromEye, format};
      job.frustumMode = FrustumMode::Clip;
      job.shading = shading;
      Framebuffer a;
      PassScratch sa;
      const Counts ca = portablePassKernel().run(soup, colors, job, nullptr, a, sa);
      REQUIRE(ca.clipped > 1000);
      CHECK(ca.rasterized > 1000);
      CHECK(ca.outside > 1000);
      for (const PassKernel* k : fast)
        for (WorkerPool* threads : {static_cast<WorkerPool*>(nullptr), &pool}) {
          CAPTURE(k->name, toString(format), shading == Shading::Smooth, threads != nullptr);
          Framebuffer b;
          PassScratch sb;
          sb.pool = threads;
          const Counts cb = k->run(soup, colors, job, nullptr, b, sb);
          checkSamePass(ca, a, cb, b);
        }
    }
  }
}

TEST_CASE("in mode clip every kernel draws groups of eight triangles that each fan into many pieces as the portable "
          "kernel does",
          "[raster][kernels][clipping]") {
  // Clip space is world space here (identity matrices, w = 1); each triangle is large
  // (corners up to 5 from the origin) and its centroid inside the frustum: most cross several of the six planes, so that whole groups of eight
  // are clipped and the eight-at-a-time setup holds dozens of pieces for one group (up to
  // seven per triangle) and draws each in its triangle's place; back-facing pieces, and
  // slivers whose box holds no pixel centre, among them.
  const std::uint32_t seed = 20261224;
  CAPTURE(seed);
  std::mt19937 rng(seed);
  TriangleSoup soup;
  for (int t = 0; t < 1003; ++t) {
    const glm::vec3 centroid = 0.5f * pointInCube(rng);
    glm::vec3 p[3];
    for (glm::vec3& v : p) v = 5.0f * pointInCube(rng);
    const glm::vec3 shift = centroid - (p[0] + p[1] + p[2]) / 3.0f;
    soup.add(p[0] + shift, p[1] + shift, p[2] + shift, std::uint32_t(t));
  }
  const std::vector<std::uint32_t> colors = triangleColors(soup, ColorMode::Random);
  const std::vector<const PassKernel*> fast = fastKernels();
  if (fast.empty()) {
    WARN(kNoFastKernel);
    return;
  }
  for (DepthFormat format : {DepthFormat::Z24, DepthFormat::F32}) {
    RenderJob job;
    job.width = 67, job.height = 43, job.depthFormat = format;
    job.frustumMode = FrustumMode::Clip;
    Framebuffer a;
    PassScratch sa;
    const Counts ca = portablePassKernel().run(soup, colors, job, nullptr, a, sa);
    REQUIRE(ca.clipped == soup.size());
    CHECK(ca.pieces > 3 * ca.clipped);
    CHECK(ca.rasterized > 400);
    CHECK(ca.backfacing > 400);
    for (const PassKernel* k : fast) {
      CAPTURE(k->name, toString(format));
      Framebuffer b;
      PassScratch sb;
      const Counts cb = k->run(soup, colors, job, nullptr, b, sb);
      checkSamePass(ca, a, cb, b);
    }
  }
}

TEST_CASE("a box marked depth-in-range has every pixel's depth, as the raster computes it, strictly inside 0 and 1",
          "[raster][depth]") {
  // Planes of every steepness over boxes anywhere on a 1920x1080 canvas, half of them moved so
  // that a corner lies a few ulps from 0 or 1: where depthStaysInRange says yes, the raster may
  // leave out its clamp, so no pixel of the box may be at or beyond either end.
  const std::uint32_t seed = 20261224;
  CAPTURE(seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::uniform_int_distribution<int> posX(0, 1919 - 63), posY(0, 1079 - 63), extent(0, 63), ulps(-40, 40);
  const auto depth = [](const DepthPlane& p, int x, int y) {  // rasterize_triangle.h's two fmas
    return std::fma(p.dzdy, float(y), std::fma(p.dzdx, float(x), p.a0));
  };
  int inRange = 0, nearAnEnd = 0;
  for (int n = 0; n < 20000; ++n) {
    const int minX = posX(rng), minY = posY(rng), maxX = minX + extent(rng), maxY = minY + extent(rng);
    const float steep = std::ldexp(1.0f, -int(24 * unit(rng)));  // 1 down to 2^-24 a pixel
    DepthPlane p;
    p.dzdx = steep * (2 * unit(rng) - 1);
    p.dzdy = steep * (2 * unit(rng) - 1);
    p.a0 = unit(rng) - p.dzdx * float(minX + maxX) / 2 - p.dzdy * float(minY + maxY) / 2;
    if (n % 2) {  // the box's lowest (or highest) corner a few ulps from 0 (or 1)
      const bool atOne = n % 4 == 1;
      float corner = depth(p, minX, minY);
      for (int x : {minX, maxX})
        for (int y : {minY, maxY}) corner = atOne ? std::max(corner, depth(p, x, y)) : std::min(corner, depth(p, x, y));
      p.a0 += (atOne ? 1.0f : 0.0f) - corner + float(ulps(rng)) * std::ldexp(std::fabs(p.a0) + 1.0f, -24);
      ++nearAnEnd;
    }
    if (!depthStaysInRange(p, minX, minY, maxX, maxY)) continue;
    ++inRange;
    for (int y = minY; y <= maxY; ++y)
      for (int x = minX; x <= maxX; ++x) {
        const float z = depth(p, x, y);
        if (!(z > 0.0f && z < 1.0f)) FAIL("case " << n << ": z " << z << " at (" << x << ", " << y << ")");
      }
  }
  CHECK(inRange > 5000);  // the test holds no vacuous cases only
  CHECK(nearAnEnd == 10000);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  CHECK_FALSE(depthStaysInRange({0.0f, 0.0f, 0.0f}, 0, 0, 10, 10));  // z = 0 exactly: the clamp keeps its sign
  CHECK_FALSE(depthStaysInRange({1.0f, 0.0f, 0.0f}, 0, 0, 10, 10));
  CHECK_FALSE(depthStaysInRange({0.5f, nan, 0.0f}, 0, 0, 10, 10));
  CHECK_FALSE(depthStaysInRange({0.5f, 0.0f, inf}, 0, 0, 10, 10));
  CHECK_FALSE(depthStaysInRange({0.5f, 0.01f, 0.0f}, 0, 0, 60, 10));  // 1.1 at the box's right edge
  CHECK(depthStaysInRange({0.5f, 0.001f, -0.001f}, 100, 100, 140, 120));
}

TEST_CASE("every kernel draws triangles that touch the near plane as the portable kernel does, their depths clamped "
          "at 0",
          "[raster][kernels][depth]") {
  // Clip space is world space (identity matrices, w = 1). Each triangle is steep in depth and
  // has a corner on the near plane (window depth 0), in mode discard one float step inside it
  // (on the plane is outside there); an edge on it, a quarter of them. The depth plane,
  // rounded, falls below 0 at some covered pixels near that corner, and the clamp, which the
  // fast rasters leave out only where it can change no bit, decides their f32 and z24 values.
  // (At the far plane a depth over 1 fails GL_LESS against the clear either way.)
  const std::uint32_t seed = 20261225;
  CAPTURE(seed);
  std::mt19937 rng(seed);
  const std::vector<const PassKernel*> fast = fastKernels();
  if (fast.empty()) {
    WARN(kNoFastKernel);
    return;
  }
  for (FrustumMode mode : {FrustumMode::Discard, FrustumMode::Clip}) {
    const float nearZ = mode == FrustumMode::Clip ? -1.0f : std::nextafter(-1.0f, 0.0f);
    TriangleSoup soup;
    for (int t = 0; t < 4000; ++t) {
      glm::vec3 p[3] = {pointInCube(rng), pointInCube(rng), pointInCube(rng)};
      p[0].z = nearZ;
      p[1] = p[0] + 0.4f * (p[1] - p[0]);
      p[2] = p[0] + 0.4f * (p[2] - p[0]);
      if (t % 4 == 0) p[1].z = nearZ;
      for (glm::vec3& v : p) v.z = std::max(v.z, nearZ);
      soup.add(p[0], p[1], p[2], std::uint32_t(t));
    }
    const std::vector<std::uint32_t> colors = triangleColors(soup, ColorMode::Random);
    for (DepthFormat format : {DepthFormat::Z24, DepthFormat::F32}) {
      RenderJob job;
      job.width = 211, job.height = 149, job.depthFormat = format, job.frustumMode = mode;
      Framebuffer a;
      PassScratch sa;
      const Counts ca = portablePassKernel().run(soup, colors, job, nullptr, a, sa);
      CHECK(ca.rasterized > 1000);
      if (format == DepthFormat::F32) {  // the clamp's ground well covered
        const auto nearZero = std::count_if(a.depthF32.begin(), a.depthF32.end(), [](float z) { return z < 0x1p-16f; });
        CHECK(nearZero > 50);
      }
      for (const PassKernel* k : fast) {
        CAPTURE(k->name, toString(format), mode == FrustumMode::Clip);
        Framebuffer b;
        PassScratch sb;
        const Counts cb = k->run(soup, colors, job, nullptr, b, sb);
        checkSamePass(ca, a, cb, b);
      }
    }
  }
}

TEST_CASE("a soup's shared form draws the same picture, depth and counts as its own order, in every kernel, depth "
          "format, shading, thread count and frustum mode",
          "[render][shared][kernels][threads][clipping]") {
  // A sphere and a grid share their corners as triangulate() leaves them; the random soups are
  // shared by force (every position distinct but for chance), one of them seen through a
  // narrow field so that many triangles are outside (or clipped), with sample passes' discard
  // flags in mode discard.
  struct Scene {
    const char* spec;
    double fov;
  };
  WorkerPool pool(2);
  for (const Scene& s : {Scene{"sphere:120x60", 45}, Scene{"grid:30x20", 45}, Scene{"random:10007:seed=12:size=0.4", 18},
                         Scene{"random:3000:seed=5:size=0.6", 45}}) {
    TriangleSoup shared = triangulate(generateScene(s.spec));
    if (!shared.hasSharedCorners()) shared.shareCorners(1.0);
    REQUIRE(shared.hasSharedCorners());
    TriangleSoup apart = shared;
    apart.unshareCorners();
    ViewParams view;
    view.width = 203, view.height = 151, view.fov = s.fov, view.rx = 25, view.rz = 30;
    const std::vector<RenderJob> passes = samplePasses(view, std::nullopt, 4, DepthFormat::Z24);
    std::vector<std::uint8_t> discard;
    PassScratch flags;
    portablePassKernel().outsideInAnyPass(apart, passes, discard, flags);
    // Mode discard without and with the flags; mode clip, which clips each pass on its own.
    struct Mode {
      const std::vector<std::uint8_t>* flags;
      FrustumMode frustum;
    };
    const Mode modes[] = {{nullptr, FrustumMode::Discard}, {&discard, FrustumMode::Discard}, {nullptr, FrustumMode::Clip}};
    for (const PassKernel* kernel : {&portablePassKernel(), x86_64_v3PassKernel(), x86_64_v4PassKernel()}) {
      if (!kernel) continue;  // this CPU has no such level; the others still run
      for (DepthFormat format : {DepthFormat::Z24, DepthFormat::F32})
        for (Shading shading : {Shading::Flat, Shading::Smooth})
          for (WorkerPool* threads : {static_cast<WorkerPool*>(nullptr), &pool})
            for (const Mode& mode : modes) {
              const std::vector<std::uint8_t>* d = mode.flags;
              CAPTURE(s.spec, kernel->name, toString(format), int(shading), threads != nullptr, d != nullptr,
                      mode.frustum == FrustumMode::Clip);
              RenderJob job = passes[1];
              job.depthFormat = format;
              job.shading = shading;
              job.frustumMode = mode.frustum;
              const std::vector<std::uint32_t> colors = renderColors(apart, ColorMode::Random, shading);
              Framebuffer a, b;
              PassScratch sa, sb;
              sa.pool = sb.pool = shading == Shading::Flat ? threads : nullptr;
              const Counts ca = kernel->run(apart, colors, job, d, a, sa);
              const Counts cb = kernel->run(shared, colors, job, d, b, sb);
              checkSamePass(ca, a, cb, b);
              CHECK(cb.rasterized > 500);
              if (mode.frustum == FrustumMode::Clip && s.fov < 20) CHECK(cb.clipped > 1000);  // the narrow field
            }
    }
  }
}
