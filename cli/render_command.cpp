// `zbuf render`. Loads the scene, redraws it --repeat times (each redraw the whole job),
// and writes the colour, depth, depth visualization and JSON the options ask for.
#include "cli/render_command.h"

#include <chrono>
#include <cstdio>
#include <memory>

#include "cli/json_result.h"
#include "cli/view_options.h"
#include "renderer/framebuffer/depth_visualization.h"
#include "renderer/io/image_io.h"
#include "renderer/render/software_renderer.h"

namespace zbuf::cli {
namespace {

struct RenderOptions {
  ViewOptions view;
  std::string output, depthPath, depthVisPath, jsonPath;
  int repeat = 1;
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

int run(const RenderOptions& o) {
  if (o.repeat < 1) throw UsageError("--repeat: expected a count of at least 1");
  PreparedRender p = prepare(o.view);
  SoftwareRenderer renderer;
  std::vector<double> ms;
  ms.reserve(o.repeat);
  for (int i = 0; i < o.repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    renderer.redraw(p.soup, p.colors, p.job);
    const auto t1 = std::chrono::steady_clock::now();
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  const Counts& counts = renderer.counts();
  const int w = p.job.width, h = p.job.height;
  if (!o.output.empty()) writeRgb8(o.output, w, h, renderer.rgb());
  if (!o.depthPath.empty() || !o.depthVisPath.empty()) {
    const std::vector<float> depth = renderer.framebuffer().depthAsFloat();
    if (!o.depthPath.empty()) writeDepth(o.depthPath, w, h, depth);
    if (!o.depthVisPath.empty()) writeRgb8(o.depthVisPath, w, h, visualizeDepth(depth));
  }
  if (!o.jsonPath.empty()) writeJson(o.jsonPath, renderJson(p, o.view.scene, counts, "zbuf", ms));
  if (!o.quiet) {
    printCounts(counts);
    if (p.soup.degeneratePolygons)
      std::printf("polygons with fewer than 3 vertices: %llu\n",
                  (unsigned long long)p.soup.degeneratePolygons);
    std::printf("redraw: %.3f ms median, %.3f ms min over %d redraw%s (%dx%d)\n", median(ms),
                *std::min_element(ms.begin(), ms.end()), o.repeat, o.repeat == 1 ? "" : "s", w, h);
  }
  return 0;
}

}  // namespace

void addRenderCommand(CLI::App& app, int& exitCode) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scene with the software Z-buffer renderer");
  options->view.addTo(*cmd);
  cmd->add_option("-o,--output", options->output, "Colour image to write (PNG, TIFF, EXR, ... by extension)");
  cmd->add_option("--depth", options->depthPath, "Depth image to write: float window z (EXR or TIFF)");
  cmd->add_option("--depth-vis", options->depthVisPath, "Depth visualization to write (PNG)");
  cmd->add_option("--json", options->jsonPath, "Render result to write as JSON");
  cmd->add_option("--repeat", options->repeat, "Redraw N times and report the median and minimum time")
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", options->quiet, "Print nothing on success");
  cmd->callback([options, &exitCode] { exitCode = run(*options); });
}

}  // namespace zbuf::cli
