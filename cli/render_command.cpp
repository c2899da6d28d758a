// `zbuf render`. Loads the scene, redraws it --repeat times (each redraw the whole job),
// and writes the colour, depth, depth visualization and JSON the options ask for.
#include "cli/render_command.h"

#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <unistd.h>

#include "cli/json_result.h"
#include "cli/command_options.h"
#include "renderer/session/render_options_cli11.h"
#include "renderer/framebuffer/depth_visualization.h"
#include "renderer/framebuffer/sample_accumulator.h"
#include "renderer/io/image_io.h"
#include "renderer/render/software_renderer.h"
#include "renderer/io/stopwatch.h"

namespace zbuf::cli {
namespace {

struct RenderCommandOptions {
  RenderOptions view;
  std::string output, depthPath, depthVisPath, jsonPath, progressiveDir;
  int repeat = 1, threads = 0;
  bool quiet = false;
};

void printCounts(const Counts& c) {
  std::printf(
      "triangles: %llu input, %llu degenerate_3d, %llu outside, %llu backfacing, "
      "%llu degenerate_2d, %llu rasterized\n"
      "fragments: %llu tested, %llu written\n",
      (unsigned long long)c.input, (unsigned long long)c.degenerate3d,
      (unsigned long long)c.outside, (unsigned long long)c.backfacing,
      (unsigned long long)c.degenerate2d, (unsigned long long)c.rasterized,
      (unsigned long long)c.fragmentsTested, (unsigned long long)c.fragmentsWritten);
}

// Outputs are checked before any work, so that a typo in a path does not cost a render.
void checkOutputs(const RenderCommandOptions& o) {
  const std::pair<const char*, const std::string*> outputs[] = {
      {"-o", &o.output}, {"--depth", &o.depthPath}, {"--depth-vis", &o.depthVisPath}, {"--json", &o.jsonPath}};
  for (const auto& [option, path] : outputs) {
    if (path->empty()) continue;
    const std::filesystem::path parent = std::filesystem::path(*path).parent_path();
    std::error_code ec;
    if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
      throw UsageError(std::string(option) + ": " + *path + ": the folder " + parent.string() + " does not exist");
  }
  if (!o.depthPath.empty()) {
    std::string ext = std::filesystem::path(o.depthPath).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".exr" && ext != ".tif" && ext != ".tiff")
      throw UsageError("--depth: " + o.depthPath + ": depth is float window z and needs .exr or .tif "
                       "(for a picture of it, use --depth-vis)");
  }
}

int run(const RenderCommandOptions& o) {
  if (o.repeat < 1) throw UsageError("--repeat: expected a count of at least 1");
  checkOutputs(o);
  RenderRequest p = prepare(o.view);
  SoftwareRenderer renderer(o.threads);
  // On a terminal, a redraw that runs past a second shows its passes and the time left; the
  // line is cleared when the redraw ends. Never in a pipe or a file.
  std::chrono::steady_clock::time_point redrawStart;
  bool progressShown = false;
  double lastShown = 0;
  if (!o.quiet && ::isatty(STDERR_FILENO)) {
    renderer.setProgress([&](int done, int total) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - redrawStart).count();
      if (done < total && (s < 1.0 || s - lastShown < 0.1)) return;  // past a second, ten lines a second
      if (done == total && !progressShown) return;
      progressShown = true;
      lastShown = s;
      if (done == total) {
        std::fprintf(stderr, "\r\033[K");
      } else {
        std::fprintf(stderr, "\rrender: pass %d/%d, %.1f s, about %.1f s left\033[K", done, total, s,
                     s / done * (total - done));
      }
      std::fflush(stderr);
    });
  }
  // The renderer's part of loading (SoftwareRenderer::prepare), timed on its own, so that
  // the first redraw is what a Redraw button costs.
  const auto prepareStart = std::chrono::steady_clock::now();
  renderer.prepare(p.soup(), p.colors(), p.passes);
  const double prepareMs =
      millisecondsSince(prepareStart);
  std::vector<double> ms;
  ms.reserve(o.repeat);
  for (int i = 0; i < o.repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    redrawStart = t0;
    renderer.redraw(p.soup(), p.colors(), p.passes);
    const auto t1 = std::chrono::steady_clock::now();
    ms.push_back(millisecondsOf(t1 - t0));
  }
  if (!o.progressiveDir.empty()) {
    // Not timed: one image per pass count, the average of the first k passes.
    std::filesystem::create_directories(o.progressiveDir);
    SampleAccumulator soFar;
    soFar.reset(p.job.width, p.job.height);
    renderer.redraw(p.soup(), p.colors(), p.passes, [&](int k, const RenderResult& pass) {
      soFar.add(pass.rgb, pass.depth);
      std::vector<std::uint8_t> rgb;
      std::vector<float> depth;
      soFar.resolve(rgb, depth);
      char name[32];
      std::snprintf(name, sizeof name, "pass-%03d.png", k);
      writeRgb8((std::filesystem::path(o.progressiveDir) / name).string(), p.job.width, p.job.height, rgb);
    });
  }
  const Counts& counts = renderer.counts();
  const int w = p.job.width, h = p.job.height;
  if (!o.output.empty()) writeRgb8(o.output, w, h, renderer.rgb());
  if (!o.depthPath.empty() || !o.depthVisPath.empty()) {
    const std::vector<float> depth = renderer.depth();
    if (!o.depthPath.empty()) writeDepth(o.depthPath, w, h, depth);
    if (!o.depthVisPath.empty()) writeRgb8(o.depthVisPath, w, h, visualizeDepth(depth));
  }
  if (!o.jsonPath.empty()) {
    nlohmann::json doc = renderJson(p, o.view.scene, counts, "zbuf", ms, renderer.passCounts());
    doc["prepare_ms"] = prepareMs;
    writeJson(o.jsonPath, doc);
  }
  if (!o.quiet) {
    if (p.samples > 1) std::printf("counts summed over %d sample passes:\n", p.samples);
    printCounts(counts);
    if (p.frustumMode == FrustumMode::Clip)
      std::printf("clipping: %llu triangles clipped into %llu pieces\n", (unsigned long long)counts.clipped,
                  (unsigned long long)counts.pieces);
    if (p.soup().degeneratePolygons)
      std::printf("polygons with fewer than 3 vertices: %llu\n",
                  (unsigned long long)p.soup().degeneratePolygons);
    std::printf("redraw: %.3f ms median, %.3f ms min over %d redraw%s (%dx%d, %d sample%s); first %.3f ms, "
                "after %.3f ms of preparing at load\n",
                median(ms), *std::min_element(ms.begin(), ms.end()), o.repeat, o.repeat == 1 ? "" : "s", w, h,
                p.samples, p.samples == 1 ? "" : "s", ms.front(), prepareMs);
  }
  return 0;
}

}  // namespace

void addRenderCommand(CLI::App& app, int& exitCode) {
  auto options = std::make_shared<RenderCommandOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scene with the software Z-buffer renderer");
  addRenderOptions(*cmd, options->view);
  cmd->add_option("-o,--output", options->output, "Colour image to write (PNG, TIFF, EXR, ... by extension)");
  cmd->add_option("--depth", options->depthPath, "Depth image to write: float window z (EXR or TIFF)");
  cmd->add_option("--depth-vis", options->depthVisPath, "Depth visualization to write (PNG)");
  cmd->add_option("--json", options->jsonPath, "Render result to write as JSON");
  cmd->add_option("--repeat", options->repeat, "Redraw N times and report the median and minimum time")
      ->capture_default_str();
  cmd->add_option("--threads", options->threads, "Render threads (0, the default: one per core, but a single pass under 2,000 triangles and 1 Mpx is drawn by one); the picture is the same for any")
      ->capture_default_str();
  cmd->add_option("--progressive", options->progressiveDir,
                  "Also write the image after each sample pass, DIR/pass-001.png ... (the average so far)");
  cmd->add_flag("-q,--quiet", options->quiet, "Print nothing on success");
  cmd->callback([options, &exitCode] { exitCode = run(*options); });
}

}  // namespace zbuf::cli
