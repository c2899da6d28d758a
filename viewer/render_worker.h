// The viewer's render thread. In: render requests from the viewing state (with whether to
// compare with OpenGL); out: complete frames (the picture, the depth, the triangle under
// every pixel, the counts and the renderer's time, and the OpenGL picture with the
// comparison when asked). One thread renders; the newest request wins: a request that is
// superseded before it starts is dropped, and one superseded between sample passes stops
// there. A frame is only ever sent whole, so the canvas never shows a half-drawn picture.
//
// OSMesa binds its context to the thread that made it current, so the reference renders on
// this same thread, after the timed software redraw.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <QObject>

#include "renderer/render/render_job.h"
#include "renderer/render/software_renderer.h"
#include "renderer/session/viewing_state.h"

#include "harness/compare.h"

namespace zbuf::viewer {

struct RenderTask {
  RenderRequest request;
  bool progressive = false;  // also send the average after each sample pass
  bool compare = false;      // render the same passes with OpenGL and compare
  std::string driver = "llvmpipe";
  int threads = 1;
};

// What OpenGL drew and how it differs; present when the task asked for it and it ran.
struct ComparisonFrame {
  RenderResult theirs;    // OpenGL's picture, depth and counts, and its renderer string
  Comparison comparison;  // the harness's, under the conformance bar (mask and classes too)
};

struct Frame {
  std::uint64_t serial = 0;
  bool final = true;           // false: a progressive frame (the average of `passesDone`)
  int passesDone = 0, passes = 1;
  RenderRequest request;
  RenderResult result;         // ours: rgb, depth (mean over passes), depthZ24 for one z24 pass
  std::vector<std::uint8_t> depthVis;
  // Triangle index + 1 under each pixel centre of the unshifted pass (0: background), raster
  // order. From the colours in random and id mode with one sample (by the worker, with the
  // frame), or from the id render the comparison drew; else drawn by an id render when first
  // asked for (a pixel inspected or clicked, a drag begun), on the asking thread: that render
  // costs what a redraw of one sample does, and most frames are never inspected. Only the
  // thread the frame was sent to asks (the worker never touches a frame it has sent).
  const std::vector<std::uint32_t>& triangleIds() const;
  bool triangleIdsKnown() const { return ids_.has_value(); }
  void setTriangleIds(std::vector<std::uint32_t> ids) { ids_ = std::move(ids); }
  double redrawMs = 0;         // the renderer's, as `zbuf render --repeat` measures it
  // The rest of the worker's time, not in redrawMs: preparing the renderer for a new scene,
  // size or pass count (0 when it was ready), finding the triangle under each pixel from the
  // colours or by the comparison's id render, and OpenGL with the comparison.
  double prepareMs = 0, idsMs = 0, openglMs = 0;
  std::optional<ComparisonFrame> comparison;
  std::string error;           // a render that could not run (e.g. OpenGL missing)

 private:
  mutable std::optional<std::vector<std::uint32_t>> ids_;
};

class RenderWorker : public QObject {
  Q_OBJECT
 public:
  RenderWorker();
  ~RenderWorker() override;

  // Queues the task, replacing any that has not started; returns at once.
  void submit(RenderTask task);
  bool busy() const;
  static bool referenceAvailable();

 signals:
  void frameReady(std::shared_ptr<const zbuf::viewer::Frame> frame);
  // A sample pass of request `serial` is done (`done` of `total`), for a long redraw's progress.
  void passDone(std::uint64_t serial, int done, int total);

 private:
  void run();
  void render(RenderTask task);
  bool superseded() const;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<RenderTask> pending_;
  bool running_ = false, stop_ = false;
  std::thread thread_;
  // Used on the render thread only; remade when the thread count changes.
  std::unique_ptr<SoftwareRenderer> renderer_;
  int rendererThreads_ = -1;
  std::uint64_t idLayout_ = 0;  // the soup layout idColors_ belongs to (LoadedScene::layout)
  // What renderer_ was last prepared for (SoftwareRenderer::prepare): scene, canvas, passes.
  std::uint64_t preparedLayout_ = 0;  // 0: none
  int preparedWidth_ = 0, preparedHeight_ = 0;
  std::size_t preparedPasses_ = 0;
  std::vector<std::uint32_t> idColors_;
};

}  // namespace zbuf::viewer
