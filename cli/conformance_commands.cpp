// `zbuf reference`, `zbuf compare` and `zbuf conform`. See conformance_commands.h.
#include "cli/conformance_commands.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <tuple>

#include <unistd.h>

#include "renderer/io/data_dir.h"
#include "renderer/io/subprocess.h"
#include "cli/json_result.h"
#include "cli/command_options.h"
#include "renderer/session/render_options_cli11.h"
#include "harness/compare.h"
#include "harness/golden.h"
#include "renderer/render/software_renderer.h"
#ifdef ZBUF_HAVE_REFERENCE
#include "harness/baseline.h"
#include "harness/conformance_report.h"
#include "harness/conformance_run.h"
#include "harness/grading.h"
#include "harness/history.h"
#include "harness/roster.h"
#include "harness/run_manifest.h"
#include "harness/shard_merge.h"
#include "reference/osmesa_reference.h"
#include "renderer/io/build_info.h"
#endif
#include "renderer/framebuffer/depth_visualization.h"
#include "renderer/io/image_io.h"
#include "renderer/scene/printable.h"
#include "renderer/io/stopwatch.h"

namespace fs = std::filesystem;

namespace zbuf::cli {
namespace {

#ifdef ZBUF_HAVE_REFERENCE
ReferenceDriver parseDriver(const std::string& name) {
  if (const auto d = kReferenceDriverNames.parse(name)) return *d;
  throw UsageError(kReferenceDriverNames.expected("--driver", name));
}

struct ReferenceOptions {
  RenderOptions view;
  std::string driver = "llvmpipe", output, depthPath, depthVisPath, jsonPath;
  int repeat = 1;
};

int reference(const ReferenceOptions& o) {
  const ReferenceDriver driver = parseDriver(o.driver);
  RenderRequest p = prepare(o.view);
  p.job.depthFormat = DepthFormat::Z24;  // OSMesa's depth buffer is 24-bit
  if (o.repeat < 1) throw UsageError("--repeat: expected a count of at least 1");
  for (RenderJob& pass : p.passes) pass.depthFormat = DepthFormat::Z24;
  // Timed like the software renderer's redraw: submission, glFinish and read-back included.
  std::vector<double> ms;
  RenderResult r;
  for (int i = 0; i < o.repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    r = renderReference(p.soup(), p.colors(), p.passes, driver);
    ms.push_back(millisecondsSince(t0));
  }
  if (!o.output.empty()) writeRgb8(o.output, r.width, r.height, r.rgb);
  if (!o.depthPath.empty()) writeDepth(o.depthPath, r.width, r.height, r.depth);
  if (!o.depthVisPath.empty()) writeRgb8(o.depthVisPath, r.width, r.height, visualizeDepth(r.depth));
  if (!o.jsonPath.empty()) {
    nlohmann::json doc = renderJson(p, o.view.scene, r.counts, r.renderer, ms, r.passCounts);
    // What OpenGL does not report is left out rather than guessed.
    doc["counts"] = {{"input", r.counts.input}, {"degenerate_3d", r.counts.degenerate3d},
                     {"outside", r.counts.outside}, {"fragments_written", r.counts.fragmentsWritten}};
    doc["driver"] = o.driver;
    writeJson(o.jsonPath, doc);
  }
  std::printf("%s: %llu triangles, %llu outside (discarded on the CPU), %llu fragments written\n", r.renderer.c_str(),
              (unsigned long long)r.counts.input, (unsigned long long)r.counts.outside,
              (unsigned long long)r.counts.fragmentsWritten);
  std::printf("redraw: %.3f ms median, %.3f ms min over %d redraw%s (%dx%d, %d sample%s; glFinish and read-back "
              "included)\n", median(ms), *std::min_element(ms.begin(), ms.end()), o.repeat, o.repeat == 1 ? "" : "s",
              p.job.width, p.job.height, p.samples, p.samples == 1 ? "" : "s");
  return 0;
}

#endif  // ZBUF_HAVE_REFERENCE

struct CompareOptions {
  std::string a, b, depthA, depthB, mask, jsonPath;
  Tolerances tol;
};

RenderResult loadRender(const std::string& colour, const std::string& depth) {
  RenderResult r;
  r.rgb = readRgb8(colour, r.width, r.height);
  if (!depth.empty()) {
    int w = 0, h = 0;
    r.depth = readDepth(depth, w, h);
    if (w != r.width || h != r.height)
      throw std::runtime_error(depth + ": " + std::to_string(w) + "x" + std::to_string(h) + ", but " + colour +
                               " is " + std::to_string(r.width) + "x" + std::to_string(r.height));
  }
  return r;
}

int compareImages(const CompareOptions& o) {
  const RenderResult a = loadRender(o.a, o.depthA), b = loadRender(o.b, o.depthB);
  const Comparison c = compare(a, b, o.tol);
  std::printf("%llu pixels: %llu match, %llu edge (boundary moved by at most a pixel), %llu missing, %llu extra, "
              "%llu wrong, %llu depth; %llu fail the threshold; max depth error %.3g, PSNR %.2f dB\n",
              (unsigned long long)c.pixels, (unsigned long long)c.matching, (unsigned long long)c.edge,
              (unsigned long long)c.missing, (unsigned long long)c.extra, (unsigned long long)c.wrong,
              (unsigned long long)c.depth, (unsigned long long)c.failingPixels, c.maxDepthError, c.psnr);
  if (!o.mask.empty() && !c.mask.empty()) writeRgb8(o.mask, a.width, a.height, c.mask);
  std::printf("%s\n", c.passed ? "PASS" : ("FAIL: " + c.verdict).c_str());
  return c.passed ? 0 : 1;
}

struct GoldenOptions {
  std::string dir, dataDir;  // empty: dataDirectory() and its golden/
  bool update = false, approve = false, reference = false;
};

RenderResult renderOurs(const ConformanceCase& c) {
  return renderSoftware(c.soup, renderColors(c.soup, c.colorMode, c.job.shading), c.job);
}

int golden(GoldenOptions o) {
  if (o.dataDir.empty()) o.dataDir = dataDirectory();
  if (o.dir.empty()) o.dir = (fs::path(o.dataDir) / "golden").string();
  const CaseContext ctx{o.dataDir};
  if (o.approve) {
    const std::vector<std::string> names = approveGoldenCandidates(o.dir);
    for (const std::string& n : names) std::printf("approved %s\n", n.c_str());
    std::printf("%zu golden image%s approved\n", names.size(), names.size() == 1 ? "" : "s");
    return 0;
  }
#ifdef ZBUF_HAVE_REFERENCE
  const CaseRenderer llvmpipe = [](const ConformanceCase& c) {
    return renderReference(c.soup, renderColors(c.soup, c.colorMode, c.job.shading), c.job, ReferenceDriver::Llvmpipe);
  };
  if (o.update) {
    std::string renderer;
    const CaseRenderer recording = [&](const ConformanceCase& c) {
      RenderResult r = llvmpipe(c);
      renderer = r.renderer;
      return r;
    };
    const std::vector<std::string> names = writeGoldenCandidates(o.dir, ctx, recording, renderer, "llvmpipe");
    for (const std::string& n : names) std::printf("candidate %s\n", n.c_str());
    std::printf("%zu candidate%s written as *.unapproved.*; approve with scripts/update-goldens --approve\n",
                names.size(), names.size() == 1 ? "" : "s");
    return 0;
  }
#else
  if (o.update || o.reference) throw UsageError("this zbuf was built without OSMesa: no reference to render goldens with");
#endif
  bool ok = true;
  auto report = [&](const char* who, const std::vector<GoldenCheck>& checks) {
    for (const GoldenCheck& g : checks) {
      std::printf("%-9s %-32s %s\n", who, g.name.c_str(), g.comparison.passed ? "PASS" : ("FAIL: " + g.comparison.verdict).c_str());
      ok = ok && g.comparison.passed;
    }
  };
  report("zbuf", checkGoldens(o.dir, ctx, renderOurs));
#ifdef ZBUF_HAVE_REFERENCE
  if (o.reference) report("llvmpipe", checkGoldens(o.dir, ctx, llvmpipe));
#endif
  return ok ? 0 : 1;
}

#ifdef ZBUF_HAVE_REFERENCE
struct ConformOptionsCli {
  std::string filter = "*", out = "out/conform", junit, shard = "1/1", shardBy = "cases", dataDir;  // empty: dataDirectory()
  std::string roster, gradescope, scores, baseline, history;
  std::vector<std::string> drivers;  // empty: llvmpipe and softpipe, or llvmpipe for candidates
  std::vector<std::string> merge, suites, candidates, labels;
  double timeout = 300, memoryLimitMb = 4096;
  bool list = false, sandbox = false, force = false, strict = false;
};

// --candidate CMD with --label NAME in the same order; a label defaults to the command's
// first word, numbered when two are alike.
// The roster's candidates (--candidates) come after them, with their own labels.
std::vector<Candidate> candidatesOf(const ConformOptionsCli& o) {
  if (o.labels.size() > o.candidates.size())
    throw UsageError("--label: " + std::to_string(o.labels.size()) + " labels for " +
                     std::to_string(o.candidates.size()) + " candidates");
  std::vector<Candidate> out;
  std::vector<Candidate> roster;
  if (!o.roster.empty()) roster = readRoster(o.roster);
  for (std::size_t i = 0; i < o.candidates.size(); ++i) {
    const std::string& cmd = o.candidates[i];
    if (cmd.find_first_not_of(" \t") == std::string::npos) throw UsageError("--candidate: expected a command, found ''");
    std::string label = i < o.labels.size() ? o.labels[i] : "";
    if (label.empty()) {
      std::string first = cmd.substr(cmd.find_first_not_of(" \t"));
      first = first.substr(0, first.find_first_of(" \t"));
      label = fs::path(first).filename().string();
      if (cmd.find(" render") != std::string::npos && label == "zbuf") label = "zbuf-render";
    }
    std::string unique = label;
    for (int k = 2; std::any_of(out.begin(), out.end(), [&](const Candidate& c) { return c.label == unique; }); ++k)
      unique = label + "#" + std::to_string(k);
    out.push_back({unique, cmd, {}});
  }
  for (const Candidate& c : roster) {
    if (std::any_of(out.begin(), out.end(), [&](const Candidate& d) { return d.label == c.label; }))
      throw UsageError("--candidates " + printable(o.roster) + ": the label '" + printable(c.label) +
                       "' is a --candidate's too");
    out.push_back(c);
  }
  return out;
}

// --gradescope and --scores: what a course takes the candidates' scores in.
bool writeScores(const ConformOptionsCli& o, const ConformResult& result) {
  if (o.gradescope.empty() && o.scores.empty()) return true;
  const std::vector<CandidateScore> scores = scoreCandidates(result);
  if (scores.empty()) {
    std::fprintf(stderr, "zbuf: %s: the run judged no candidate, so there is nothing to score\n",
                 o.gradescope.empty() ? "--scores" : "--gradescope");
    return false;
  }
  bool ok = true;
  auto save = [&](const std::string& path, const std::string& text) {
    try {
      if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path());
      std::ofstream out(path, std::ios::binary);
      out << text;
      if (!out) throw std::runtime_error(path + ": cannot be written");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "zbuf: %s\n", printable(e.what()).c_str());
      ok = false;
    }
  };
  if (!o.gradescope.empty()) {
    std::vector<std::string> labels;
    for (const CandidateScore& c : scores) labels.push_back(c.label);
    const std::vector<std::string> paths = gradescopePaths(o.gradescope, labels);
    for (std::size_t i = 0; i < scores.size(); ++i) save(paths[i], gradescopeJson(scores[i]));
  }
  if (!o.scores.empty()) save(o.scores, scoresCsv(scores));
  return ok;
}

// A refusal of --out or --merge: each problem on a line of its own, exit 2.
int refuse(const ManifestError& e) {
  const std::string text = e.what();
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::fprintf(stderr, "zbuf: %s\n", printable(text.substr(start, end - start)).c_str());
    start = end + 1;
  }
  return 2;
}

// What this run is asked, for its manifest (harness/run_manifest.h): the suites by content,
// the filter, the shard, the drivers and the whole roster (before --shard-by candidates).
RunManifest requestManifest(const ConformOptions& opts, const std::string& shardBy) {
  RunManifest m;
  const std::vector<Suite> suites = loadSuites(opts);
  for (const Suite& s : suites) m.suites.push_back(fingerprintSuite(s));
  m.filter = opts.filter;
  m.matching = selectCases(suites, opts.filter, 1, 1).size();
  m.shardIndex = opts.shardIndex, m.shardCount = opts.shardCount, m.shardBy = shardBy;
  for (ReferenceDriver d : opts.drivers) m.drivers.emplace_back(driverName(d));
  nlohmann::json roster = nlohmann::json::array();
  for (const Candidate& c : opts.candidates) {
    m.candidates.push_back(c.label);
    roster.push_back({c.label, c.command});
  }
  m.candidatesHash = fingerprintBytes(roster.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  m.version = buildVersion(), m.commit = buildCommit();
  m.host = hostName(), m.started = utcNow(), m.pid = ::getpid();
  return m;
}

int conform(ConformOptionsCli o) {
  if (o.dataDir.empty()) o.dataDir = dataDirectory();
  if (o.list) {
    ConformOptions lo;
    lo.suites = o.suites;
    lo.context.sourceDir = o.dataDir;
    // --shard lists the cases that shard runs (all of them when it slices candidates).
    const auto [k, n] = o.shardBy == "candidates" ? std::pair{1, 1} : parseShard(o.shard);
    for (const SuiteCase& c : selectCases(loadSuites(lo), o.filter, k, n))
      std::printf("%-40s %s\n", printable(c.name).c_str(), printable(c.note).c_str());
    return 0;
  }
  // The baseline is read before anything runs: a wrong path costs no run.
  if (o.strict && o.baseline.empty()) throw UsageError("--strict: it says what --baseline exits on: give --baseline");
  ConformResult baseline;
  std::string baselineText;
  if (!o.baseline.empty()) {
    try {
      baseline = readBaseline(o.baseline, baselineText);
    } catch (const std::exception& e) {
      throw UsageError(std::string("--baseline: ") + e.what());
    }
  }
  ConformResult result;
  RunManifest manifest;
  OutFolderLock lock;
  std::string replaced;  // a note when --out held an earlier run's results
  if (!o.merge.empty()) {
    MergedShards shards;
    try {
      shards = readShards(o.merge, o.out);
      manifest = shards.manifest;
      replaced = claimOutFolder(o.out, manifest, o.force, lock);
    } catch (const ManifestError& e) {
      return refuse(e);
    }
    // The pictures are copied, so the merged report opens after the shards' folders are gone.
    copyShardPictures(shards, o.out);
    result = std::move(shards.result);
  } else {
    ConformOptions opts;
    opts.filter = o.filter;
    opts.outDir = o.out;
    opts.context.sourceDir = o.dataDir;
    opts.suites = o.suites;
    opts.candidates = candidatesOf(o);
    if (!(o.timeout > 0)) throw UsageError("--timeout: expected a positive number of seconds");
    if ((!o.gradescope.empty() || !o.scores.empty()) && opts.candidates.empty())
      throw UsageError(std::string(o.gradescope.empty() ? "--scores" : "--gradescope") +
                       ": scores are a candidate's: give --candidate or --candidates");
    opts.candidateTimeout = o.timeout;
    if (!(o.memoryLimitMb >= 16)) throw UsageError("--memory-limit: expected at least 16 (MiB)");
    if (o.sandbox && opts.candidates.empty()) throw UsageError("--sandbox: it sandboxes candidates: give --candidate or --candidates");
    opts.sandbox = o.sandbox;
    opts.candidateMemoryBytes = std::uint64_t(o.memoryLimitMb) << 20;
    opts.workerProgram = currentExecutable();
    opts.drivers.clear();
    if (o.drivers.empty()) opts.drivers.push_back(ReferenceDriver::Llvmpipe);
    if (o.drivers.empty() && opts.candidates.empty()) opts.drivers.push_back(ReferenceDriver::Softpipe);
    for (const std::string& d : o.drivers) opts.drivers.push_back(parseDriver(d));
    std::tie(opts.shardIndex, opts.shardCount) = parseShard(o.shard);
    if (o.shardBy != "cases" && o.shardBy != "candidates")
      throw UsageError("--shard-by: expected cases or candidates, found '" + printable(o.shardBy) + "'");
    // Named from the whole roster, so that shards by candidate merged into one folder never
    // share a file name.
    nameCandidateFiles(opts.candidates);
    manifest = requestManifest(opts, o.shardBy);
    if (o.shardBy == "candidates") {
      if (opts.candidates.empty()) throw UsageError("--shard-by candidates: give --candidate or --candidates");
      opts.candidates = shardCandidates(opts.candidates, opts.shardIndex, opts.shardCount);
      for (const Candidate& c : opts.candidates) manifest.shardCandidates.push_back(c.label);
      opts.shardIndex = opts.shardCount = 1;
    }
    if (!o.gradescope.empty()) {  // a path that cannot name every candidate's file is found now, not after the run
      std::vector<std::string> labels;
      for (const Candidate& c : opts.candidates) labels.push_back(c.label);
      try {
        (void)gradescopePaths(o.gradescope, labels);
      } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
      }
    }
    try {
      replaced = claimOutFolder(o.out, manifest, o.force, lock);
    } catch (const ManifestError& e) {
      return refuse(e);
    }
    const bool tty = ::isatty(STDERR_FILENO);
    opts.progress = [tty](std::size_t done, std::size_t total, const std::string& text) {
      const std::string what = printable(text);  // case names are a suite's bytes
      if (tty) {
        const int width = 30, filled = total ? int(width * done / total) : width;
        std::fprintf(stderr, "\r[%s%s] %3zu/%zu %-50.50s", std::string(filled, '#').c_str(),
                     std::string(width - filled, '.').c_str(), done, total, what.c_str());
        if (done == total) std::fprintf(stderr, "\n");
      } else if (done < total) {
        std::fprintf(stderr, "[%zu/%zu] %s\n", done + 1, total, what.c_str());
      }
    };
    if (o.shardBy == "candidates" && opts.candidates.empty()) {
      // A valid shard with nothing to do: its (empty) results are written, so a merge finds them.
      result.notes.push_back("shard " + o.shard + " holds none of the " + std::to_string(candidatesOf(o).size()) +
                             " candidates: nothing to run");
    } else {
      result = runConformance(opts);
    }
  }
  // Each output is written even when another cannot be (a full disk, a folder not writable).
  bool written = true;
  auto write = [&](const std::function<void()>& step) {
    try {
      step();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "zbuf: %s\n", printable(e.what()).c_str());
      written = false;
    }
  };
  if (!replaced.empty()) result.notes.push_back(replaced);
  std::optional<BaselineDiff> diff;
  if (!o.baseline.empty()) {
    // A case the baseline has and this run did not ask for (another filter, another shard)
    // is not gone.
    std::set<std::string> ran;
    for (const CaseInfo& c : result.cases) ran.insert(c.name);
    const bool whole = manifest.kind == "merge" || manifest.shardCount == 1 || manifest.shardBy == "candidates";
    const std::string filter = manifest.filter;
    diff = compareRuns(baseline, result, [&](const std::string& name) {
      return whole ? globMatch(filter, name) : ran.count(name) > 0;
    });
    diff->source = o.baseline;
    diff->description = baselineText;
  }
  bool resultsWritten = false;
  write([&] {
    writeResultsJson(result, o.out);
    resultsWritten = true;
  });
  write([&] { writeHtmlReport(result, o.out, diff ? &*diff : nullptr); });
  if (!o.junit.empty()) write([&] { writeJunit(result, o.junit); });
  write([&] {
    if (!writeScores(o, result)) throw std::runtime_error("the scores were not all written");
  });
  // Finished only with its results on disk: a merge refuses a shard that is not.
  if (resultsWritten) write([&] { finishManifest(manifest, o.out); });
  if (!o.history.empty()) write([&] { recordConformance(o.history, stampNow(), manifest, result); });
  if (diff) std::printf("%s", baselineSummary(*diff).c_str());
  std::printf("%s", summaryTable(result).c_str());
  if (!written) return 1;
  std::printf("report: %s\n", printable((fs::path(o.out) / "index.html").string()).c_str());
  // With a baseline, what fails the job is what got worse (or, with --strict, any failure).
  if (diff) return diff->count(Change::Regressed) > 0 || (o.strict && !result.passed()) ? 1 : 0;
  return result.passed() ? 0 : 1;
}

struct HistoryOptions {
  std::string file, html;
};

int history(const HistoryOptions& o) {
  const HistoryTrend trend = readTrend(o.file);
  std::printf("%s", trendSummary(trend).c_str());
  if (!o.html.empty()) {
    writeTrendPage(trend, o.html);
    std::printf("trend page: %s\n", printable((fs::path(o.html) / "index.html").string()).c_str());
  }
  return 0;
}

#endif  // ZBUF_HAVE_REFERENCE

}  // namespace

#ifdef ZBUF_HAVE_REFERENCE
void addHistoryCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<HistoryOptions>();
  CLI::App* cmd = app.add_subcommand("history", "Show what a history file (conform --history, bench --history) "
                                                "holds: the runs, the changes beyond the noise, and a trend page");
  cmd->add_option("FILE", o->file, "The SQLite file")->required();
  cmd->add_option("--html", o->html, "Write the trend page (DIR/index.html): conformance per family and each "
                                     "workload's time over commits");
  cmd->callback([o, &exitCode] { exitCode = history(*o); });
}

void addReferenceCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<ReferenceOptions>();
  CLI::App* cmd = app.add_subcommand("reference", "Render a scene with OpenGL (OSMesa) exactly as the contract says");
  addRenderOptions(*cmd, o->view);
  cmd->add_option("--driver", o->driver, "llvmpipe (the strict oracle) or softpipe")->capture_default_str();
  cmd->add_option("-o,--output", o->output, "Colour image to write");
  cmd->add_option("--depth", o->depthPath, "Depth image to write (float window z from the 24-bit buffer)");
  cmd->add_option("--depth-vis", o->depthVisPath, "Depth visualization to write");
  cmd->add_option("--json", o->jsonPath, "Result to write as JSON");
  cmd->add_option("--repeat", o->repeat, "Render N times and report the median and minimum time")->capture_default_str();
  cmd->callback([o, &exitCode] { exitCode = reference(*o); });
}

#endif  // ZBUF_HAVE_REFERENCE

void addCompareCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand("compare", "Compare two renders pixel by pixel: exit 0 pass, 1 fail, 2 error");
  cmd->add_option("A", o->a, "First colour image (the renderer under test)")->required();
  cmd->add_option("B", o->b, "Second colour image (the reference)")->required();
  cmd->add_option("--depth-a", o->depthA, "Depth image of A (float window z)");
  cmd->add_option("--depth-b", o->depthB, "Depth image of B");
  cmd->add_option("--fail", o->tol.failThreshold, "A channel difference above this makes a pixel fail (0..255)")->capture_default_str();
  cmd->add_option("--failpercent", o->tol.failPercent, "Fail when more than this % of pixels fail")->capture_default_str();
  cmd->add_option("--hardfail", o->tol.hardFail, "Fail when any channel differs by more than this");
  cmd->add_option("--allowfailures", o->tol.allowedFailures, "Fail when more than this many pixels fail")->capture_default_str();
  cmd->add_option("--depth-tolerance", o->tol.depthTolerance, "Largest window-z difference that still matches")->capture_default_str();
  cmd->add_option("--mask", o->mask, "Error mask to write (a colour per pixel class)");
  cmd->callback([o, &exitCode] { exitCode = compareImages(*o); });
}

void addGoldenCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<GoldenOptions>();
  CLI::App* cmd = app.add_subcommand("golden", "Check the renderer (and --reference, llvmpipe) against the golden "
                                               "images, or write candidates (--update) and approve them (--approve)");
  cmd->add_option("--dir", o->dir, "The golden folder with manifest.json (default: golden/ in the data folder)");
  cmd->add_option("--data-dir", o->dataDir,
                  "Where examples/ is (default: $ZBUF_DATA_DIR, PREFIX/share/zbuf when installed, else the source tree)");
  cmd->add_flag("--reference", o->reference, "Also check that llvmpipe still draws the goldens (a changed Mesa)");
  cmd->add_flag("--update", o->update, "Render candidates with llvmpipe; write NAME.unapproved.* where they differ");
  cmd->add_flag("--approve", o->approve, "Move the *.unapproved.* candidates in place");
  cmd->callback([o, &exitCode] { exitCode = golden(*o); });
}

#ifdef ZBUF_HAVE_REFERENCE
void addConformCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<ConformOptionsCli>();
  CLI::App* cmd = app.add_subcommand("conform", "Run the conformance cases against OpenGL; write a report");
  cmd->add_option("--suite", o->suites, "A suite: a folder of case files or a suite.json (repeat the option; default: "
                                         "the bundled suite, suites/bundled in the data folder)");
  cmd->add_option("--filter", o->filter, "Glob over case names, e.g. 'fill/*'")->capture_default_str();
  cmd->add_option("--driver", o->drivers, "llvmpipe and/or softpipe (repeat the option; default both, or llvmpipe "
                                          "alone with --candidate)");
  cmd->add_option("--candidate", o->candidates,
                  "Judge this command instead of zbuf: it is run (by /bin/sh) with each case's zbuf render arguments, "
                  "--colors id, -o OUT.png and --depth OUT.exr appended (repeat for several)");
  cmd->add_option("--label", o->labels, "A name for each --candidate, in the same order");
  cmd->add_option("--candidates", o->roster,
                  "A roster of candidates: a file with one a line, LABEL COMMAND ('#' starts a comment)");
  cmd->add_option("--gradescope", o->gradescope,
                  "Write Gradescope's autograder results.json: this file for one candidate; with several, a path "
                  "with {label} in it, e.g. gradescope/{label}.json");
  cmd->add_option("--scores", o->scores, "Write the scores as CSV: a row per candidate, a column per case");
  cmd->add_option("--timeout", o->timeout, "Seconds a candidate may take for one case before it is stopped")
      ->capture_default_str();
  cmd->add_flag("--sandbox", o->sandbox,
                "Run each candidate in bubblewrap (read-only system, private /tmp, no network, the run's outputs "
                "hidden) with memory and processor limits; the run says what this machine cannot give");
  cmd->add_option("--memory-limit", o->memoryLimitMb, "With --sandbox: MiB of address space per candidate process")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Folder for the pictures, results.json and index.html")->capture_default_str();
  cmd->add_option("--junit", o->junit, "JUnit XML file to write");
  cmd->add_option("--shard", o->shard, "Run the K-th of N slices of the cases (or of the candidates), K/N")
      ->capture_default_str();
  cmd->add_option("--shard-by", o->shardBy, "What --shard slices: cases, or candidates (each shard runs every case)")
      ->capture_default_str();
  cmd->add_option("--merge", o->merge,
                  "Join the shards' --out folders into one report instead of running (refused unless they are "
                  "every shard of one run, each finished)");
  cmd->add_option("--baseline", o->baseline,
                  "Compare with an earlier run (its --out folder, or its results.json): each case still passing, "
                  "still failing, regressed, fixed, new or gone; exit 1 only on regressions");
  cmd->add_option("--history", o->history,
                  "Append the run (commit, machine, each case's verdict and class counts) to this SQLite file "
                  "(zbuf history FILE draws the trend)");
  cmd->add_flag("--strict", o->strict, "With --baseline, exit 1 on any failure too, not only on regressions");
  cmd->add_flag("--force", o->force,
                "Replace the results in --out even when they are another run's (another shard, suite, filter, "
                "roster or a merge)");
  cmd->add_option("--data-dir", o->dataDir,
                  "Where examples/ is (default: $ZBUF_DATA_DIR, PREFIX/share/zbuf when installed, else the source tree)");
  cmd->add_flag("--list", o->list, "List the cases (of --suite, matching --filter, in --shard) and exit");
  cmd->callback([o, &exitCode] { exitCode = conform(*o); });

  // The reference side of a run, one process per driver, started by conform itself (not in
  // the help: harness/conformance_run.h's runReferenceWorker).
  auto order = std::make_shared<std::string>();
  CLI::App* worker = app.add_subcommand("reference-worker", "Draw a conformance run's reference pictures");
  worker->group("");
  worker->add_option("ORDER", *order, "The run's order for this driver (JSON)")->required();
  worker->callback([order, &exitCode] { exitCode = runReferenceWorker(*order); });
}

#endif  // ZBUF_HAVE_REFERENCE

}  // namespace zbuf::cli
