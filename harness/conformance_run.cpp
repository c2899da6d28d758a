// The conformance run. See conformance_run.h.
#include "harness/conformance_run.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include <future>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "renderer/math/decimal.h"
#include "renderer/scene/composer.h"
#include "renderer/scene/generators.h"
#include "renderer/scene/load_scene.h"

#include "renderer/framebuffer/depth_visualization.h"
#include "harness/candidate_sandbox.h"
#include "harness/judgement.h"
#include "harness/neighbourhood.h"
#include "renderer/io/image_io.h"
#include "renderer/io/subprocess.h"
#include "renderer/scene/printable.h"
#include "renderer/scene/triangle_colors.h"
#include "renderer/render/software_renderer.h"

namespace fs = std::filesystem;

namespace zbuf {
namespace {

void writeZ24(const std::string& path, int w, int h, const std::vector<std::uint32_t>& z) {
  // As 32-bit integers, so the reference's depth comes back exactly.
  std::vector<float> asFloat(z.size());
  for (std::size_t i = 0; i < z.size(); ++i) asFloat[i] = float(z[i]);  // exact below 2^24
  writeDepth(path, w, h, asFloat);
}

std::vector<std::uint32_t> readZ24(const std::string& path) {
  int w = 0, h = 0;
  const std::vector<float> asFloat = readDepth(path, w, h);
  std::vector<std::uint32_t> z(asFloat.size());
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = std::uint32_t(asFloat[i]);
  return z;
}

nlohmann::json countsToJson(const Counts& c) {
  return {{"input", c.input}, {"degenerate_3d", c.degenerate3d}, {"outside", c.outside},
          {"fragments_written", c.fragmentsWritten}};
}

bool caseUses(const SuiteCase& c, const std::string& driver) {
  return std::find(c.drivers.begin(), c.drivers.end(), driver) != c.drivers.end();
}

// A case as this run draws it: candidates are asked for triangle-id colours (--colors id),
// so the reference draws those too (flat: Id colours are the same on every vertex).
ConformanceCase caseForRun(const SuiteCase& sc, const ConformOptions& o) {
  ConformanceCase c = makeCase(sc);
  if (!o.candidates.empty()) {
    c.colorMode = ColorMode::Id;
    c.job.shading = Shading::Flat;
    for (RenderJob& p : c.passes) p.shading = Shading::Flat;
  }
  if (c.job.shading == Shading::Smooth && c.samples > 1)
    throw std::runtime_error("smooth shading is compared in single-pass cases only (this one has " +
                             std::to_string(c.samples) + " samples)");
  return c;
}

RenderJob flatJob(RenderJob job) {
  job.shading = Shading::Flat;
  return job;
}

// Runs in the child: every selected case that names this driver, pictures into outDir.
int renderReferenceCases(ReferenceDriver driver, const std::vector<SuiteCase>& cases, const ConformOptions& o) {
  for (const SuiteCase& sc : cases) {
    if (!caseUses(sc, driverName(driver))) continue;
    const std::string& name = sc.name;
    const fs::path dir = fs::path(o.outDir) / "cases" / name;
    try {
      const ConformanceCase c = caseForRun(sc, o);
      const std::vector<std::uint32_t> colors = renderColors(c.soup, c.colorMode, c.job.shading);
      ReferenceBackend& gl = osmesaBackend(driver);
      fs::create_directories(dir);
      const std::string base = (dir / driverName(driver)).string();
      if (c.job.shading == Shading::Smooth) {
        // The coverage and depth that smooth colours cannot show (compareSmooth).
        const RenderResult id = gl.render(c.soup, triangleColors(c.soup, ColorMode::Id), flatJob(c.job));
        writeRgb8(base + "-id.png", id.width, id.height, id.rgb);
        writeZ24(base + "-id-z24.exr", id.width, id.height, id.depthZ24);
      }
      const RenderResult r = c.samples > 1
          ? gl.render(c.soup, colors, c.passes, [&](int k, const RenderResult& pass) {
              const std::string p = base + "-pass-" + std::to_string(k);
              writeRgb8(p + ".png", pass.width, pass.height, pass.rgb);
              writeZ24(p + "-z24.exr", pass.width, pass.height, pass.depthZ24);
            })
          : gl.render(c.soup, colors, c.job);
      double matrixDifference = -1;
      if (c.view) {
        const ViewMatrices theirs = gl.matrices(*c.view, c.camera);
        matrixDifference = 0;
        for (int col = 0; col < 4; ++col)
          for (int row = 0; row < 4; ++row)
            for (const auto& [a, b] : {std::pair{c.job.eyeFromWorld[col][row], theirs.eyeFromWorld[col][row]},
                                       std::pair{c.job.clipFromEye[col][row], theirs.clipFromEye[col][row]}})
              matrixDifference = std::max(matrixDifference, std::abs(a - b) / std::max(1.0, std::abs(a)));
      }
      writeRgb8(base + ".png", r.width, r.height, r.rgb);
      if (c.samples > 1) writeDepth(base + "-depth.exr", r.width, r.height, r.depth);  // the mean over passes
      else writeZ24(base + "-z24.exr", r.width, r.height, r.depthZ24);
      writeRgb8(base + "-depth.png", r.width, r.height, visualizeDepth(r.depth));
      std::ofstream(base + ".json") << nlohmann::json{{"renderer", r.renderer}, {"counts", countsToJson(r.counts)},
                                                      {"matrix_difference", matrixDifference}}.dump(2);
    } catch (const std::exception& e) {
      // The parent finds no pictures for this case and reports it; the other cases go on.
      std::fprintf(stderr, "zbuf conform: %s with %s: %s\n", name.c_str(), driverName(driver), e.what());
    }
  }
  return 0;
}

// What a reference worker draws: the driver, the output folder, whether candidates are judged
// (they are drawn in id colours) and the cases as selected and narrowed.
void writeReferenceOrder(const std::string& file, ReferenceDriver driver, const std::vector<SuiteCase>& cases,
                         const ConformOptions& o) {
  nlohmann::json list = nlohmann::json::array();
  for (const SuiteCase& c : cases)
    list.push_back({{"name", c.name},       {"file", c.file},       {"scene", c.scene},
                    {"camera", c.camera},   {"view", c.view},       {"drivers", c.drivers},
                    {"depth_formats", c.depthFormats}});
  const nlohmann::json order{{"zbuf-reference-order", 1},
                             {"driver", driverName(driver)},
                             {"out", o.outDir},
                             {"candidates", !o.candidates.empty()},
                             {"cases", list}};
  std::ofstream out(file, std::ios::binary);
  out << order.dump(1);
  if (!out) throw std::runtime_error(file + ": cannot be written");
}

// One pass's pictures, or one sample's: base + ".png" and base + "-z24.exr".
RenderResult loadPictures(const std::string& base) {
  RenderResult r;
  r.rgb = readRgb8(base + ".png", r.width, r.height);
  r.depthZ24 = readZ24(base + "-z24.exr");
  r.depth.resize(r.depthZ24.size());
  for (std::size_t i = 0; i < r.depth.size(); ++i) r.depth[i] = float(double(r.depthZ24[i]) / double(kZ24Max));
  return r;
}

RenderResult loadReference(const fs::path& dir, ReferenceDriver driver, int samples, std::string& renderer,
                           Counts& counts, double& matrixDifference) {
  const std::string base = (dir / driverName(driver)).string();
  RenderResult r;
  if (samples > 1) {
    r.rgb = readRgb8(base + ".png", r.width, r.height);
    int w = 0, h = 0;
    r.depth = readDepth(base + "-depth.exr", w, h);
  } else {
    r = loadPictures(base);
  }
  std::ifstream in(base + ".json");
  const nlohmann::json doc = nlohmann::json::parse(in);
  renderer = doc["renderer"].get<std::string>();
  counts.input = doc["counts"]["input"];
  counts.degenerate3d = doc["counts"]["degenerate_3d"];
  counts.outside = doc["counts"]["outside"];
  counts.fragmentsWritten = doc["counts"]["fragments_written"];
  matrixDifference = doc.value("matrix_difference", -1.0);
  return r;
}

}  // namespace

std::string shownPictureName(const std::string& picture) {
  const fs::path p(picture);
  return p.stem().string() + "-shown" + p.extension().string();
}

std::string closeUpName(const std::string& driver, const std::string& variant, std::size_t k) {
  return "closeup-" + driver + "-" + variant + "-" + std::to_string(k + 1) + ".png";
}

BarSpec barFor(ReferenceDriver driver, DepthFormat format) {
  return defaultBars().at(std::string(driverName(driver)) + "/" + std::string(toString(format)));
}

bool ConformResult::passed() const {
  if (!errors.empty()) return false;
  if (outcomes.empty()) return cases.empty();  // a shard that holds no case (nothing that failed to run)
  for (const CaseOutcome& o : outcomes)
    if (!o.comparison.passed) return false;
  return true;
}

std::vector<Suite> loadSuites(const ConformOptions& o) {
  std::vector<Suite> suites;
  if (o.suites.empty()) suites.push_back(loadSuite(bundledSuitePath(o.context.sourceDir)));
  for (const std::string& path : o.suites) suites.push_back(loadSuite(path));
  return suites;
}

std::vector<std::string> labelFileNames(const std::vector<std::string>& labels) {
  std::vector<std::string> out;
  for (const std::string& label : labels) {
    std::string name;
    for (char ch : label.substr(0, 64))
      name += std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '.' || ch == '_' ? ch : '_';
    if (name.empty()) name = "candidate";
    if (name[0] == '.') name[0] = '_';  // never "." or "..", nor a hidden file
    std::string unique = name;
    for (int k = 2; std::find(out.begin(), out.end(), unique) != out.end(); ++k) unique = name + "-" + std::to_string(k);
    out.push_back(unique);
  }
  return out;
}

void nameCandidateFiles(std::vector<Candidate>& candidates) {
  std::vector<std::string> labels;
  for (const Candidate& c : candidates) labels.push_back(c.label);
  const std::vector<std::string> names = labelFileNames(labels);
  for (std::size_t i = 0; i < names.size(); ++i) candidates[i].fileName = names[i];
}

std::vector<SuiteCase> selectCases(const std::vector<Suite>& suites, const std::string& filter, int shardIndex,
                                   int shardCount) {
  std::vector<SuiteCase> out;
  std::map<std::string, std::string> seen;  // case name -> its file
  std::size_t k = 0;
  for (const Suite& suite : suites)
    for (const SuiteCase& c : suite.cases) {
      if (!globMatch(filter, c.name)) continue;
      if (const auto [it, fresh] = seen.emplace(c.name, c.file); !fresh)
        throw SuiteError(c.file + ": a case named '" + c.name + "' is in " + it->second + " too");
      if (int(k % std::size_t(shardCount)) == shardIndex - 1) {
        out.push_back(c);
        out.back().index = k;
      }
      ++k;
    }
  return out;
}

namespace {

// What was judged for one case: zbuf's picture in one depth format, or a candidate's.
struct Judged {
  std::string renderer = "zbuf", variant, picture;
  bool candidate = false;
  DepthFormat format = DepthFormat::Z24;
  RenderResult final;
  RenderResult id;                   // smooth shading: the same job flat in Id colours
  std::vector<RenderResult> passes;  // zbuf's sample passes, when several
  int exitStatus = 0, signal = 0;    // a candidate's exit status, or the signal that ended it
  bool timedOut = false;
  double seconds = -1;
  std::string command, failure;      // failure: why a candidate gave nothing to compare
};

struct Entry {
  SuiteCase sc;
  ConformanceCase c;
  std::vector<Judged> judged;
};

// The bar a candidate is held to: the case's "candidate" bar, else its bar for the driver
// and its first depth format.
const BarSpec& candidateBar(const SuiteCase& sc, const std::string& driver) {
  const auto it = sc.bars.find("candidate");
  return it != sc.bars.end() ? it->second : sc.bar(driver, sc.depthFormats.front());
}

// A candidate's log: what it prints for one case, kept up to this many bytes, its head and its
// tail (the middle is counted and dropped, so that a candidate that prints without end fills
// no disk, and the last lines, which say why it failed, are kept).
constexpr std::size_t kCandidateLogCap = std::size_t(1) << 20;

// `command` run by /bin/sh with `args` appended as "$@" (so that no argument is re-split), in
// `work`, in a process group of its own so that a time-out stops everything it started;
// stdout and stderr into `log`. What it left running, even in a session of its own, is killed
// when it ends (the run is the subreaper of its descendants, and no other child runs meanwhile).
SpawnResult runCommand(const std::string& command, const std::vector<std::string>& args, double timeout,
                       const fs::path& work, const std::string& log, const Sandbox* sandbox) {
  SpawnOptions spawn;
  // A simple command replaces the shell (exec), so that a signal that ends it is seen as one;
  // of a compound one (;, &&, |, ...) the shell reports a signal as the status 128 + N.
  const bool simple = command.find_first_of(";&|<>()`$\n{}") == std::string::npos;
  spawn.argv = {"/bin/sh", "-c", (simple ? "exec " : "") + command + " \"$@\"", "sh"};
  spawn.argv.insert(spawn.argv.end(), args.begin(), args.end());
  if (sandbox) {
    // The folder of the program the command names by its path (fromHere made it absolute).
    const std::size_t start = command.find_first_not_of(" \t");
    const std::string first = start == std::string::npos ? "" : command.substr(start, command.find_first_of(" \t", start) - start);
    std::error_code ec;
    const bool path = !first.empty() && first[0] == '/' && shellCommand({first}) == first && fs::exists(first, ec);
    spawn.argv = sandbox->wrap(spawn.argv, work.string(), path ? fs::path(first).parent_path().string() : "");
  }
  spawn.timeoutSeconds = timeout;
  spawn.workingDirectory = work.string();
  spawn.logFile = log;
  spawn.outputCap = kCandidateLogCap;
  spawn.keepHeadAndTail = true;
  SpawnResult r = runProcess(spawn);
  killDescendants();
  if (r.end == SpawnResult::End::NotStarted)
    throw std::runtime_error("could not start a process for the candidate (" + r.startError + ")");
  if (sandbox && sandbox->reportsSignalsAsStatus() && r.end == SpawnResult::End::Exited && r.exitCode > 128 &&
      r.exitCode <= 128 + 64) {
    r.end = SpawnResult::End::Signalled;  // bubblewrap's 128 + N for a child that signal N ended
    r.signal = r.exitCode - 128;
  }
  return r;
}

// A folder of its own for one candidate's run of one case, outside the run's output folder,
// which the candidate is never given: it holds the case's inputs, then the candidate's outputs.
struct WorkFolder {
  fs::path path;
  WorkFolder() {
    std::string name = (fs::temp_directory_path() / "zbuf-candidate-XXXXXX").string();
    if (!::mkdtemp(name.data())) throw std::runtime_error("no scratch folder for the candidate: " + name);
    path = name;
  }
  ~WorkFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  WorkFolder(const WorkFolder&) = delete;
  WorkFolder& operator=(const WorkFolder&) = delete;
};

// A file the candidate wrote, into the case's folder: only a regular file (not a link the
// candidate planted to something else), copied since the scratch folder may be on another disk.
void keepOutput(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::remove(to, ec);
  if (!fs::is_regular_file(fs::symlink_status(from, ec))) return;
  fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
}

// The scene a candidate reads: a Composer file as it is; a generator, pattern or foreign
// mesh written as Composer ASCII (which keeps every float) into the case's folder.
std::string candidateScene(const SuiteCase& sc, const fs::path& dir) {
  if (!isGeneratorSpec(sc.scene)) {
    std::ifstream in(sc.scene, std::ios::binary);
    char head[16] = {};
    in.read(head, sizeof head);
    if (isComposerName(sc.scene, std::string_view(head, std::size_t(in.gcount())))) return fs::absolute(sc.scene).string();
  }
  const fs::path out = dir / "scene.sc";
  if (!fs::exists(out)) {
    // The sphere resolution and the other load settings of the case's view.
    const SceneLoadSettings settings = renderOptions(sc).loadSettings();
    Scene scene = loadScene(sc.scene, settings.loadOptions());
    std::ofstream(out) << writeComposerAscii(scene);
  }
  return fs::absolute(out).string();
}

// A candidate runs in a scratch folder of its own, so a program its command names by a relative
// path (./my-renderer, student/run.sh) is named from the folder the run started in.
std::string fromHere(const std::string& command) {
  const std::size_t start = command.find_first_not_of(" \t");
  if (start == std::string::npos) return command;
  const std::size_t end = command.find_first_of(" \t", start);
  const std::string first = command.substr(start, end == std::string::npos ? std::string::npos : end - start);
  // A plain word (one shellCommand leaves unquoted) naming a relative path.
  const bool relativePath = first.find('/') != std::string::npos && first[0] != '/' && shellCommand({first}) == first;
  if (!relativePath) return command;
  return command.substr(0, start) + shellCommand({fs::absolute(first).lexically_normal().string()}) +
         (end == std::string::npos ? std::string() : command.substr(end));
}

// Id colours (a triangle's index + 1 as RGB) are near black to a person: the report shows each
// triangle in the colour Random mode gives it instead, the background as it is. Only for
// single-sample pictures, whose every colour names a triangle.
std::vector<std::uint8_t> forPeople(const std::vector<std::uint8_t>& rgb) {
  std::vector<std::uint8_t> out(rgb.size());
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) {
    const std::uint32_t c = std::uint32_t(rgb[i]) << 16 | std::uint32_t(rgb[i + 1]) << 8 | rgb[i + 2];
    const std::optional<std::uint32_t> t = triangleOfColor(ColorMode::Id, c);
    const std::uint32_t shown = t ? triangleColor(ColorMode::Random, *t, 0) : c;
    out[i] = std::uint8_t(shown >> 16), out[i + 1] = std::uint8_t(shown >> 8), out[i + 2] = std::uint8_t(shown);
  }
  return out;
}

Judged runCandidate(const Candidate& cand, const SuiteCase& sc, const ConformanceCase& c, const fs::path& dir,
                    const ConformOptions& o, bool checkDepth, const Sandbox* sandbox) {
  Judged j;
  j.renderer = cand.label, j.candidate = true;
  j.variant = "cand-" + cand.fileName;
  j.picture = j.variant + ".png";
  const fs::path png = dir / j.picture, exr = dir / (j.variant + "-depth.exr"), log = dir / (j.variant + ".log");
  for (const fs::path& p : {png, exr, log}) fs::remove(p);
  // The candidate is given copies of the case's inputs in its own folder, and writes there;
  // `shown` is the same command line with the case folder's files, for a grader to run again.
  const WorkFolder work;
  std::vector<std::string> args, shown;
  auto input = [&](const std::string& file, const std::string& name) {
    fs::copy_file(file, work.path / name, fs::copy_options::overwrite_existing);
    args.push_back((work.path / name).string());
    shown.push_back(fs::absolute(file).string());
  };
  auto both = [&](std::initializer_list<std::string> a) {
    args.insert(args.end(), a), shown.insert(shown.end(), a);
  };
  const std::string scene = candidateScene(sc, dir);
  input(scene, "scene" + fs::path(scene).extension().string());
  if (!sc.camera.empty()) both({"--cam"}), input(sc.camera, "camera.cam");
  // The candidate draws triangle ids, whatever colours the case shows.
  const std::vector<std::string> view = withoutOptions(sc.view, {"--colors"});
  for (std::size_t i = 0; i < view.size(); ++i) {
    if (view[i] == "--keys" && i + 1 < view.size()) both({"--keys"}), input(view[++i], "keys.json");
    else if (view[i].starts_with("--keys=")) both({"--keys"}), input(view[i].substr(7), "keys.json");
    else both({view[i]});
  }
  both({"--colors", "id", "-o"});
  args.push_back((work.path / "out.png").string()), shown.push_back(fs::absolute(png).string());
  if (checkDepth) {
    both({"--depth"});
    args.push_back((work.path / "depth.exr").string()), shown.push_back(fs::absolute(exr).string());
  }
  j.command = printable(cand.command + " " + shellCommand(shown));
  const SpawnResult run =
      runCommand(cand.command, args, o.candidateTimeout, work.path, (work.path / "log").string(), sandbox);
  keepOutput(work.path / "out.png", png);
  keepOutput(work.path / "depth.exr", exr);
  keepOutput(work.path / "log", log);
  j.seconds = run.seconds;
  j.exitStatus = run.end == SpawnResult::End::Exited ? run.exitCode : -1;
  j.signal = run.end == SpawnResult::End::Signalled ? run.signal : 0;
  j.timedOut = run.end == SpawnResult::End::TimedOut;
  // The last line it printed, as text that is safe anywhere (it is the candidate's bytes).
  auto logTail = [&] {
    std::ifstream in(log, std::ios::binary);
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    in.seekg(std::max<std::streamoff>(0, size - 4096));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    const std::size_t nl = text.find_last_of('\n');
    if (nl != std::string::npos) text.erase(0, nl + 1);
    return text.empty() ? std::string() : ": " + printable(text.substr(0, 200));
  };
  if (j.timedOut) {
    j.failure = "stopped after the time limit of " + roundTripDecimal(o.candidateTimeout) + " s";
    return j;
  }
  if (run.end != SpawnResult::End::Exited) {
    j.failure = run.describe() + logTail();
    return j;
  }
  if (run.exitCode != 0) {
    j.failure = "exited with status " + std::to_string(run.exitCode) + logTail();
    return j;
  }
  if (!fs::exists(png)) {
    j.failure = fs::exists(fs::symlink_status(work.path / "out.png")) ? "wrote its image as a link, not a file (-o)"
                                                                       : "wrote no image (-o)";
    return j;
  }
  try {
    j.final.rgb = readRgb8(png.string(), j.final.width, j.final.height);
    if (j.final.width != c.job.width || j.final.height != c.job.height) {
      j.failure = "wrote a " + std::to_string(j.final.width) + "x" + std::to_string(j.final.height) + " image, expected " +
                  std::to_string(c.job.width) + "x" + std::to_string(c.job.height);
      return j;
    }
    if (checkDepth) {
      if (!fs::exists(exr)) {
        j.failure = "wrote no depth image (--depth)";
        return j;
      }
      int w = 0, h = 0;
      j.final.depth = readDepth(exr.string(), w, h);
      if (w != c.job.width || h != c.job.height) {
        j.failure = "wrote a " + std::to_string(w) + "x" + std::to_string(h) + " depth image, expected " +
                    std::to_string(c.job.width) + "x" + std::to_string(c.job.height);
        return j;
      }
    }
  } catch (const std::exception& e) {
    j.failure = "wrote an image that cannot be read: " + printable(e.what());
  }
  return j;
}

}  // namespace

int runReferenceWorker(const std::string& orderFile) {
  nlohmann::json order;
  try {
    std::ifstream in(orderFile, std::ios::binary);
    order = nlohmann::json::parse(in);
    const auto driver = kReferenceDriverNames.parse(order.at("driver").get<std::string>());
    if (!driver || order.at("zbuf-reference-order").get<int>() != 1) throw std::runtime_error("not a reference order");
    ConformOptions o;
    o.outDir = order.at("out").get<std::string>();
    if (order.at("candidates").get<bool>()) o.candidates.push_back({"order", "order", {}});
    std::vector<SuiteCase> cases;
    for (const nlohmann::json& c : order.at("cases")) {
      SuiteCase sc;
      sc.name = c.at("name").get<std::string>();
      sc.file = c.at("file").get<std::string>();
      sc.scene = c.at("scene").get<std::string>();
      sc.camera = c.at("camera").get<std::string>();
      sc.view = c.at("view").get<std::vector<std::string>>();
      sc.drivers = c.at("drivers").get<std::vector<std::string>>();
      sc.depthFormats = c.at("depth_formats").get<std::vector<std::string>>();
      cases.push_back(std::move(sc));
    }
    return renderReferenceCases(*driver, cases, o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "zbuf reference-worker: %s: %s\n", orderFile.c_str(), e.what());
    return 2;
  }
}

ConformResult runConformance(const ConformOptions& options) {
  ConformOptions o = options;
  if (o.outDir.empty()) {
    o.outDir = (fs::temp_directory_path() / ("zbuf-conform-" + std::to_string(::getpid()))).string();
  }
  fs::create_directories(o.outDir);
  ConformResult result;
  const std::vector<Suite> suites = loadSuites(o);
  std::vector<SuiteCase> cases = selectCases(suites, o.filter, o.shardIndex, o.shardCount);
  for (const SuiteCase& c : cases) result.cases.push_back({c.name, c.note, c.weight, c.visibility, c.index});
  if (cases.empty()) {
    // A filter that matches nothing is a mistake; a shard that the filter's cases do not reach
    // (--shard 4/4 of three cases) is a valid shard with nothing to do.
    const std::size_t matching = selectCases(suites, o.filter, 1, 1).size();
    if (matching == 0) result.errors.push_back("no case matches '" + o.filter + "'");
    else result.notes.push_back("shard " + std::to_string(o.shardIndex) + "/" + std::to_string(o.shardCount) +
                                " holds none of the " + std::to_string(matching) + " cases that match: nothing to run");
    return result;
  }
  // A case names its drivers and formats; the options may only narrow them.
  for (SuiteCase& c : cases) {
    std::vector<std::string> drivers, formats;
    for (ReferenceDriver d : o.drivers)
      if (caseUses(c, driverName(d))) drivers.push_back(driverName(d));
    for (DepthFormat f : o.formats)
      if (std::find(c.depthFormats.begin(), c.depthFormats.end(), toString(f)) != c.depthFormats.end())
        formats.emplace_back(toString(f));
    c.drivers = drivers;
    if (!formats.empty()) c.depthFormats = formats;
    else if (o.candidates.empty()) c.depthFormats.clear();
  }
  // One child per driver, both at once (the machine's two cores). Each child is zbuf run
  // again (`zbuf reference-worker ORDER`), never a fork of this threaded process: OSMesa picks
  // its driver once per process, and a forked child hung in OpenEXR's thread pool.
  std::vector<ReferenceDriver> workerDrivers;
  for (ReferenceDriver d : o.drivers)
    if (std::any_of(cases.begin(), cases.end(), [&](const SuiteCase& c) { return caseUses(c, driverName(d)); }))
      workerDrivers.push_back(d);
  std::vector<std::pair<ReferenceDriver, std::future<SpawnResult>>> children;
  auto startReference = [&] {
    std::fflush(nullptr);
    for (ReferenceDriver d : workerDrivers) {
      if (o.workerProgram.empty()) {
        result.errors.push_back(std::string("no program to draw the ") + driverName(d) +
                                " side with (ConformOptions::workerProgram)");
        continue;
      }
      const std::string order = (fs::path(o.outDir) / (std::string("reference-") + driverName(d) + ".json")).string();
      writeReferenceOrder(order, d, cases, o);
      SpawnOptions spawn;
      spawn.argv = {o.workerProgram, "reference-worker", order};
      spawn.outputCap = std::size_t(1) << 20;
      spawn.ownGroup = false;  // a Ctrl+C stops it with the run
      children.emplace_back(d, std::async(std::launch::async, runProcess, spawn));
    }
  };
  // zbuf's own side is drawn while the reference children run. Candidates are sealed from the
  // answer instead: the reference is drawn only after every candidate has run (and whatever
  // they left running has been killed), and each case's folder is emptied of an earlier run's
  // pictures before its candidates start, so there is nothing of the reference to copy.
  const bool sealed = !o.candidates.empty();
  for (Candidate& cand : o.candidates) cand.command = fromHere(cand.command);
  // File names come from the whole roster (the CLI names them before --shard-by candidates
  // slices it, so shards merged into one folder never share one); here only when unnamed.
  if (std::any_of(o.candidates.begin(), o.candidates.end(), [](const Candidate& c) { return c.fileName.empty(); }))
    nameCandidateFiles(o.candidates);
  std::optional<Sandbox> sandbox;
  if (sealed && o.sandbox) {
    SandboxRequest request;
    request.memoryBytes = o.candidateMemoryBytes;
    request.cpuSeconds = o.candidateTimeout;
    // What a candidate could copy an answer from: the run's outputs, the golden images.
    request.hidden = {fs::absolute(o.outDir).lexically_normal().string()};
    if (!o.context.sourceDir.empty() && fs::is_directory(fs::path(o.context.sourceDir) / "golden"))
      request.hidden.push_back(fs::absolute(fs::path(o.context.sourceDir) / "golden").lexically_normal().string());
    sandbox = makeSandbox(request);
    result.notes.insert(result.notes.end(), sandbox->gives.begin(), sandbox->gives.end());
    result.notes.insert(result.notes.end(), sandbox->lacks.begin(), sandbox->lacks.end());
  } else if (sealed) {
    result.notes.push_back("no sandbox (--sandbox not given): candidates run as the grader's user, see what that user "
                           "sees and reach the network; the reference is sealed from them and what they leave "
                           "running is killed");
  }
  if (sealed) {
    becomeSubreaper();
    for (const SuiteCase& sc : cases) fs::remove_all(fs::path(o.outDir) / "cases" / sc.name);
  } else {
    startReference();
  }
  std::vector<Entry> entries;
  std::size_t done = 0;
  const std::size_t total = cases.size() * (1 + workerDrivers.size());
  for (const SuiteCase& sc : cases) {
    if (o.progress) o.progress(done++, total, (o.candidates.empty() ? "zbuf " : "candidates ") + sc.name);
    Entry entry{sc, {}, {}};
    try {
      entry.c = caseForRun(sc, o);
    } catch (const std::exception& e) {
      result.errors.push_back(sc.name + ": " + e.what());
      continue;
    }
    const std::vector<std::uint32_t> colors = renderColors(entry.c.soup, entry.c.colorMode, entry.c.job.shading);
    const fs::path dir = fs::path(o.outDir) / "cases" / sc.name;
    fs::create_directories(dir);
    if (sealed) {
      const bool checkDepth = std::any_of(sc.drivers.begin(), sc.drivers.end(), [&](const std::string& d) {
        return std::isfinite(candidateBar(sc, d).tolerances.depthTolerance);
      });
      for (const Candidate& cand : o.candidates) {
        try {
          entry.judged.push_back(runCandidate(cand, sc, entry.c, dir, o, checkDepth, sandbox ? &*sandbox : nullptr));
        } catch (const std::exception& e) {
          Judged j;
          j.renderer = cand.label, j.candidate = true, j.variant = "cand-" + cand.fileName;
          j.failure = "could not be run: " + printable(e.what());
          entry.judged.push_back(std::move(j));
        }
      }
      entries.push_back(std::move(entry));
      continue;
    }
    for (const std::string& formatName : sc.depthFormats) {
      const DepthFormat f = *parseDepthFormat(formatName);
      Judged j;
      j.variant = formatName, j.format = f, j.picture = "zbuf-" + formatName + ".png";
      RenderJob job = entry.c.job;
      job.depthFormat = f;
      if (entry.c.samples > 1) {
        std::vector<RenderJob> passes = entry.c.passes;
        for (RenderJob& p : passes) p.depthFormat = f;
        SoftwareRenderer renderer;
        renderer.redraw(entry.c.soup, colors, passes, [&](int, const RenderResult& pass) { j.passes.push_back(pass); });
        j.final = renderer.result();
      } else {
        j.final = renderSoftware(entry.c.soup, colors, job);
        if (job.shading == Shading::Smooth)
          j.id = renderSoftware(entry.c.soup, triangleColors(entry.c.soup, ColorMode::Id), flatJob(job));
      }
      const std::string base = (dir / ("zbuf-" + formatName)).string();
      writeRgb8(base + ".png", j.final.width, j.final.height, j.final.rgb);
      writeRgb8(base + "-depth.png", j.final.width, j.final.height, visualizeDepth(j.final.depth));
      entry.judged.push_back(std::move(j));
    }
    entries.push_back(std::move(entry));
  }
  if (sealed) startReference();
  for (auto& [driver, child] : children) {
    if (o.progress) o.progress(done, total, std::string("waiting for ") + driverName(driver));
    const SpawnResult run = child.get();
    // The worker's messages (a case it could not draw) as it wrote them, made printable:
    // they quote case names and files.
    if (!run.errors.empty()) std::fprintf(stderr, "%s", printable(run.errors).c_str());
    if (!run.output.empty()) std::fprintf(stdout, "%s", printable(run.output).c_str());
    if (!run.succeeded()) {
      result.errors.push_back(std::string("the ") + driverName(driver) + " process failed (" + run.describe() + ")");
      continue;
    }
    for (const Entry& entry : entries) {
      if (!caseUses(entry.sc, driverName(driver))) continue;
      if (o.progress) o.progress(done++, total, std::string("compare ") + entry.c.name + " with " + driverName(driver));
      const fs::path dir = fs::path(o.outDir) / "cases" / entry.c.name;
      std::string renderer;
      Counts refCounts;
      double matrixDifference = -1;
      RenderResult ref;
      std::vector<RenderResult> refPasses;
      try {
        ref = loadReference(dir, driver, entry.c.samples, renderer, refCounts, matrixDifference);
        for (int k = 1; k <= entry.c.samples && entry.c.samples > 1 && o.candidates.empty(); ++k)
          refPasses.push_back(loadPictures((dir / driverName(driver)).string() + "-pass-" + std::to_string(k)));
      } catch (const std::exception& e) {
        result.errors.push_back(entry.c.name + ": no " + driverName(driver) + " pictures (" + e.what() + ")");
        continue;
      }
      const CompareGeometry geometry{&entry.c.soup, entry.c.colorMode, entry.c.job};
      const bool idColours = entry.c.colorMode == ColorMode::Id && entry.c.samples == 1;
      std::vector<std::uint8_t> refShown;
      if (idColours) {
        refShown = forPeople(ref.rgb);
        writeRgb8((dir / shownPictureName(std::string(driverName(driver)) + ".png")).string(), ref.width, ref.height, refShown);
      }
      for (const Judged& j : entry.judged) {
        CaseOutcome out;
        out.caseName = entry.c.name;
        out.family = entry.c.family;
        out.driver = driverName(driver);
        out.referenceRenderer = renderer;
        out.renderer = j.renderer, out.variant = j.variant, out.picture = j.picture;
        out.exitStatus = j.exitStatus, out.seconds = j.seconds, out.command = j.command;
        out.folder = "cases/" + entry.c.name;
        out.candidate = j.candidate, out.signal = j.signal, out.timedOut = j.timedOut;
        const bool isCandidate = j.candidate;
        out.depthFormat = isCandidate ? std::string("-") : std::string(toString(j.format));
        // Whatever goes wrong in judging one picture (one that decodes to nonsense, a full
        // disk), this comparison fails with the reason and the run goes on.
        try {
          const Tolerances& bar = isCandidate ? candidateBar(entry.sc, out.driver).tolerances
                                              : entry.sc.bar(out.driver, out.depthFormat).tolerances;
          RenderResult refId;
          if (entry.c.job.shading == Shading::Smooth && !isCandidate && j.failure.empty() && entry.c.samples == 1)
            refId = loadPictures((dir / driverName(driver)).string() + "-id");
          JudgementInput in;
          in.c = &entry.c, in.driver = driver, in.format = j.format, in.candidate = isCandidate, in.bar = bar;
          in.failure = j.failure;
          in.ours = &j.final, in.oursPasses = &j.passes, in.oursId = &j.id;
          in.ref = &ref, in.refPasses = &refPasses, in.refId = &refId;
          in.refCounts = refCounts, in.matrixDifference = matrixDifference;
          out.comparison = judge(in);
          if (j.failure.empty()) {
            out.countsOurs = j.final.counts;
            out.countsReference = refCounts;
            out.matrixDifference = isCandidate ? -1 : matrixDifference;
            writeRgb8((dir / ("mask-" + out.driver + "-" + out.variant + ".png")).string(), ref.width, ref.height,
                      out.comparison.mask);
            std::vector<std::uint8_t> oursShown;
            if (idColours && !j.picture.empty()) {
              oursShown = forPeople(j.final.rgb);
              writeRgb8((dir / shownPictureName(j.picture)).string(), j.final.width, j.final.height, oursShown);
            }
            // Close-ups of the worst pixels (single-pass cases: the pictures compared are these).
            if (entry.c.samples == 1) {
              const std::size_t shown = std::min<std::size_t>(out.comparison.worst.size(), kCloseUps);
              for (std::size_t w = 0; w < shown; ++w) {
                const PixelReport& p = out.comparison.worst[w];
                std::vector<Outline> outlines;
                if (p.triangleA) outlines.push_back({triangleOutline(geometry, *p.triangleA), {1.0f, 1.0f, 1.0f}});
                if (p.triangleB) outlines.push_back({triangleOutline(geometry, *p.triangleB), {0.0f, 1.0f, 1.0f}});
                writeNeighbourhood((dir / closeUpName(out.driver, out.variant, w)).string(), ref.width, ref.height,
                                   idColours ? oursShown : j.final.rgb, idColours ? refShown : ref.rgb,
                                   out.comparison.mask, p.x, p.y, outlines);
              }
            }
            out.comparison.mask.clear();  // on disk now; a run keeps hundreds of comparisons
            out.comparison.classes.clear();
          }
        } catch (const std::exception& e) {
          out.comparison = Comparison{};
          out.comparison.passed = false;
          out.comparison.verdict = "could not be judged: " + printable(e.what());
        }
        result.outcomes.push_back(std::move(out));
      }
    }
  }
  if (o.progress) o.progress(total, total, "done");
  return result;
}

}  // namespace zbuf
