// The conformance run. See conformance_run.h.
#include "harness/conformance_run.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "renderer/framebuffer/depth_visualization.h"
#include "harness/neighbourhood.h"
#include "renderer/io/image_io.h"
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
  const Image img = readImage(path);
  std::vector<std::uint32_t> z(img.pixels.size());
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = std::uint32_t(img.pixels[i]);
  return z;
}

nlohmann::json countsToJson(const Counts& c) {
  return {{"input", c.input}, {"degenerate_3d", c.degenerate3d}, {"outside", c.outside},
          {"fragments_written", c.fragmentsWritten}};
}

// Runs in the child: every selected case through one driver, pictures into outDir.
int renderReferenceCases(ReferenceDriver driver, const std::vector<std::string>& names, const ConformOptions& o) {
  for (const std::string& name : names) {
    const fs::path dir = fs::path(o.outDir) / "cases" / name;
    try {
      const ConformanceCase c = makeCase(name, o.context);
      const std::vector<std::uint32_t> colors = triangleColors(c.soup, c.colorMode);
      ReferenceBackend& gl = osmesaBackend(driver);
      fs::create_directories(dir);
      const std::string base = (dir / driverName(driver)).string();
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
      std::fprintf(stderr, "zbuf conform: %s with %s: %s\n", name.c_str(), driverName(driver), e.what());
      return 1;
    }
  }
  return 0;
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
    const Image d = readImage(base + "-depth.exr");
    r.depth.assign(d.pixels.begin(), d.pixels.end());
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

// Mesa's matrix stack is float32 and glFrustum subtracts far - near in float, so its
// matrix carries a relative error of about 6e-8 (f + n) / (f - n): 2.3e-5 for d2 = 0.01 at
// d1 = 5 (measured, depth/tiny-d2). The contract's 1e-6 is scaled by that condition number.
double matrixTolerance(const ConformanceCase& c) {
  if (!c.view) return 1e-6;
  const double n = c.view->d1 - c.view->d2 / 2, f = c.view->d1 + c.view->d2 / 2;
  return 1e-6 * std::max(1.0, (f + n) / (f - n));
}

// Class counts summed over the sample passes; the worst pixels of the passes, real errors
// first; passed only if every pass passed.
Comparison aggregate(const std::vector<Comparison>& passes) {
  Comparison sum = passes.front();
  sum.worst.clear();
  sum.pixels = sum.covered = sum.matching = sum.edge = sum.tie = sum.missing = sum.extra = sum.wrong = sum.depth = 0;
  sum.failingPixels = 0;
  double meanSum = 0;
  for (std::size_t k = 0; k < passes.size(); ++k) {
    const Comparison& c = passes[k];
    sum.pixels += c.pixels, sum.covered += c.covered, sum.matching += c.matching, sum.edge += c.edge;
    sum.tie += c.tie, sum.missing += c.missing, sum.extra += c.extra, sum.wrong += c.wrong, sum.depth += c.depth;
    sum.failingPixels += c.failingPixels;
    sum.maxDepthError = std::max(sum.maxDepthError, c.maxDepthError);
    sum.maxChannelDifference = std::max(sum.maxChannelDifference, c.maxChannelDifference);
    sum.psnr = std::min(sum.psnr, c.psnr);
    meanSum += c.meanDepthError;
    for (const PixelReport& p : c.worst)
      if (sum.worst.size() < 20 && (isRealError(p.kind) || k == 0)) sum.worst.push_back(p);
    if (!c.passed && sum.passed) {
      sum.passed = false;
      sum.verdict = "pass " + std::to_string(k + 1) + ": " + c.verdict;
    }
  }
  sum.meanDepthError = meanSum / double(passes.size());
  if (sum.passed)
    sum.verdict = "pass: " + std::to_string(sum.realErrors()) + " real errors, " + std::to_string(sum.edge) +
                  " edge, " + std::to_string(sum.tie) + " tie over " + std::to_string(passes.size()) + " passes";
  return sum;
}

}  // namespace

std::string closeUpName(const std::string& driver, const std::string& depthFormat, std::size_t k) {
  return "closeup-" + driver + "-" + depthFormat + "-" + std::to_string(k + 1) + ".png";
}

Bar barFor(ReferenceDriver driver, DepthFormat format) {
  Bar b;
  Tolerances& t = b.tolerances;
  if (driver == ReferenceDriver::Llvmpipe && format == DepthFormat::Z24) {
    t.maxEdge = 0, t.maxTie = 0, t.depthTolerance = 0;
    b.rationale = "llvmpipe, z24: the same snapping, fill rule, depth plane and z24 rounding, so every pixel is equal";
  } else if (driver == ReferenceDriver::Llvmpipe) {
    t.maxEdge = 0, t.depthTolerance = 1.0 / kZ24Max;
    b.rationale = "llvmpipe, ours in f32: coverage equal; depth within one z24 step; only triangles whose "
                  "depths round to the same z24 may swap (ties)";
  } else {
    // softpipe builds its depth plane its own way: on slivers and nearly edge-on triangles
    // its depths differ from llvmpipe's by up to 1.5e-4 (measured, degenerate/edge-on).
    t.depthTolerance = 2.5e-4;
    t.edgeSubpixels = 2;
    b.rationale = "softpipe: float scan conversion owning right and top edges, its own depth plane and truncated "
                  "z24, so edge and tie pixels differ and are counted; depth within 2.5e-4; no missing, extra or "
                  "wrong triangle allowed";
  }
  return b;
}

bool ConformResult::passed() const {
  if (!errors.empty() || outcomes.empty()) return false;
  for (const CaseOutcome& o : outcomes)
    if (!o.comparison.passed) return false;
  return true;
}

std::vector<std::string> selectCases(const std::string& filter, int shardIndex, int shardCount) {
  std::vector<std::string> names;
  std::size_t k = 0;
  for (const CaseInfo& info : conformanceCases()) {
    if (!globMatch(filter, info.name)) continue;
    if (int(k++ % std::size_t(shardCount)) == shardIndex - 1) names.push_back(info.name);
  }
  return names;
}

ConformResult runConformance(const ConformOptions& options) {
  ConformOptions o = options;
  if (o.outDir.empty()) {
    o.outDir = (fs::temp_directory_path() / ("zbuf-conform-" + std::to_string(::getpid()))).string();
  }
  fs::create_directories(o.outDir);
  const std::vector<std::string> names = selectCases(o.filter, o.shardIndex, o.shardCount);
  ConformResult result;
  if (names.empty()) {
    result.errors.push_back("no case matches '" + o.filter + "'");
    return result;
  }
  // One child per driver, both at once (the machine's two cores); this process renders
  // the software side meanwhile.
  std::vector<std::pair<ReferenceDriver, pid_t>> children;
  std::fflush(nullptr);
  for (ReferenceDriver d : o.drivers) {
    const pid_t pid = ::fork();
    if (pid == 0) ::_exit(renderReferenceCases(d, names, o));
    if (pid < 0) result.errors.push_back(std::string("could not start the ") + driverName(d) + " process");
    else children.emplace_back(d, pid);
  }
  struct Ours {
    ConformanceCase c;
    std::vector<RenderResult> byFormat;                  // the final picture per depth format
    std::vector<std::vector<RenderResult>> passesByFormat;  // each sample pass, when several
  };
  std::vector<Ours> ours;
  std::size_t done = 0;
  const std::size_t total = names.size() * (1 + o.drivers.size());
  for (const std::string& name : names) {
    if (o.progress) o.progress(done, total, "zbuf " + name);
    Ours entry{makeCase(name, o.context), {}, {}};
    const std::vector<std::uint32_t> colors = triangleColors(entry.c.soup, entry.c.colorMode);
    const fs::path dir = fs::path(o.outDir) / "cases" / name;
    fs::create_directories(dir);
    for (DepthFormat f : o.formats) {
      RenderJob job = entry.c.job;
      job.depthFormat = f;
      RenderResult r;
      if (entry.c.samples > 1) {
        std::vector<RenderJob> passes = entry.c.passes;
        for (RenderJob& p : passes) p.depthFormat = f;
        std::vector<RenderResult> perPass;
        SoftwareRenderer renderer;
        renderer.redraw(entry.c.soup, colors, passes, [&](int, const RenderResult& pass) { perPass.push_back(pass); });
        r = renderer.result();
        entry.passesByFormat.push_back(std::move(perPass));
      } else {
        r = renderSoftware(entry.c.soup, colors, job);
      }
      const std::string base = (dir / ("zbuf-" + std::string(toString(f)))).string();
      writeRgb8(base + ".png", r.width, r.height, r.rgb);
      writeRgb8(base + "-depth.png", r.width, r.height, visualizeDepth(r.depth));
      entry.byFormat.push_back(std::move(r));
    }
    ours.push_back(std::move(entry));
    ++done;
  }
  for (const auto& [driver, pid] : children) {
    if (o.progress) o.progress(done, total, std::string("waiting for ") + driverName(driver));
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      result.errors.push_back(std::string("the ") + driverName(driver) + " process failed" +
                              (WIFSIGNALED(status) ? " (signal " + std::to_string(WTERMSIG(status)) + ")" : ""));
      continue;
    }
    for (const Ours& entry : ours) {
      if (o.progress) o.progress(done, total, std::string("compare ") + entry.c.name + " with " + driverName(driver));
      const fs::path dir = fs::path(o.outDir) / "cases" / entry.c.name;
      std::string renderer;
      Counts refCounts;
      double matrixDifference = -1;
      const RenderResult ref = loadReference(dir, driver, entry.c.samples, renderer, refCounts, matrixDifference);
      std::vector<RenderResult> refPasses;
      for (int k = 1; k <= entry.c.samples && entry.c.samples > 1; ++k)
        refPasses.push_back(loadPictures((dir / driverName(driver)).string() + "-pass-" + std::to_string(k)));
      const CompareGeometry geometry{&entry.c.soup, entry.c.colorMode, entry.c.job};
      for (std::size_t k = 0; k < o.formats.size(); ++k) {
        CaseOutcome out;
        out.caseName = entry.c.name;
        out.family = entry.c.family;
        out.driver = driverName(driver);
        out.depthFormat = toString(o.formats[k]);
        out.referenceRenderer = renderer;
        const Tolerances& bar = barFor(driver, o.formats[k]).tolerances;
        if (entry.c.samples > 1) {
          // Each pass against the same pass, classified under its own shifted projection;
          // then the averages, which against llvmpipe in z24 must be equal to the bit.
          std::vector<Comparison> perPass;
          for (int p = 0; p < entry.c.samples; ++p) {
            const CompareGeometry g{&entry.c.soup, entry.c.colorMode, entry.c.passes[p]};
            perPass.push_back(compare(entry.passesByFormat[k][p], refPasses[p], bar, &g));
          }
          out.comparison = aggregate(perPass);
          Tolerances exact;
          exact.depthTolerance = bar.depthTolerance;
          const Comparison averages = compare(entry.byFormat[k], ref, exact);
          out.comparison.mask = averages.mask;
          if (out.comparison.passed && driver == ReferenceDriver::Llvmpipe && o.formats[k] == DepthFormat::Z24 &&
              averages.matching != averages.pixels) {
            out.comparison.passed = false;
            out.comparison.verdict = "the averaged pictures differ in " + std::to_string(averages.pixels - averages.matching) + " pixels";
          } else if (out.comparison.passed) {
            out.comparison.verdict += "; averages differ in " + std::to_string(averages.pixels - averages.matching) + " pixels";
          }
        } else {
          out.comparison = compare(entry.byFormat[k], ref, bar, &geometry);
        }
        out.countsOurs = entry.byFormat[k].counts;
        out.countsReference = refCounts;
        out.folder = "cases/" + entry.c.name;
        out.matrixDifference = matrixDifference;
        // Counts the reference can see must agree too; with llvmpipe in z24 every depth-test
        // pass happens in both, so the occlusion query counts the same fragments.
        // In mode clip OpenGL decides what is outside on its own and reports nothing of it.
        const bool cpuRule = entry.c.job.frustumMode == FrustumMode::Discard;
        if ((cpuRule && refCounts.outside != out.countsOurs.outside) || refCounts.input != out.countsOurs.input) {
          out.comparison.passed = false;
          out.comparison.verdict = "counts differ: outside " + std::to_string(out.countsOurs.outside) + " vs " +
                                   std::to_string(refCounts.outside);
        } else if (matrixDifference > matrixTolerance(entry.c)) {
          out.comparison.passed = false;
          out.comparison.verdict = "the matrix package differs from OpenGL's matrix stacks by " +
                                   std::to_string(matrixDifference) + " (relative; allowed " +
                                   std::to_string(matrixTolerance(entry.c)) + ")";
        } else if (driver == ReferenceDriver::Llvmpipe && o.formats[k] == DepthFormat::Z24 &&
                   refCounts.fragmentsWritten != out.countsOurs.fragmentsWritten) {
          out.comparison.passed = false;
          out.comparison.verdict = "fragments written differ: " + std::to_string(out.countsOurs.fragmentsWritten) +
                                   " vs the occlusion query's " + std::to_string(refCounts.fragmentsWritten);
        }
        writeRgb8((dir / ("mask-" + out.driver + "-" + out.depthFormat + ".png")).string(), ref.width, ref.height,
                  out.comparison.mask);
        // Close-ups of the worst pixels (single-pass cases: the pictures compared are these).
        if (entry.c.samples == 1) {
          const std::size_t shown = std::min<std::size_t>(out.comparison.worst.size(), kCloseUps);
          for (std::size_t w = 0; w < shown; ++w) {
            const PixelReport& p = out.comparison.worst[w];
            std::vector<Outline> outlines;
            if (p.triangleA) outlines.push_back({triangleOutline(geometry, *p.triangleA), {1.0f, 1.0f, 1.0f}});
            if (p.triangleB) outlines.push_back({triangleOutline(geometry, *p.triangleB), {0.0f, 1.0f, 1.0f}});
            writeNeighbourhood((dir / closeUpName(out.driver, out.depthFormat, w)).string(), ref.width, ref.height,
                               entry.byFormat[k].rgb, ref.rgb, out.comparison.mask, p.x, p.y, outlines);
          }
        }
        out.comparison.mask.clear();  // on disk now; a run keeps hundreds of comparisons
        out.comparison.classes.clear();
        result.outcomes.push_back(std::move(out));
      }
      ++done;
    }
  }
  if (o.progress) o.progress(total, total, "done");
  return result;
}

}  // namespace zbuf
