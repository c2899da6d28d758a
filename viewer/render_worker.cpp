// The viewer's render thread. See render_worker.h.
#include "viewer/render_worker.h"

#include <chrono>

#include "renderer/io/stopwatch.h"
#include "renderer/framebuffer/depth_visualization.h"
#include "renderer/framebuffer/sample_accumulator.h"
#include "renderer/render/software_renderer.h"
#include "renderer/scene/triangle_colors.h"

#ifdef ZBUF_HAVE_REFERENCE
#include "harness/conformance_run.h"
#include "reference/osmesa_reference.h"
#endif

namespace zbuf::viewer {
namespace {

// Thrown from the pass observer when a newer request is waiting: the redraw stops there.
struct Superseded {};

// A redraw reports its sample passes to the window once it has run this long.
constexpr double kProgressAfterMs = 100;

std::vector<std::uint32_t> idsFromColors(const RenderResult& r, ColorMode mode) {
  std::vector<std::uint32_t> ids(std::size_t(r.width) * std::size_t(r.height));
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const std::uint32_t c = std::uint32_t(r.rgb[3 * k]) << 16 | std::uint32_t(r.rgb[3 * k + 1]) << 8 | r.rgb[3 * k + 2];
    const auto t = triangleOfColor(mode, c);
    ids[k] = t ? *t + 1 : 0;
  }
  return ids;
}

// The unshifted pass, flat: one Id colour per triangle.
RenderJob idJobOf(const RenderJob& job) {
  RenderJob idJob = job;
  idJob.shading = Shading::Flat;
  return idJob;
}

}  // namespace

const std::vector<std::uint32_t>& Frame::triangleIds() const {
  if (!ids_) {
    if (result.rgb.empty()) {
      ids_.emplace();  // no picture, no triangles
    } else {
      const RenderResult drawn =
          renderSoftware(request.soup(), triangleColors(request.soup(), ColorMode::Id), idJobOf(request.job));
      ids_ = idsFromColors(drawn, ColorMode::Id);
    }
  }
  return *ids_;
}

RenderWorker::RenderWorker() { thread_ = std::thread([this] { run(); }); }

RenderWorker::~RenderWorker() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    pending_.reset();
  }
  wake_.notify_all();
  thread_.join();
}

void RenderWorker::submit(RenderTask task) {
  {
    std::lock_guard lock(mutex_);
    pending_ = std::move(task);
  }
  wake_.notify_all();
}

bool RenderWorker::busy() const {
  std::lock_guard lock(mutex_);
  return running_ || pending_.has_value();
}

bool RenderWorker::superseded() const {
  std::lock_guard lock(mutex_);
  return pending_.has_value() || stop_;
}

bool RenderWorker::referenceAvailable() {
#ifdef ZBUF_HAVE_REFERENCE
  return true;
#else
  return false;
#endif
}

void RenderWorker::run() {
  for (;;) {
    RenderTask task;
    {
      std::unique_lock lock(mutex_);
      running_ = false;
      wake_.wait(lock, [&] { return stop_ || pending_.has_value(); });
      if (stop_) return;
      task = std::move(*pending_);
      pending_.reset();
      running_ = true;
    }
    render(std::move(task));
  }
}

void RenderWorker::render(RenderTask task) {
  const RenderRequest& req = task.request;
  auto frame = std::make_shared<Frame>();
  frame->serial = req.serial;
  frame->request = req;
  frame->passes = int(req.passes.size());
  std::optional<RenderResult> zbufIds;  // the id pass, when one is drawn
  // The comparison of smooth colours at one sample reads both sides' id pictures.
  const bool comparesSmooth = task.compare && req.shading == Shading::Smooth && req.samples == 1;
  try {
    if (!renderer_ || rendererThreads_ != task.threads) {
      renderer_ = std::make_unique<SoftwareRenderer>(task.threads);
      rendererThreads_ = task.threads;
      preparedLayout_ = 0;
    }
    SoftwareRenderer* renderer = renderer_.get();

    // Progressive frames need each sample pass's planes: an observer, the passes one at a time.
    PassObserver observer;
    SampleAccumulator soFar;
    if (req.passes.size() > 1 && task.progressive) {
      soFar.reset(req.job.width, req.job.height);
      observer = [&](int k, const RenderResult& pass) {
        if (superseded()) throw Superseded{};
        emit passDone(req.serial, k, int(req.passes.size()));
        if (k == int(req.passes.size())) return;
        soFar.add(pass.rgb, pass.depth);
        auto partial = std::make_shared<Frame>();
        partial->serial = req.serial;
        partial->final = false;
        partial->passesDone = k;
        partial->passes = int(req.passes.size());
        partial->request = req;
        partial->result.width = pass.width;
        partial->result.height = pass.height;
        soFar.resolve(partial->result.rgb, partial->result.depth);
        partial->depthVis = visualizeDepth(partial->result.depth);
        emit frameReady(partial);
      };
    }
    // A new scene, size or pass count: the renderer's part of loading first, untimed, as
    // `zbuf render` does it, so that the time shown is what the Redraw costs.
    if (preparedLayout_ != req.scene->layout || preparedWidth_ != req.job.width || preparedHeight_ != req.job.height ||
        preparedPasses_ != req.passes.size()) {
      const auto p0 = std::chrono::steady_clock::now();
      renderer->prepare(req.soup(), req.colors(), req.passes);
      frame->prepareMs = millisecondsSince(p0);
      preparedLayout_ = req.scene->layout;
      preparedWidth_ = req.job.width, preparedHeight_ = req.job.height;
      preparedPasses_ = req.passes.size();
    }
    // Timed as `zbuf render --repeat` times it: the whole job, transform included. The
    // progressive observer's averaging runs inside it, so with progressive on the time
    // includes that work (the window says so).
    // Without progressive frames, between sample passes it only stops when superseded and says
    // how far it is: through the renderer's cheap progress call, so that the passes are drawn
    // as `zbuf render` draws them (side by side on the threads, no planes copied out).
    // How far it is only once it has run kProgressAfterMs: each report is a signal posted to
    // the GUI thread, which wakes that thread to set the time line, and in a short redraw those
    // wake-ups were most of what the viewer's redraw cost beyond `zbuf render`'s
    // (docs/viewer.md); no one reads a line shown for less than a tenth of a second.
    struct ProgressOff {
      SoftwareRenderer* renderer;
      ~ProgressOff() { renderer->setProgress({}); }  // the call refers to this frame's locals
    } progressOff{renderer};
    std::chrono::steady_clock::time_point t0;
    if (req.passes.size() > 1 && !task.progressive)
      renderer->setProgress([&](int k, int total) {
        if (superseded()) throw Superseded{};
        if (millisecondsSince(t0) >= kProgressAfterMs) emit passDone(req.serial, k, total);
      });
    // The render threads woken before the clock starts, as `zbuf render --repeat`'s redraws
    // find them: a press comes after they have gone to sleep, and a redraw that started
    // without them drew its first passes alone. Their waking is in the request-to-screen time.
    renderer->wake(req.soup(), req.passes);
    t0 = std::chrono::steady_clock::now();
    renderer->redraw(req.soup(), req.colors(), req.passes, observer);
    frame->redrawMs = millisecondsSince(t0);
    renderer->setProgress({});
    frame->result = renderer->result();
    frame->passesDone = int(req.passes.size());
    frame->depthVis = visualizeDepth(frame->result.depth);

    const auto i0 = std::chrono::steady_clock::now();
    if (req.samples == 1 && colorsNameTriangles(req.colorMode)) {
      frame->setTriangleIds(idsFromColors(frame->result, req.colorMode));
    } else if (comparesSmooth) {
      // The comparison of smooth colours needs the id pictures (below): the unshifted pass in
      // id colours, with the same renderer (its result is copied out already); the id table
      // is made once per scene. Otherwise no id render here: Frame::triangleIds draws one
      // when the window first asks.
      if (idLayout_ != req.scene->layout) {
        idColors_ = triangleColors(req.soup(), ColorMode::Id);
        idLayout_ = req.scene->layout;
      }
      renderer->redraw(req.soup(), idColors_, idJobOf(req.job));
      zbufIds = renderer->result();
      frame->setTriangleIds(idsFromColors(*zbufIds, ColorMode::Id));
    }
    frame->idsMs = millisecondsSince(i0);
    if (superseded()) return;

  } catch (const Superseded&) {
    return;
  } catch (const std::exception& e) {
    frame->error = e.what();
    frame->result = RenderResult{};
    emit frameReady(frame);
    return;
  }
  // OpenGL's side: a failure here leaves zbuf's picture standing, with the reason.
  const auto g0 = std::chrono::steady_clock::now();
  try {
    if (task.compare) {
#ifdef ZBUF_HAVE_REFERENCE
      const ReferenceDriver driver = task.driver == "softpipe" ? ReferenceDriver::Softpipe : ReferenceDriver::Llvmpipe;
      std::vector<RenderJob> passes = req.passes;
      for (RenderJob& p : passes) p.depthFormat = DepthFormat::Z24;  // OSMesa's depth buffer is 24-bit
      ReferenceBackend& gl = osmesaBackend(driver);
      ComparisonFrame cf;
      cf.theirs = gl.render(req.soup(), req.colors(), passes);
      Tolerances bar = barFor(driver, req.depthFormat).tolerances;
      if (comparesSmooth && zbufIds) {
        // Smooth colours name no triangle: coverage and depth from both sides' Id pictures,
        // then the colours inside triangles within the shading family's bar (compareSmooth).
        const RenderJob idJob = idJobOf(passes.front());
        const RenderResult theirIds = gl.render(req.soup(), idColors_, idJob);
        const CompareGeometry idGeometry{&req.scene->soup, ColorMode::Id, idJob};
        bar.colorTolerance = 1;
        cf.comparison = compareSmooth(frame->result, cf.theirs, *zbufIds, theirIds, bar, idGeometry).comparison;
      } else {
        const CompareGeometry geometry{&req.scene->soup, req.colorMode, req.job};
        cf.comparison = compare(frame->result, cf.theirs, bar, req.samples == 1 ? &geometry : nullptr);
      }
      frame->comparison = std::move(cf);
#else
      frame->error = "this zbuf-view was built without OSMesa: no OpenGL to compare with";
#endif
    }
  } catch (const std::exception& e) {
    frame->error = std::string("OpenGL: ") + e.what();
  }
  if (task.compare) frame->openglMs = millisecondsSince(g0);
  emit frameReady(frame);
}

}  // namespace zbuf::viewer
