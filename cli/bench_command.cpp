// `zbuf bench`. A redraw is the whole job: clear, transform every vertex, frustum rule,
// setup, rasterize, depth test, resolve of the sample passes, and the picture in memory as
// RGB8, ready to display. The reference is timed the same way: clear, draw, glFinish and
// glReadPixels of the colour, per pass, the passes averaged on the CPU. The two are
// interleaved frame by frame so that a noisy neighbour slows both alike.
#include "cli/bench_command.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <malloc.h>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/bench_between.h"
#include "cli/bench_edit.h"
#include "cli/json_result.h"
#include "cli/command_options.h"
#include "renderer/io/stopwatch.h"
#include "renderer/session/render_options_cli11.h"
#include "renderer/render/pass_kernel.h"
#include "renderer/render/software_renderer.h"
#include "renderer/scene/generators.h"
#include "renderer/scene/triangle_colors.h"
#include "renderer/scene/triangulate.h"
#include "renderer/io/machine_info.h"
#include "renderer/scene/printable.h"
#include "renderer/view/sample_offsets.h"
#ifdef ZBUF_HAVE_REFERENCE
#include "harness/history.h"
#include "reference/osmesa_reference.h"
#endif

namespace zbuf::cli {
namespace {

struct Workload {
  std::string name;
  std::string scene;
  int width, height, samples;
  std::string about;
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
  std::vector<std::string> scenes;  // --scene: more workloads, S1, S2, ... at --size
  std::string size = "512x512";
  int samples = 1;  // --scene: samples per pixel
  int frames = 30, warmup = 3, threads = 0;
  bool reference = false;
  std::string between = "nothing";  // bench_between.h, as given
  Between betweenKind = Between::Nothing;  // parsed once, by the command's callback
  std::string jsonPath, history;
  // --sweep
  bool sweep = false;
  std::string sweepTriangles = "1000,10000,100000,1000000,10000000", sweepCanvas = "100,300,1024,2048,4096";
  int sweepFixedCanvas = 512;
  long long sweepFixedTriangles = 10000;
  std::string csvPath;
  bool edit = false;  // --edit: editing steps instead (bench_edit.h)
};

constexpr double StageTimes::*kStageFields[] = {&StageTimes::clear,  &StageTimes::frustum, &StageTimes::vertex,
                                                &StageTimes::setup,  &StageTimes::raster,  &StageTimes::resolve};
constexpr const char* kStageNames[] = {"clear", "frustum", "vertex", "setup", "raster", "resolve"};


// Peak resident memory since the last reset, in MiB (Linux: VmHWM, reset by clear_refs 5).
void resetPeakMemory() { std::ofstream("/proc/self/clear_refs") << "5"; }
double statusMiB(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field, 0) == 0) return std::stod(line.substr(std::strlen(field))) / 1024.0;
  return 0;
}

// One workload's figures, zbuf's and (with --reference) llvmpipe's, from the same run.
struct Timing {
  std::uint64_t triangles = 0, fragments = 0;  // triangles summed over the passes
  double oursMedian = 0, oursMin = 0, peakMiB = 0, refMedian = 0, refMin = 0;
  double prepareMs = 0, firstMs = 0;  // SoftwareRenderer::prepare at load, then the first redraw
  std::string refRenderer = {};
  StageTimes stages = {};  // mean per timed redraw
  int threads = 1;
};

Timing measure(const std::string& scene, int width, int height, int samples, bool clip, const BenchOptions& o) {
  malloc_trim(0);  // give the last workload's memory back, so this one's peak is its own
  resetPeakMemory();
  // The process holds its libraries before any workload: the workload's peak is what it
  // adds to that.
  const double baseMiB = statusMiB("VmRSS:");
  Timing row;
  // The workload as a front end sets it up: the viewing state's defaults, the size and the
  // samples (session/viewing_state.h).
  ViewingState state;
  state.setScene(loadSceneSource(scene, {}));
  state.setCanvasSize(width, height);
  state.setSamples(samples);
  if (clip) {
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
  std::vector<double> ours, ref;
  StageTimes stages;
  auto timeOurs = [&] {
    const auto t0 = std::chrono::steady_clock::now();
    renderer.redraw(soup, colors, passes);
    ours.push_back(millisecondsSince(t0));
    stages += renderer.stageTimes();
  };
  // --between: the other work before each redraw after the first, zbuf's threads asleep as
  // before llvmpipe's frame.
  auto timeOursAfterOther = [&] {
    if (o.betweenKind != Between::Nothing) {
      renderer.rest();
      runBetween(o.betweenKind);
    }
    timeOurs();
  };
  // As a front end does it: prepare at load, then the first redraw, the one a user times.
  const auto prepareStart = std::chrono::steady_clock::now();
  renderer.prepare(soup, colors, passes);
  row.prepareMs = millisecondsSince(prepareStart);
  timeOurs();
  row.firstMs = ours.front();
  for (int i = 0; i < o.warmup; ++i) timeOursAfterOther();
  ours.clear();
  stages = StageTimes{};
  for (int i = 0; i < o.frames; ++i) timeOursAfterOther();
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
      // zbuf's threads asleep before llvmpipe's frame, as llvmpipe's are before zbuf's: a
      // worker spinning on after its redraw would take a core from llvmpipe's frame.
      renderer.rest();
      const auto t0 = std::chrono::steady_clock::now();
      gl.redrawPrepared(rgb);
      ref.push_back(millisecondsSince(t0));
    }
    row.refMedian = median(ref);
    row.refMin = *std::min_element(ref.begin(), ref.end());
  }
#endif
  row.stages = stages;
  for (double StageTimes::*f : kStageFields) row.stages.*f /= double(ours.size());
  row.stages.setupThreads /= double(ours.size());
  row.stages.rasterThreads /= double(ours.size());
  row.oursMedian = median(ours);
  row.oursMin = *std::min_element(ours.begin(), ours.end());
  row.threads = renderer.threadsUsed();
  return row;
}

void printReferenceLine(const BenchOptions& o, const MachineInfo& machine, const std::string& renderer, int threads) {
  std::printf("machine: %s\n", machine.describe().c_str());
  std::printf("cpu: %s\n", machine.details().c_str());
  if (o.threads == 0)
    std::printf("zbuf: the %s kernel, --threads 0, one per core (%d here) for passes of 2,000 triangles or 1 Mpx and "
                "more, else one\n",
                passKernel().name, threads);
  else
    std::printf("zbuf: the %s kernel, %d thread%s\n", passKernel().name, o.threads, o.threads == 1 ? "" : "s");
  if (o.reference && !renderer.empty())
    std::printf("reference: %s, its default threads; glFinish and read-back included\n", renderer.c_str());
  if (!o.reference) std::printf("between redraws: %s\n", describeBetween(o.betweenKind).c_str());
}

int bench(const BenchOptions& o) {
  if (o.frames < 1) throw UsageError("--frames: expected at least 1");
  std::vector<const Workload*> selected;
  for (const Workload& w : kWorkloads)
    if ((o.workloads.empty() && o.scenes.empty()) ||
        std::find(o.workloads.begin(), o.workloads.end(), w.name) != o.workloads.end())
      selected.push_back(&w);
  if (selected.empty() && o.scenes.empty()) throw UsageError("--workload: expected W1 .. W6");
  if (o.samples < 1 || o.samples > kMaxSamples)
    throw UsageError("--samples: expected 1 to " + std::to_string(kMaxSamples) + ", found " + std::to_string(o.samples));
  std::vector<Workload> custom;
  custom.reserve(o.scenes.size());
  const auto [width, height] = parseDims(o.size, "--size: expected WIDTHxHEIGHT such as 512x512");
  for (const std::string& scene : o.scenes)
    custom.push_back({"S" + std::to_string(custom.size() + 1), scene, width, height, o.samples, "--scene " + scene});
  for (const Workload& w : custom) selected.push_back(&w);
#ifndef ZBUF_HAVE_REFERENCE
  if (o.reference) throw UsageError("--reference: this zbuf was built without OSMesa");
#endif
  std::vector<std::pair<const Workload*, Timing>> rows;
  for (const Workload* w : selected) {
    rows.emplace_back(w, measure(w->scene, w->width, w->height, w->samples, w->clip, o));
    std::fprintf(stderr, "%s done\n", w->name.c_str());
  }
  std::printf("%-3s %9s %10s %3s %3s %10s %10s %9s %9s %9s %9s", "", "triangles", "canvas", "spp", "thr", "median ms",
              "min ms", "first ms", "Mtri/s", "Mfrag/s", "+peak MiB");
  if (o.reference) std::printf(" %12s %10s %8s", "llvmpipe ms", "min ms", "ratio");
  std::printf("\n");
  const MachineInfo machine = thisMachine();
  nlohmann::json doc = {{"frames", o.frames},          {"warmup", o.warmup},
                        {"kernel", passKernel().name}, {"machine", machineJson(machine)},
                        {"between", betweenName(o.betweenKind)}, {"workloads", nlohmann::json::array()}};
  for (const auto& [w, r] : rows) {
    const std::string canvas = std::to_string(w->width) + "x" + std::to_string(w->height);
    std::printf("%-3s %9llu %10s %3d %3d %10.3f %10.3f %9.3f %9.1f %9.1f %9.1f", w->name.c_str(),
                (unsigned long long)(r.triangles / std::uint64_t(w->samples)), canvas.c_str(), w->samples, r.threads,
                r.oursMedian, r.oursMin, r.firstMs, double(r.triangles) / r.oursMedian / 1e3,
                double(r.fragments) / r.oursMedian / 1e3, r.peakMiB);
    if (o.reference) std::printf(" %12.3f %10.3f %7.1fx", r.refMedian, r.refMin, r.refMedian / r.oursMedian);
    std::printf("\n");
    doc["workloads"].push_back({{"name", w->name}, {"scene", w->scene}, {"about", w->about},
                                {"width", w->width}, {"height", w->height}, {"samples", w->samples},
                                {"threads", r.threads},
                                {"median_ms", r.oursMedian}, {"min_ms", r.oursMin}, {"first_ms", r.firstMs},
                                {"prepare_ms", r.prepareMs}, {"peak_mib", r.peakMiB},
                                {"fragments_tested", r.fragments}, {"reference_median_ms", r.refMedian},
                                {"reference_min_ms", r.refMin}, {"reference", r.refRenderer}});
    nlohmann::json& stagesJson = doc["workloads"].back()["stages_ms"];
    for (std::size_t k = 0; k < std::size(kStageNames); ++k) stagesJson[kStageNames[k]] = r.stages.*kStageFields[k];
    doc["workloads"].back()["thread_ms"] = {{"setup", r.stages.setupThreads}, {"raster", r.stages.rasterThreads}};
  }
  std::printf("\nzbuf's stages, mean ms per redraw (pass_kernel.h: StageTimes), and the setup's and raster's\n"
              "thread time, summed over the threads that ran them:\n%-3s",
              "");
  for (const char* name : kStageNames) std::printf(" %9s", name);
  std::printf(" %9s %10s %10s\n", "sum", "setup thr", "raster thr");
  for (const auto& [w, r] : rows) {
    std::printf("%-3s", w->name.c_str());
    for (double StageTimes::*f : kStageFields) std::printf(" %9.3f", r.stages.*f);
    std::printf(" %9.3f %10.3f %10.3f\n", r.stages.total(), r.stages.setupThreads, r.stages.rasterThreads);
  }
  printReferenceLine(o, machine, rows.front().second.refRenderer, SoftwareRenderer(o.threads).threads());
  if (!o.jsonPath.empty()) writeJson(o.jsonPath, doc);
  if (!o.history.empty()) {
#ifdef ZBUF_HAVE_REFERENCE
    std::vector<BenchTiming> timings;
    for (const auto& [w, r] : rows) timings.push_back({w->name, r.oursMedian, r.oursMin, o.reference ? r.refMedian : -1});
    recordBench(o.history, stampNow(), timings);
    std::printf("history: %s, %zu workload%s appended\n", printable(o.history).c_str(), timings.size(),
                timings.size() == 1 ? "" : "s");
#endif
  }
  return 0;
}

// --sweep: how cost grows. Two one-dimensional sweeps through W1 (random:10000:seed=1 at
// 300x300): the triangle count at a fixed canvas, and the canvas at a fixed count. The
// triangles shrink as the count grows (size 10 / sqrt(N), as W1, W3 and W4 do), so that the
// covered area, and the depth complexity, stay about the same and only the count changes.
std::vector<long long> parseCounts(const std::string& text, const char* option) {
  std::vector<long long> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const long long v = std::strtoll(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || v < 1)
      throw UsageError(std::string(option) + ": expected positive whole numbers separated by commas, found '" + item + "'");
    out.push_back(v);
  }
  if (out.empty()) throw UsageError(std::string(option) + ": expected at least one number");
  return out;
}

int sweep(const BenchOptions& o) {
  if (o.frames < 1) throw UsageError("--frames: expected at least 1");
#ifndef ZBUF_HAVE_REFERENCE
  if (o.reference) throw UsageError("--reference: this zbuf was built without OSMesa");
#endif
  const std::vector<long long> counts = parseCounts(o.sweepTriangles, "--sweep-triangles");
  const std::vector<long long> sides = parseCounts(o.sweepCanvas, "--sweep-canvas");
  for (long long side : sides)
    if (side > 16384) throw UsageError("--sweep-canvas: at most 16384 pixels a side, found " + std::to_string(side));
  struct Point {
    std::string axis;
    long long triangles;
    int side;
  };
  std::vector<Point> points;
  for (long long n : counts) points.push_back({"triangles", n, o.sweepFixedCanvas});
  for (long long side : sides) points.push_back({"canvas", o.sweepFixedTriangles, int(side)});
  std::ofstream csv;
  if (!o.csvPath.empty()) {
    csv.open(o.csvPath);
    if (!csv) throw std::runtime_error(o.csvPath + ": cannot write");
    csv << "axis,triangles,width,height,fragments_tested,zbuf_median_ms,zbuf_min_ms,llvmpipe_median_ms,llvmpipe_min_ms\n";
  }
  std::printf("%-9s %10s %11s %11s %10s %10s %12s %8s\n", "axis", "triangles", "canvas", "fragments", "median ms",
              "min ms", "llvmpipe ms", "ratio");
  const MachineInfo machine = thisMachine();
  nlohmann::json doc = {{"frames", o.frames},
                        {"between", betweenName(o.betweenKind)},
                        {"warmup", o.warmup},
                        {"kernel", passKernel().name},
                        {"machine", machineJson(machine)},
                        {"points", nlohmann::json::array()}};
  std::string refRenderer;
  for (const Point& p : points) {
    char scene[96];
    std::snprintf(scene, sizeof scene, "random:%lld:seed=1:size=%.6g", p.triangles, 10.0 / std::sqrt(double(p.triangles)));
    const Timing r = measure(scene, p.side, p.side, 1, false, o);
    refRenderer = r.refRenderer;
    const std::string canvas = std::to_string(p.side) + "x" + std::to_string(p.side);
    std::printf("%-9s %10lld %11s %11llu %10.3f %10.3f", p.axis.c_str(), p.triangles, canvas.c_str(),
                (unsigned long long)r.fragments, r.oursMedian, r.oursMin);
    if (o.reference) std::printf(" %12.3f %7.1fx", r.refMedian, r.refMedian / r.oursMedian);
    std::printf("\n");
    std::fflush(stdout);
    if (csv.is_open())
      csv << p.axis << ',' << p.triangles << ',' << p.side << ',' << p.side << ',' << r.fragments << ',' << r.oursMedian
          << ',' << r.oursMin << ',' << (o.reference ? std::to_string(r.refMedian) : "") << ','
          << (o.reference ? std::to_string(r.refMin) : "") << '\n';
    doc["points"].push_back({{"axis", p.axis}, {"scene", scene}, {"triangles", p.triangles}, {"width", p.side},
                             {"height", p.side}, {"fragments_tested", r.fragments}, {"median_ms", r.oursMedian},
                             {"min_ms", r.oursMin}, {"first_ms", r.firstMs}, {"peak_mib", r.peakMiB},
                             {"reference_median_ms", r.refMedian}, {"reference_min_ms", r.refMin}});
  }
  printReferenceLine(o, machine, refRenderer, SoftwareRenderer(o.threads).threads());
  if (!o.jsonPath.empty()) writeJson(o.jsonPath, doc);
  return 0;
}

}  // namespace

void addBenchCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "Time redraws of the workloads W1-W6 (docs/performance.md), "
                                              "optionally beside OSMesa llvmpipe");
  cmd->add_option("--workload", o->workloads, "W1 .. W6 (repeat the option; default all, or none with --scene)");
  cmd->add_option("--scene", o->scenes,
                  "Also time this scene (a file or generator, e.g. terrain:depth=10 or teapot:64), as S1, S2, ... "
                  "(repeat the option)");
  cmd->add_option("--size", o->size, "--scene: the canvas WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--samples", o->samples,
                  "--scene: samples per pixel, 1 to " + std::to_string(kMaxSamples) + " (the passes side by side, as zbuf render draws them)")
      ->capture_default_str();
  cmd->add_option("--frames", o->frames, "Timed redraws per workload, after the warm-up")->capture_default_str();
  cmd->add_option("--warmup", o->warmup, "Untimed redraws first")->capture_default_str();
  cmd->add_option("--threads", o->threads, "Renderer threads (0, the default: one per core, but a single pass under 2,000 triangles and 1 Mpx is drawn by one; the thr column says how many drew each workload)")->capture_default_str();
  cmd->add_flag("--reference", o->reference, "Also time OSMesa llvmpipe, interleaved, and print the ratio");
  cmd->add_option("--between", o->between,
                  "What runs between zbuf's redraws, on every core: nothing (back to back), caches (64 MB "
                  "written) or branches (pseudo-random branches, which the branch predictor learns instead of "
                  "zbuf's): the state another program's frame leaves, cause by cause")
      ->capture_default_str();
  cmd->add_option("--json", o->jsonPath, "Write the table as JSON");
  cmd->add_option("--history", o->history,
                  "Append the timings (per workload median, minimum, llvmpipe's median) to this SQLite file, with "
                  "the commit and machine (zbuf history FILE draws the trend)");
  cmd->add_flag("--sweep", o->sweep,
                "Instead of W1-W6: time random scenes over triangle counts (at a 512x512 canvas) and canvas sizes "
                "(at 10,000 triangles), for scripts/plot-sweep");
  cmd->add_option("--sweep-triangles", o->sweepTriangles, "--sweep: the triangle counts")->capture_default_str();
  cmd->add_option("--sweep-canvas", o->sweepCanvas, "--sweep: the canvas sides, in pixels")->capture_default_str();
  cmd->add_option("--csv", o->csvPath, "--sweep: also write the table as CSV");
  cmd->add_flag("--edit", o->edit,
                "Instead of W1-W6: time one editing step as zbuf-view makes it (a vertex drag's move, a brush dab) on "
                "each --scene (default grid:707x707), beside a rebuild of the scene and its redraw (docs/editing.md)");
  cmd->callback([o, &exitCode] {
    o->betweenKind = parseBetween(o->between);
    if (o->betweenKind != Between::Nothing) {
      if (o->reference)
        throw UsageError("--between: not with --reference, whose llvmpipe frame comes between zbuf's redraws already");
      if (o->edit) throw UsageError("--between: not with --edit");
    }
    prepareBetween(o->betweenKind);
    if (!o->sweep && !o->csvPath.empty()) throw UsageError("--csv: only with --sweep");
    if (o->sweep && !o->history.empty()) throw UsageError("--history: not with --sweep");
    if (o->edit) {
      if (o->sweep) throw UsageError("--edit: not with --sweep");
      if (!o->workloads.empty()) throw UsageError("--workload: not with --edit (it times --scene)");
      if (!o->history.empty()) throw UsageError("--history: not with --edit");
      exitCode = benchEdit({o->scenes, o->size, o->frames, o->warmup, o->threads, o->reference, o->jsonPath});
      return;
    }
#ifndef ZBUF_HAVE_REFERENCE
    if (!o->history.empty()) throw UsageError("--history: this zbuf was built without OSMesa, and so without its harness");
#endif
    exitCode = o->sweep ? sweep(*o) : bench(*o);
  });
}

}  // namespace zbuf::cli
