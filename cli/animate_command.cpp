// `zbuf animate SCENE KEYS.json`: every frame of a range rendered through the same viewing
// state as `zbuf render --keys KEYS.json --frame F` (so a frame is exactly that command's
// picture, byte for byte), written as numbered images and optionally an animated GIF; with
// --shard K/N only the K-th of N contiguous slices of the frames, for spreading a long
// animation over machines.
#include "cli/animate_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <regex>

#include <unistd.h>

#include "cli/command_options.h"
#include "renderer/session/render_options_cli11.h"
#include "renderer/io/image_io.h"
#include "renderer/render/software_renderer.h"
#include "renderer/io/stopwatch.h"

namespace zbuf::cli {
namespace {

struct AnimateOptions {
  RenderOptions view;
  std::string keysFile, frames, output = "frames/frame-%04d.png", gif, shard = "1/1";
  double fps = 0;  // 0: the file's
  int threads = 0;
  bool quiet = false, gifFromFrames = false;
};

std::pair<int, int> parseRange(const std::string& text) {
  const std::regex range(R"(\s*(-?\d+)\s*\.\.\s*(-?\d+)\s*)");
  std::smatch m;
  if (!std::regex_match(text, m, range)) throw UsageError("--frames: expected A..B such as 1..48, found '" + text + "'");
  const long long a = std::stoll(m[1]), b = std::stoll(m[2]);
  if (a > b) throw UsageError("--frames: the first frame " + m[1].str() + " comes after the last " + m[2].str());
  if (a < -1000000000 || b > 1000000000) throw UsageError("--frames: frames are limited to +-1e9");
  return {int(a), int(b)};
}

// The output name for a frame: the pattern's one printf conversion (%d, %04d, ...) filled.
std::string frameName(const std::string& pattern, int frame) {
  std::vector<char> out(pattern.size() + 32);
  std::snprintf(out.data(), out.size(), pattern.c_str(), frame);
  return out.data();
}

void checkPattern(const std::string& pattern) {
  const std::regex one(R"(^([^%]|%%)*%0?[0-9]{0,2}d([^%]|%%)*$)");
  if (!std::regex_match(pattern, one))
    throw UsageError("-o: " + pattern + ": expected one frame number conversion such as %04d (frame-%04d.png)");
  const std::filesystem::path parent = std::filesystem::path(frameName(pattern, 0)).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
}

int run(AnimateOptions o) {
  if (!o.view.keys.empty()) throw UsageError("--keys: give the keyframe file as the second argument, KEYS.json");
  if (!o.view.motion.empty()) throw UsageError("--motion: zbuf animate takes its motion from KEYS.json");
  if (o.view.frame != 0) throw UsageError("--frame: zbuf animate renders --frames A..B");
  o.view.keys = o.keysFile;
  checkPattern(o.output);
  const auto [shardK, shardN] = parseShard(o.shard);
  if (!o.gif.empty() && shardN > 1)
    throw UsageError("--gif: a GIF needs every frame; make it from one unsharded run (or from the frames afterwards, "
                     "with --gif-from-frames)");
  if (o.gifFromFrames && o.gif.empty()) throw UsageError("--gif-from-frames: give --gif OUT.gif to write");
  if (o.fps < 0 || !std::isfinite(o.fps)) throw UsageError("--fps: expected a positive number");

  ViewingState state = makeViewingState(o.view);
  const Animation& animation = *state.animation();
  std::pair<int, int> range;
  if (!o.frames.empty()) {
    range = parseRange(o.frames);
  } else if (animation.frames) {
    range = *animation.frames;
  } else {
    const auto [lo, hi] = animation.keyedRange();
    range = {int(std::floor(lo)), int(std::ceil(hi))};
  }
  // Shard K of N: the K-th of N contiguous slices, as even as whole frames allow.
  const long long count = (long long)range.second - range.first + 1;
  const int first = int(range.first + count * (shardK - 1) / shardN);
  const int last = int(range.first + count * shardK / shardN - 1);
  const double fps = o.fps > 0 ? o.fps : animation.fps;

  if (o.gifFromFrames) {
    // The frames a sharded run drew (every shard's -o), read back in order: a frame that is
    // not there is a shard that did not finish, named by its file.
    const int width = state.view().width, height = state.view().height;
    std::vector<std::vector<std::uint8_t>> frames;
    for (int f = range.first; f <= range.second; ++f) {
      const std::string name = frameName(o.output, f);
      if (!std::filesystem::is_regular_file(name))
        throw std::runtime_error(name + ": not there: frame " + std::to_string(f) + " of " +
                                 std::to_string(range.first) + ".." + std::to_string(range.second) +
                                 " was not drawn (a shard that did not finish?)");
      int w = 0, h = 0;
      frames.push_back(readRgb8(name, w, h));
      if (w != width || h != height)
        throw std::runtime_error(name + ": " + std::to_string(w) + "x" + std::to_string(h) + ", but the view is " +
                                 std::to_string(width) + "x" + std::to_string(height));
    }
    writeAnimation(o.gif, width, height, frames, fps);
    if (!o.quiet) std::printf("%s: %zu frames at %g frames/s, from %s\n", o.gif.c_str(), frames.size(), fps, o.output.c_str());
    return 0;
  }

  SoftwareRenderer renderer(o.threads);
  const bool tty = !o.quiet && ::isatty(STDERR_FILENO);
  std::vector<std::vector<std::uint8_t>> gifFrames;
  const auto start = std::chrono::steady_clock::now();
  int done = 0;
  const int total = std::max(0, last - first + 1);
  for (int f = first; f <= last; ++f) {
    const auto t0 = std::chrono::steady_clock::now();
    state.setFrame(f);
    const RenderRequest r = state.request();
    renderer.redraw(r.soup(), r.colors(), r.passes);
    const std::string name = frameName(o.output, f);
    writeRgb8(name, r.job.width, r.job.height, renderer.rgb());
    if (!o.gif.empty()) gifFrames.push_back(renderer.rgb());
    ++done;
    const auto now = std::chrono::steady_clock::now();
    const double ms = millisecondsOf(now - t0);
    const double elapsed = std::chrono::duration<double>(now - start).count();
    if (tty) {
      const int width = 30, filled = total ? width * done / total : width;
      std::fprintf(stderr, "\r[%s%s] %d/%d frames, %.1f frames/s, about %.0f s left ", std::string(filled, '#').c_str(),
                   std::string(width - filled, '.').c_str(), done, total, done / elapsed,
                   elapsed / done * (total - done));
      if (done == total) std::fprintf(stderr, "\n");
    } else if (!o.quiet) {
      std::printf("frame %d: %s (%d pass%s, %.1f ms)\n", f, name.c_str(), r.samples, r.samples == 1 ? "" : "es", ms);
    }
  }
  if (!o.gif.empty()) {
    writeAnimation(o.gif, state.view().width, state.view().height, gifFrames, fps);
    if (!o.quiet) std::printf("%s: %zu frames at %g frames/s\n", o.gif.c_str(), gifFrames.size(), fps);
  }
  if (!o.quiet) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%d frames (%d..%d%s) in %.2f s\n", total, first, last,
                shardN > 1 ? (", shard " + o.shard + " of " + std::to_string(range.first) + ".." +
                              std::to_string(range.second)).c_str()
                           : "",
                seconds);
  }
  return 0;
}

}  // namespace

void addAnimateCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<AnimateOptions>();
  CLI::App* cmd = app.add_subcommand("animate", "Render a keyframed animation frame by frame (docs/animation.md)");
  addRenderOptions(*cmd, o->view);
  cmd->add_option("KEYS", o->keysFile, "The keyframe file (.json)")->required();
  cmd->add_option("--frames", o->frames, "The frames A..B to render (default: the file's \"frames\", else its keys')");
  cmd->add_option("-o,--output", o->output, "Frame images, with one %d conversion for the frame number")
      ->capture_default_str();
  cmd->add_option("--gif", o->gif, "Also write the frames as an animated GIF");
  cmd->add_flag("--gif-from-frames", o->gifFromFrames,
                "Draw nothing: write --gif from the frames already on disk (-o, over --frames), as the shards of a "
                "sharded run left them");
  cmd->add_option("--fps", o->fps, "Frames per second of the GIF (default: the file's fps, else 24)");
  cmd->add_option("--shard", o->shard, "Render only the K-th of N slices of the frames, K/N")->capture_default_str();
  cmd->add_option("--threads", o->threads, "Render threads (0, the default: one per core, but a single pass under 2,000 triangles and 1 Mpx is drawn by one); the pictures are the same for any")
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", o->quiet, "Print nothing on success");
  cmd->callback([o, &exitCode] { exitCode = run(*o); });
}

}  // namespace zbuf::cli
