// Golden images. See golden.h.
#include "harness/golden.h"
#include "harness/suite.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "renderer/io/image_io.h"
#include "renderer/scene/triangle_colors.h"

namespace fs = std::filesystem;

namespace zbuf {
namespace {

nlohmann::json tolerancesJson(const Tolerances& t) {
  auto count = [](std::uint64_t v) -> nlohmann::json {
    return v == std::numeric_limits<std::uint64_t>::max() ? nlohmann::json(nullptr) : nlohmann::json(v);
  };
  return {{"fail", t.failThreshold}, {"failpercent", t.failPercent},
          {"hardfail", std::isinf(t.hardFail) ? nlohmann::json(nullptr) : nlohmann::json(t.hardFail)},
          {"allowfailures", t.allowedFailures}, {"depth", t.depthTolerance}, {"max_edge", count(t.maxEdge)},
          {"max_tie", count(t.maxTie)}, {"edge_subpixels", t.edgeSubpixels}};
}

Tolerances tolerancesFrom(const nlohmann::json& j) {
  Tolerances t;
  t.failThreshold = j.value("fail", 0.0);
  t.failPercent = j.value("failpercent", 0.0);
  if (j.contains("hardfail") && !j["hardfail"].is_null()) t.hardFail = j["hardfail"];
  t.allowedFailures = j.value("allowfailures", std::uint64_t(0));
  t.depthTolerance = j.value("depth", 0.0);
  if (j.contains("max_edge") && !j["max_edge"].is_null()) t.maxEdge = j["max_edge"];
  if (j.contains("max_tie") && !j["max_tie"].is_null()) t.maxTie = j["max_tie"];
  t.edgeSubpixels = j.value("edge_subpixels", 2.0);
  return t;
}

void writeResult(const std::string& colour, const std::string& depth, const RenderResult& r) {
  fs::create_directories(fs::path(colour).parent_path());
  writeRgb8(colour, r.width, r.height, r.rgb);
  writeDepth(depth, r.width, r.height, r.depth);
}

RenderResult readPair(const std::string& colour, const std::string& depth) {
  RenderResult r;
  r.rgb = readRgb8(colour, r.width, r.height);
  int w = 0, h = 0;
  r.depth = readDepth(depth, w, h);
  return r;
}

}  // namespace

GoldenManifest readGoldenManifest(const std::string& dir) {
  const fs::path path = fs::path(dir) / "manifest.json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
  GoldenManifest m;
  for (const auto& j : doc.at("entries")) {
    GoldenEntry e;
    e.name = j.at("case");
    e.samples = j.value("samples", 1);
    e.depthFormat = j.value("depth_format", "z24");
    e.tolerances = tolerancesFrom(j.value("tolerances", nlohmann::json::object()));
    e.madeByDriver = j.value("made_by_driver", "");
    e.madeByRenderer = j.value("made_by", "");
    e.description = j.value("description", "");
    m.entries.push_back(e);
  }
  return m;
}

void writeGoldenManifest(const std::string& dir, const GoldenManifest& m) {
  nlohmann::json doc;
  doc["about"] = "Golden images: colour (PNG) and float window depth (EXR) per conformance case, made by the "
                 "OpenGL reference. Change them only with scripts/update-goldens.";
  doc["entries"] = nlohmann::json::array();
  for (const GoldenEntry& e : m.entries) {
    CaseContext ctx;
    doc["entries"].push_back({{"case", e.name}, {"description", e.description}, {"samples", e.samples},
                              {"depth_format", e.depthFormat}, {"color", e.colorFile()}, {"depth", e.depthFile()},
                              {"tolerances", tolerancesJson(e.tolerances)}, {"made_by_driver", e.madeByDriver},
                              {"made_by", e.madeByRenderer}});
  }
  std::ofstream out(fs::path(dir) / "manifest.json");
  out << doc.dump(2) << "\n";
  if (!out) throw std::runtime_error(dir + "/manifest.json: cannot write");
}

RenderResult readGolden(const std::string& dir, const GoldenEntry& e) {
  return readPair((fs::path(dir) / e.colorFile()).string(), (fs::path(dir) / e.depthFile()).string());
}

std::vector<GoldenCheck> checkGoldens(const std::string& dir, const CaseContext& context, const CaseRenderer& render) {
  std::vector<GoldenCheck> out;
  const Suite bundled = loadSuite(bundledSuitePath(context.sourceDir));  // once, not per entry
  for (const GoldenEntry& e : readGoldenManifest(dir).entries) {
    const ConformanceCase c = makeCase(findCase(bundled, e.name));
    const RenderResult ours = render(c);
    const RenderResult golden = readGolden(dir, e);
    const CompareGeometry geometry{&c.soup, c.colorMode, c.job};
    out.push_back({e.name, compare(ours, golden, e.tolerances, &geometry)});
  }
  return out;
}

std::vector<std::string> writeGoldenCandidates(const std::string& dir, const CaseContext& context,
                                               const CaseRenderer& render, const std::string& renderer,
                                               const std::string& driver) {
  std::vector<std::string> written;
  const Suite bundled = loadSuite(bundledSuitePath(context.sourceDir));
  for (const GoldenEntry& e : readGoldenManifest(dir).entries) {
    const ConformanceCase c = makeCase(findCase(bundled, e.name));
    const RenderResult candidate = render(c);
    const fs::path base = fs::path(dir) / e.name;
    const std::string colour = base.string() + ".png", depth = base.string() + ".exr";
    Tolerances exact;
    exact.maxEdge = 0, exact.maxTie = 0;
    std::optional<Comparison> diff;
    if (fs::exists(colour) && fs::exists(depth)) {
      const CompareGeometry geometry{&c.soup, c.colorMode, c.job};
      diff = compare(candidate, readPair(colour, depth), exact, &geometry);
      if (diff->passed && e.madeByRenderer == renderer && e.madeByDriver == driver) continue;
    }
    writeResult(base.string() + ".unapproved.png", base.string() + ".unapproved.exr", candidate);
    if (diff) writeRgb8(base.string() + ".unapproved-mask.png", candidate.width, candidate.height, diff->mask);
    std::ofstream(base.string() + ".unapproved.json") << nlohmann::json{{"made_by", renderer}, {"made_by_driver", driver}}.dump() << "\n";
    written.push_back(e.name + (diff ? " (" + diff->verdict + ")" : " (new)"));
  }
  return written;
}

std::vector<std::string> approveGoldenCandidates(const std::string& dir) {
  GoldenManifest m = readGoldenManifest(dir);
  std::vector<std::string> approved;
  for (GoldenEntry& e : m.entries) {
    const fs::path base = fs::path(dir) / e.name;
    const fs::path png = base.string() + ".unapproved.png", exr = base.string() + ".unapproved.exr";
    if (!fs::exists(png) || !fs::exists(exr)) continue;
    fs::rename(png, base.string() + ".png");
    fs::rename(exr, base.string() + ".exr");
    fs::remove(base.string() + ".unapproved-mask.png");
    const fs::path meta = base.string() + ".unapproved.json";
    if (fs::exists(meta)) {
      std::ifstream in(meta);
      const nlohmann::json j = nlohmann::json::parse(in);
      e.madeByRenderer = j.value("made_by", "");
      e.madeByDriver = j.value("made_by_driver", "");
      in.close();
      fs::remove(meta);
    }
    approved.push_back(e.name);
  }
  writeGoldenManifest(dir, m);
  return approved;
}

}  // namespace zbuf
