// `zbuf bench`. A redraw is the whole job: clear, transform every vertex, frustum rule,
// setup, rasterize, depth test, resolve of the sample passes, and the picture in memory as
// RGB8, ready to display. The reference is timed the same way: clear, draw, glFinish and
// glReadPixels of the colour, per pass, the passes averaged on the CPU. The two are
// interleaved frame by frame so that a noisy neighbour slows both alike.
#include "cli/bench_command.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <cstdio>
#include <fstream>

#include <malloc.h>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/json_result.h"
#include "cli/view_options.h"
#include "renderer/render/software_renderer.h"
#include "renderer/scene/generators.h"
#include "renderer/scene/triangle_colors.h"
#include "renderer/scene/triangulate.h"
#ifdef ZBUF_HAVE_REFERENCE
#include "reference/osmesa_reference.h"
#endif

namespace zbuf::cli {
namespace {

struct Workload {
  const char* name;
  const char* scene;
  int width, height, samples;
  const char* about;
  bool clip = false;  // W6: mode clip, the observer inside the scene (d1 1, d2 1.9, fov 60)
};

// docs/performance.md describes these; change them there too.
const Workload kWorkloads[] = {
    {"W1", "random:10000:seed=1", 300, 300, 1, "10,000 random triangles (size 0.1) at 300x300: the handout's case"},
    {"W2", "sphere:100x51", 300, 300, 1, "a closed 10,000-triangle sphere at 300x300"},
    {"W3", "random:100000:seed=3:size=0.03", 1920, 1080, 1, "100,000 random triangles (size 0.03) at 1920x1080"},
    {"W4", "random:1000000:seed=4:size=0.01", 1920, 1080, 1, "1,000,000 random triangles (size 0.01) at 1920x1080"},
    {"W5", "random:10000:seed=1", 300, 300, 8, "W1 with 8 samples"},
    {"W6", "random:10000:seed=1", 300, 300, 1,
     "W1's scene in mode clip with the observer inside it: a third of the triangles that reach the frustum are clipped",
     true},
};

struct BenchOptions {
  std::vector<std::string> workloads;
  int frames = 30, warmup = 3, threads = 1;
  bool reference = false;
  std::string jsonPath;
};

constexpr double StageTimes::*kStageFields[] = {&StageTimes::clear,  &StageTimes::frustum, &StageTimes::vertex,
                                                &StageTimes::setup,  &StageTimes::raster,  &StageTimes::resolve};
constexpr const char* kStageNames[] = {"clear", "frustum", "vertex", "setup", "raster", "resolve"};

double ms(std::chrono::steady_clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

// Peak resident memory since the last reset, in MiB (Linux: VmHWM, reset by clear_refs 5).
void resetPeakMemory() { std::ofstream("/proc/self/clear_refs") << "5"; }
double statusMiB(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field, 0) == 0) return std::stod(line.substr(std::strlen(field))) / 1024.0;
  return 0;
}

struct Row {
  const Workload* w;
  std::uint64_t triangles = 0, fragments = 0;
  double oursMedian = 0, oursMin = 0, peakMiB = 0, refMedian = 0, refMin = 0;
  double prepareMs = 0, firstMs = 0;  // SoftwareRenderer::prepare at load, then the first redraw
  std::string refRenderer = {};
  StageTimes stages = {};  // mean per timed redraw
};

int bench(const BenchOptions& o) {
  if (o.frames < 1) throw UsageError("--frames: expected at least 1");
  std::vector<const Workload*> selected;
  for (const Workload& w : kWorkloads)
    if (o.workloads.empty() || std::find(o.workloads.begin(), o.workloads.end(), w.name) != o.workloads.end())
      selected.push_back(&w);
  if (selected.empty()) throw UsageError("--workload: expected W1 .. W6");
#ifndef ZBUF_HAVE_REFERENCE
  if (o.reference) throw UsageError("--reference: this zbuf was built without OSMesa");
#endif
  std::vector<Row> rows;
  int threadsUsed = 1;
  for (const Workload* w : selected) {
    malloc_trim(0);  // give the last workload's memory back, so this one's peak is its own
    resetPeakMemory();
    // The process holds its libraries (Mesa's LLVM among them) before any workload: the
    // workload's peak is what it adds to that.
    const double baseMiB = statusMiB("VmRSS:");
    Row row{w};
    // The workload as a front end sets it up: the viewing state's defaults, the size and
    // the samples (session/viewing_state.h).
    ViewingState state;
    state.setScene(loadSceneSource(w->scene, {}));
    state.setCanvasSize(w->width, w->height);
    state.setSamples(w->samples);
    if (w->clip) {
      ViewParams v = state.view();
      v.d1 = 1, v.d2 = 1.9, v.fov = 60;
      state.setView(v);
      state.setFrustumMode(FrustumMode::Clip);
    }
    const RenderRequest request = state.request();
    const TriangleSoup& soup = request.soup();
    const std::vector<std::uint32_t>& colors = request.colors();
    const std::vector<RenderJob>& passes = request.passes;
    SoftwareRenderer renderer(o.threads);
    threadsUsed = renderer.threads();
    std::vector<double> ours, ref;
    StageTimes stages;
    auto timeOurs = [&] {
      const auto t0 = std::chrono::steady_clock::now();
      renderer.redraw(soup, colors, passes);
      ours.push_back(ms(std::chrono::steady_clock::now() - t0));
      stages += renderer.stageTimes();
    };
    // As a front end does it: prepare at load, then the first redraw, the one a user times.
    const auto prepareStart = std::chrono::steady_clock::now();
    renderer.prepare(soup, colors, passes);
    row.prepareMs = ms(std::chrono::steady_clock::now() - prepareStart);
    timeOurs();
    row.firstMs = ours.front();
    for (int i = 0; i < o.warmup; ++i) timeOurs();
    ours.clear();
    stages = StageTimes{};
    for (int i = 0; i < o.frames; ++i) timeOurs();
    row.peakMiB = statusMiB("VmHWM:") - baseMiB;
    row.triangles = soup.input * passes.size();
    row.fragments = renderer.counts().fragmentsTested;
#ifdef ZBUF_HAVE_REFERENCE
    if (o.reference) {
      ReferenceBackend& gl = osmesaBackend(ReferenceDriver::Llvmpipe);
      row.refRenderer = gl.description();
      gl.prepare(soup, colors, passes);
      std::vector<std::uint8_t> rgb;
      for (int i = 0; i < o.warmup; ++i) gl.redrawPrepared(rgb);
      ours.clear();
      stages = StageTimes{};
      for (int i = 0; i < o.frames; ++i) {
        timeOurs();
        const auto t0 = std::chrono::steady_clock::now();
        gl.redrawPrepared(rgb);
        ref.push_back(ms(std::chrono::steady_clock::now() - t0));
      }
      row.refMedian = median(ref);
      row.refMin = *std::min_element(ref.begin(), ref.end());
    }
#endif
    row.stages = stages;
    for (double StageTimes::*f : kStageFields) row.stages.*f /= double(ours.size());
    row.oursMedian = median(ours);
    row.oursMin = *std::min_element(ours.begin(), ours.end());
    rows.push_back(row);
    std::fprintf(stderr, "%s done\n", w->name);
  }
  std::printf("%-3s %9s %10s %3s %10s %10s %9s %9s %9s %9s", "", "triangles", "canvas", "spp", "median ms", "min ms",
              "first ms", "Mtri/s", "Mfrag/s", "+peak MiB");
  if (o.reference) std::printf(" %12s %10s %8s", "llvmpipe ms", "min ms", "ratio");
  std::printf("\n");
  nlohmann::json doc = {{"frames", o.frames}, {"warmup", o.warmup}, {"workloads", nlohmann::json::array()}};
  for (const Row& r : rows) {
    const std::string canvas = std::to_string(r.w->width) + "x" + std::to_string(r.w->height);
    std::printf("%-3s %9llu %10s %3d %10.3f %10.3f %9.3f %9.1f %9.1f %9.1f", r.w->name,
                (unsigned long long)(r.triangles / std::uint64_t(r.w->samples)), canvas.c_str(), r.w->samples,
                r.oursMedian, r.oursMin, r.firstMs, double(r.triangles) / r.oursMedian / 1e3,
                double(r.fragments) / r.oursMedian / 1e3, r.peakMiB);
    if (o.reference) std::printf(" %12.3f %10.3f %7.1fx", r.refMedian, r.refMin, r.refMedian / r.oursMedian);
    std::printf("\n");
    doc["workloads"].push_back({{"name", r.w->name}, {"scene", r.w->scene}, {"about", r.w->about},
                                {"width", r.w->width}, {"height", r.w->height}, {"samples", r.w->samples},
                                {"median_ms", r.oursMedian}, {"min_ms", r.oursMin}, {"first_ms", r.firstMs},
                                {"prepare_ms", r.prepareMs}, {"peak_mib", r.peakMiB},
                                {"fragments_tested", r.fragments}, {"reference_median_ms", r.refMedian},
                                {"reference_min_ms", r.refMin}, {"reference", r.refRenderer}});
    nlohmann::json& stagesJson = doc["workloads"].back()["stages_ms"];
    for (std::size_t k = 0; k < std::size(kStageNames); ++k) stagesJson[kStageNames[k]] = r.stages.*kStageFields[k];
  }
  std::printf("\nzbuf's stages, mean ms per redraw (pass_kernel.h: StageTimes):\n%-3s", "");
  for (const char* name : kStageNames) std::printf(" %9s", name);
  std::printf(" %9s\n", "sum");
  for (const Row& r : rows) {
    std::printf("%-3s", r.w->name);
    for (double StageTimes::*f : kStageFields) std::printf(" %9.3f", r.stages.*f);
    std::printf(" %9.3f\n", r.stages.total());
  }
  std::printf("zbuf: %d thread%s\n", threadsUsed, threadsUsed == 1 ? "" : "s");
  if (o.reference && !rows.empty()) std::printf("reference: %s, its default threads; glFinish and read-back included\n", rows.front().refRenderer.c_str());
  if (!o.jsonPath.empty()) writeJson(o.jsonPath, doc);
  return 0;
}

}  // namespace

void addBenchCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "Time redraws of the workloads W1-W6 (docs/performance.md), "
                                              "optionally beside OSMesa llvmpipe");
  cmd->add_option("--workload", o->workloads, "W1 .. W6 (repeat the option; default all)");
  cmd->add_option("--frames", o->frames, "Timed redraws per workload, after the warm-up")->capture_default_str();
  cmd->add_option("--warmup", o->warmup, "Untimed redraws first")->capture_default_str();
  cmd->add_option("--threads", o->threads, "Renderer threads (0: one per core, but one on a 2-core machine; more than one takes the tiled path)")->capture_default_str();
  cmd->add_flag("--reference", o->reference, "Also time OSMesa llvmpipe, interleaved, and print the ratio");
  cmd->add_option("--json", o->jsonPath, "Write the table as JSON");
  cmd->callback([o, &exitCode] { exitCode = bench(*o); });
}

}  // namespace zbuf::cli
