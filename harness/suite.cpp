// Conformance suites as data. See suite.h; the format is docs/suites.md.
#include "harness/suite.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "renderer/io/json_places.h"
#include "renderer/session/render_options.h"
#include "harness/conformance_patterns.h"
#include "renderer/scene/generators.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace zbuf {
namespace {

constexpr auto kUnbounded = std::numeric_limits<std::uint64_t>::max();

// A suite or case file as read: its text (for the parser's own errors), its document, and
// where each key and value of it starts, so that a message names the file, line and column.
struct JsonFile {
  std::string file, text;
  json doc;
  std::optional<JsonPlaces> places;  // none for a case made in memory

  // The key of the member `pointer` names, or the element it names in a list.
  std::string place(const std::string& pointer) const { return places ? places->keyAt(pointer) : file; }
  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
    throw SuiteError(place(pointer) + ": " + message);
  }
};

std::string member(const std::string& pointer, const std::string& key) { return pointer + "/" + jsonPointerToken(key); }
std::string element(const std::string& pointer, std::size_t index) { return pointer + "/" + std::to_string(index); }

JsonFile readJsonFile(const std::string& path) {
  JsonFile src{path, "", {}, {}};
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SuiteError(path + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  if (s.str().size() > (std::size_t(16) << 20)) throw SuiteError(path + ": larger than 16 MiB: not a suite file");
  src.text = s.str();
  try {
    src.doc = json::parse(src.text);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error while
    // parsing object - unexpected string literal; expected '}'": the parser stops at the end
    // of the token it could not take, so the place is that token's start.
    const std::string& text = src.text;
    std::size_t start = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    if (start < text.size() && text[start] == '"' && start > 0) {
      std::size_t q = start - 1;
      while (q > 0 && !(text[q] == '"' && text[q - 1] != '\\')) --q;
      start = q;
    } else {
      while (start > 0 && !std::isspace(static_cast<unsigned char>(text[start - 1])) &&
             std::string_view("{}[],:\"").find(text[start - 1]) == std::string_view::npos)
        --start;
    }
    const std::size_t colon = what.find(": ");
    if (colon != std::string::npos) what = what.substr(colon + 2);
    throw SuiteError(textPlace(path, text, start) + ": not valid JSON: " + what);
  }
  src.places.emplace(path, src.text);
  return src;
}

void knownFields(const JsonFile& src, const json& object, const std::string& pointer, const std::set<std::string>& known) {
  for (const auto& item : object.items()) {
    if (known.count(item.key())) continue;
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    src.fail(member(pointer, item.key()), "unknown field '" + item.key() + "' (known: " + list + ")");
  }
}

std::string getString(const JsonFile& src, const json& object, const std::string& pointer, const std::string& key) {
  const json& v = object.at(key);
  if (!v.is_string()) src.fail(member(pointer, key), key + ": expected a string, found " + v.dump());
  return v.get<std::string>();
}

std::vector<std::string> getStrings(const JsonFile& src, const json& object, const std::string& pointer,
                                    const std::string& key) {
  const json& v = object.at(key);
  const std::string at = member(pointer, key);
  if (!v.is_array()) src.fail(at, key + ": expected a list of strings, found " + v.dump());
  std::vector<std::string> out;
  for (const json& e : v) {
    if (!e.is_string())
      src.fail(element(at, out.size()), key + ": expected a list of strings, found " + e.dump() + " in it");
    out.push_back(e.get<std::string>());
  }
  return out;
}

std::vector<std::string> checkedList(const JsonFile& src, const json& object, const std::string& pointer,
                                     const std::string& key, const std::set<std::string>& allowed) {
  std::vector<std::string> out = getStrings(src, object, pointer, key);
  if (out.empty()) src.fail(member(pointer, key), key + ": expected at least one");
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!allowed.count(out[i])) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : " or ") + a;
      src.fail(element(member(pointer, key), i), key + ": expected " + list + ", found '" + out[i] + "'");
    }
  return out;
}

template <class Table>
std::set<std::string> nameSet(const Table& table) {
  const std::vector<std::string> names = table.names();
  return {names.begin(), names.end()};
}
const std::set<std::string> kDrivers = nameSet(kReferenceDriverNames);
const std::set<std::string> kFormats = nameSet(kDepthFormatNames);

// One bar, at `pointer` (".../bars/KEY"): {"edge": N|"any", "tie": N|"any", "real": N, "depth": Z,
// "gap": N, "depth_steps": K, "depth_slope": F, "edge_subpixels": S, "color": C, "why": TEXT}; fields left
// out keep `base`'s values.
BarSpec readBar(const JsonFile& src, const json& j, const std::string& pointer, const std::string& key, BarSpec base) {
  if (!j.is_object()) src.fail(pointer, "bars: " + key + ": expected an object, found " + j.dump());
  knownFields(src, j, pointer,
              {"edge", "tie", "real", "gap", "depth", "depth_steps", "depth_slope", "edge_subpixels", "color", "why"});
  auto count = [&](const char* field, std::uint64_t& out) {
    if (!j.contains(field)) return;
    const json& v = j.at(field);
    if (v == "any") out = kUnbounded;
    else if (v.is_number_unsigned()) out = v.get<std::uint64_t>();
    else src.fail(member(pointer, field), std::string("bars: ") + key + ": " + field +
                  ": expected a pixel count of 0 or more, or \"any\", found " + v.dump());
  };
  auto number = [&](const char* field, double& out) {
    if (!j.contains(field)) return;
    const json& v = j.at(field);
    if (std::string(field) == "depth" && v == "none") {  // depth is not compared (a candidate is not asked for it)
      out = std::numeric_limits<double>::infinity();
      return;
    }
    if (!v.is_number() || !(v.get<double>() >= 0))
      src.fail(member(pointer, field), std::string("bars: ") + key + ": " + field +
               ": expected a number of 0 or more" + (std::string(field) == "depth" ? ", or \"none\"" : "") +
               ", found " + v.dump());
    out = v.get<double>();
  };
  Tolerances& t = base.tolerances;
  count("edge", t.maxEdge);
  count("tie", t.maxTie);
  count("real", t.allowedFailures);
  count("gap", t.maxGap);
  number("depth", t.depthTolerance);
  number("depth_steps", t.depthSteps);
  number("depth_slope", t.depthSlope);
  number("edge_subpixels", t.edgeSubpixels);
  number("color", t.colorTolerance);
  if (j.contains("why")) base.rationale = getString(src, j, pointer, "why");
  return base;
}

// The "bars" member of the object at `pointer` (a case, or suite.json's defaults).
std::map<std::string, BarSpec> readBars(const JsonFile& src, const json& object, const std::string& pointer,
                                        std::map<std::string, BarSpec> base) {
  const json& bars = object.at("bars");
  const std::string at = member(pointer, "bars");
  if (!bars.is_object()) src.fail(at, "bars: expected an object of \"driver/format\": bar");
  for (const auto& [key, value] : bars.items()) {
    const std::size_t slash = key.find('/');
    const bool pair = slash != std::string::npos && kDrivers.count(key.substr(0, slash)) &&
                      kFormats.count(key.substr(slash + 1));
    if (!pair && key != "candidate")
      src.fail(member(at, key), "bars: expected a key driver/format such as llvmpipe/z24, or candidate, found '" + key + "'");
    base[key] = readBar(src, value, member(at, key), key, base.count(key) ? base[key] : BarSpec{});
  }
  return base;
}

struct Defaults {
  std::vector<std::string> drivers{"llvmpipe", "softpipe"}, depthFormats{"z24", "f32"};
  std::map<std::string, BarSpec> bars = defaultBars();
  double weight = 1;
  std::string visibility = "visible";
};

// "weight" and "visibility" of a case or of suite.json's defaults, at `pointer`.
void readGrading(const JsonFile& src, const json& object, const std::string& pointer, double& weight,
                 std::string& visibility) {
  if (object.contains("weight")) {
    const json& v = object.at("weight");
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0)
      src.fail(member(pointer, "weight"), "weight: expected the points the case is worth, a number of 0 or more, found " + v.dump());
    weight = v.get<double>();
  }
  if (object.contains("visibility")) {
    visibility = getString(src, object, pointer, "visibility");
    if (std::find(kVisibilities.begin(), kVisibilities.end(), visibility) == kVisibilities.end()) {
      std::string list;
      for (const std::string& k : kVisibilities) list += (list.empty() ? "" : ", ") + k;
      src.fail(member(pointer, "visibility"), "visibility: expected one of " + list + ", found '" + visibility + "'");
    }
  }
}

// A scene or camera named in a case: generator specs as written, files from the case's folder.
std::string resolve(const std::string& name, const fs::path& folder) {
  if (name.empty() || isGeneratorSpec(name) || fs::path(name).is_absolute()) return name;
  return (folder / name).lexically_normal().string();
}

// A keyframe file (docs/animation.md) kept beside the cases that use it is not a case.
bool isKeyframeFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string text(std::size_t(1) << 12, '\0');
  in.read(text.data(), std::streamsize(text.size()));
  text.resize(std::size_t(in.gcount()));
  const std::size_t open = text.find('{');
  if (open == std::string::npos) return false;
  const std::size_t key = text.find_first_not_of(" \t\r\n", open + 1);
  return key != std::string::npos && text.compare(key, 11, "\"zbuf-keys\"") == 0;
}

SuiteCase readCase(const std::string& file, const std::string& defaultName, const Defaults& d) {
  const JsonFile src = readJsonFile(file);
  const json& doc = src.doc;
  if (!doc.is_object()) src.fail("", "expected a case: an object with \"zbuf-case\": 1");
  knownFields(src, doc, "", {"zbuf-case", "name", "note", "tags", "scene", "camera", "view", "drivers", "depth_formats",
                             "bars", "weight", "visibility"});
  if (!doc.contains("zbuf-case")) src.fail("", "not a zbuf case: \"zbuf-case\": 1 is missing");
  if (doc["zbuf-case"] != kCaseFormatVersion)
    src.fail("/zbuf-case", "zbuf-case: this zbuf reads version " + std::to_string(kCaseFormatVersion) + ", found " +
             doc["zbuf-case"].dump());
  if (!doc.contains("scene")) src.fail("", "the case names no \"scene\"");
  SuiteCase c;
  c.file = file;
  c.name = doc.contains("name") ? getString(src, doc, "", "name") : defaultName;
  if (c.name.empty()) src.fail("/name", "name: expected a name such as family/case");
  if (doc.contains("note")) c.note = getString(src, doc, "", "note");
  if (doc.contains("tags")) c.tags = getStrings(src, doc, "", "tags");
  const fs::path folder = fs::path(file).parent_path();
  c.scene = resolve(getString(src, doc, "", "scene"), folder);
  if (c.scene.empty()) src.fail("/scene", "scene: expected a file or a generator spec");
  if (doc.contains("camera")) c.camera = resolve(getString(src, doc, "", "camera"), folder);
  if (doc.contains("view")) c.view = getStrings(src, doc, "", "view");
  // A keyframe file is named like the scene: from the case's folder.
  for (std::size_t i = 0; i < c.view.size(); ++i) {
    if (c.view[i] == "--keys" && i + 1 < c.view.size()) c.view[i + 1] = resolve(c.view[i + 1], folder);
    else if (c.view[i].starts_with("--keys=")) c.view[i] = "--keys=" + resolve(c.view[i].substr(7), folder);
  }
  for (std::size_t i = 0; i < c.view.size(); ++i) {
    const std::string& a = c.view[i];
    if (a == "--depth-format" || a.starts_with("--depth-format="))
      src.fail(element("/view", i), "view: --depth-format is not a view option here: depth_formats says which formats are compared");
    if (a == "--cam" || a.starts_with("--cam=")) src.fail(element("/view", i), "view: the camera goes in \"camera\", not --cam");
  }
  c.drivers = doc.contains("drivers") ? checkedList(src, doc, "", "drivers", kDrivers) : d.drivers;
  c.depthFormats = doc.contains("depth_formats") ? checkedList(src, doc, "", "depth_formats", kFormats) : d.depthFormats;
  c.bars = doc.contains("bars") ? readBars(src, doc, "", d.bars) : d.bars;
  c.weight = d.weight, c.visibility = d.visibility;
  readGrading(src, doc, "", c.weight, c.visibility);
  for (const std::string& drv : c.drivers)
    for (const std::string& f : c.depthFormats)
      if (!c.bars.count(drv + "/" + f))
        src.fail("", "no bar for " + drv + "/" + f + " (give it in \"bars\" here or in suite.json)");
  return c;
}

std::string caseNameOf(const fs::path& file, const fs::path& root) {
  return file.lexically_relative(root).replace_extension().generic_string();
}

// `zbuf suite add --bar KEY=VALUE...` as the JSON of a candidate bar (depth in z24 steps).
nlohmann::ordered_json barFromArguments(const std::vector<std::string>& given) {
  nlohmann::ordered_json bar = nlohmann::ordered_json::object();
  auto isOneOf = [](const std::string& k, std::initializer_list<const char*> names) {
    return std::any_of(names.begin(), names.end(), [&](const char* n) { return k == n; });
  };
  for (const std::string& a : given) {
    const std::size_t eq = a.find('=');
    const std::string key = a.substr(0, eq), value = eq == std::string::npos ? "" : a.substr(eq + 1);
    auto fail = [&](const std::string& message) { throw SuiteError("--bar " + a + ": " + message); };
    if (eq == std::string::npos || key.empty()) fail("expected KEY=VALUE, such as edge=0 or depth=4");
    auto number = [&](const char* what) {
      double x = 0;
      const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), x);
      if (value.empty() || ec != std::errc() || end != value.data() + value.size() || !std::isfinite(x) || x < 0)
        fail(key + ": expected " + what + ", found '" + value + "'");
      return x;
    };
    const std::string field = key == "depth" && value != "any" ? "depth_steps" : key;
    if (bar.contains(field) || (key == "depth" && (bar.contains("depth") || bar.contains("depth_steps"))))
      fail(key + " is given twice");
    if (isOneOf(key, {"edge", "tie", "real", "gap"})) {
      const bool digits = !value.empty() && value.size() <= 18 &&
                          std::all_of(value.begin(), value.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
      if (value == "any") bar[key] = "any";
      else if (digits) bar[key] = std::stoull(value);
      else fail(key + ": expected a pixel count (0 or more) or any, found '" + value + "'");
    } else if (key == "depth") {
      if (value == "any") bar["depth"] = "none";  // any depth: none is compared (and --depth is not asked)
      else if (const double steps = number("z24 steps (a number of 0 or more) or any"); steps == std::floor(steps) && steps < 1e15)
        bar["depth_steps"] = std::uint64_t(steps);  // written as given: 4, not 4.0
      else bar["depth_steps"] = steps;
    } else if (isOneOf(key, {"depth_slope", "edge_subpixels"})) {
      bar[key] = number("a number of 0 or more");
    } else if (key == "why") {
      bar["why"] = value;
    } else {
      fail("unknown key '" + key + "' (known: edge, tie, real, gap, depth, depth_slope, edge_subpixels, why)");
    }
  }
  return bar;
}

}  // namespace

const std::vector<std::string> kVisibilities{"visible", "hidden", "after_due_date", "after_published"};

std::map<std::string, BarSpec> defaultBars() {
  std::map<std::string, BarSpec> bars;
  BarSpec& exact = bars["llvmpipe/z24"];
  exact.tolerances.maxEdge = 0, exact.tolerances.maxTie = 0, exact.tolerances.depthTolerance = 0;
  exact.rationale = "llvmpipe, z24: the same snapping, fill rule, depth plane and z24 rounding, so every pixel is equal";
  BarSpec& f32 = bars["llvmpipe/f32"];
  f32.tolerances.maxEdge = 0, f32.tolerances.depthTolerance = 1.0 / kZ24Max;
  f32.rationale = "llvmpipe, ours in f32: coverage equal; depth within one z24 step; only triangles whose depths "
                  "round to the same z24 may swap (ties)";
  // softpipe builds its depth plane its own way: on slivers and nearly edge-on triangles
  // its depths differ from llvmpipe's by up to 1.5e-4 (measured, degenerate/edge-on).
  BarSpec soft;
  soft.tolerances.depthTolerance = 2.5e-4;
  soft.tolerances.edgeSubpixels = 2;
  soft.rationale = "softpipe: float scan conversion owning right and top edges, its own depth plane and truncated z24, "
                   "so edge and tie pixels differ and are counted; depth within 2.5e-4; no missing, extra or wrong "
                   "triangle allowed";
  bars["softpipe/z24"] = soft;
  bars["softpipe/f32"] = soft;
  // Another renderer, judged as another conformant OpenGL is (docs/suites.md, "Bars for
  // candidates", has the measurements): OpenGL leaves the sub-pixel grid and the plane's
  // arithmetic to the implementation, so the pixels those decide are counted, not failed.
  BarSpec candidate;
  candidate.tolerances.edgeSubpixels = 2;
  candidate.tolerances.depthSteps = 4;
  candidate.tolerances.depthSlope = 1.0 / 256;
  candidate.tolerances.maxGap = 8;
  candidate.rationale = "another renderer: pixel centres within 2/256 px of an edge and depths that close may differ "
                        "(counted); depth within 4 z24 steps + 1/256 x the depth slope; at most 8 gap pixels; no "
                        "missing, extra or wrong triangle allowed";
  bars["candidate"] = candidate;
  return bars;
}

std::vector<std::string> SuiteCase::renderArguments() const {
  std::vector<std::string> a{scene};
  if (!camera.empty()) a.insert(a.end(), {"--cam", camera});
  a.insert(a.end(), view.begin(), view.end());
  return a;
}

const BarSpec& SuiteCase::bar(const std::string& driver, const std::string& depthFormat) const {
  const auto it = bars.find(driver + "/" + depthFormat);
  if (it == bars.end()) throw SuiteError(file + ": no bar for " + driver + "/" + depthFormat);
  return it->second;
}

std::string bundledSuitePath(const std::string& dataDir) { return (fs::path(dataDir) / "suites" / "bundled").string(); }

Suite loadSuite(const std::string& path) {
  registerConformancePatterns();  // "pattern:" names a generator, not a file
  Suite suite;
  suite.path = path;
  std::error_code ec;
  const bool isDir = fs::is_directory(path, ec);
  if (!isDir && !fs::is_regular_file(path, ec)) throw SuiteError(path + ": no such suite (a folder of cases or a suite.json)");
  const fs::path manifestFile = isDir ? fs::path(path) / "suite.json" : fs::path(path);
  const fs::path root = isDir ? fs::path(path) : fs::path(path).parent_path();
  suite.name = fs::path(path).lexically_normal().filename().string();
  if (suite.name.empty() || suite.name == ".") suite.name = fs::absolute(path).lexically_normal().parent_path().filename().string();
  Defaults defaults;
  std::vector<std::pair<fs::path, std::string>> files;  // case file, its default name
  if (fs::is_regular_file(manifestFile, ec)) {
    const JsonFile src = readJsonFile(manifestFile.string());
    const json& doc = src.doc;
    if (!doc.is_object() || !doc.contains("zbuf-suite")) src.fail("", "not a zbuf suite: \"zbuf-suite\": 1 is missing");
    knownFields(src, doc, "", {"zbuf-suite", "name", "note", "defaults", "cases"});
    if (doc["zbuf-suite"] != kSuiteFormatVersion)
      src.fail("/zbuf-suite", "zbuf-suite: this zbuf reads version " + std::to_string(kSuiteFormatVersion) +
               ", found " + doc["zbuf-suite"].dump());
    if (doc.contains("name")) suite.name = getString(src, doc, "", "name");
    if (doc.contains("defaults")) {
      const json& d = doc["defaults"];
      if (!d.is_object()) src.fail("/defaults", "defaults: expected an object");
      knownFields(src, d, "/defaults", {"drivers", "depth_formats", "bars", "weight", "visibility"});
      if (d.contains("drivers")) defaults.drivers = checkedList(src, d, "/defaults", "drivers", kDrivers);
      if (d.contains("depth_formats")) defaults.depthFormats = checkedList(src, d, "/defaults", "depth_formats", kFormats);
      if (d.contains("bars")) defaults.bars = readBars(src, d, "/defaults", defaults.bars);
      readGrading(src, d, "/defaults", defaults.weight, defaults.visibility);
    }
    if (doc.contains("cases")) {
      const std::vector<std::string> listed = getStrings(src, doc, "", "cases");
      for (std::size_t i = 0; i < listed.size(); ++i) {
        const std::string& f = listed[i];
        const fs::path p = (root / f).lexically_normal();
        if (!fs::is_regular_file(p, ec)) src.fail(element("/cases", i), "cases: " + f + ": no such case file");
        files.emplace_back(p, caseNameOf(p, root));
      }
    }
  } else if (!isDir) {
    throw SuiteError(path + ": no such suite");
  }
  if (files.empty() && isDir) {
    for (auto it = fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied, ec);
         it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (ec) break;
      const fs::path p = it->path();
      // A conformance run's --out folder inside the suite (its run.json, results.json and
      // the reference's orders) holds no case.
      if (it->is_directory(ec) && (fs::exists(p / "run.json", ec) || fs::exists(p / "results.json", ec))) {
        it.disable_recursion_pending();
        continue;
      }
      if (it->is_regular_file(ec) && p.extension() == ".json" && p.filename() != "suite.json" && !isKeyframeFile(p))
        files.emplace_back(p, caseNameOf(p, root));
    }
    std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  }
  if (files.empty()) throw SuiteError(path + ": holds no case (*.json files, or \"cases\" in suite.json)");
  std::set<std::string> names;
  for (const auto& [file, name] : files) {
    SuiteCase c = readCase(file.string(), name, defaults);
    if (!names.insert(c.name).second) throw SuiteError(file.string() + ": a second case named '" + c.name + "'");
    suite.cases.push_back(std::move(c));
  }
  return suite;
}

namespace {

// The place of `pointer` in the case's file, read again only now that there is a message to
// place; the file alone for a case made in memory, or a file gone since.
std::string placeInCase(const SuiteCase& sc, const std::string& pointer) {
  try {
    return readJsonFile(sc.file).place(pointer);
  } catch (const SuiteError&) {
    return sc.file;
  }
}

[[noreturn]] void failInCase(const SuiteCase& sc, const std::string& pointer, const std::string& message) {
  throw SuiteError(placeInCase(sc, pointer) + ": " + message);
}

}  // namespace

std::vector<std::string> withoutOptions(const std::vector<std::string>& args,
                                        std::initializer_list<std::string_view> options) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    const bool named = std::any_of(options.begin(), options.end(), [&](std::string_view o) { return a == o; });
    const bool joined = std::any_of(options.begin(), options.end(), [&](std::string_view o) {
      return a.size() > o.size() && a.starts_with(o) && a[o.size()] == '=';
    });
    if (named) ++i;  // and its value
    else if (!joined) out.push_back(args[i]);
  }
  return out;
}

RenderOptions renderOptions(const SuiteCase& sc) {
  const std::vector<std::string> args = sc.renderArguments();
  try {
    return parseRenderArguments(args);
  } catch (const RenderArgumentError& e) {
    // renderArguments() is SCENE [--cam CAMERA] VIEW...: the argument's place in the file.
    const std::size_t first = sc.camera.empty() ? 1 : 3;
    std::string pointer = "/view";
    if (e.argument == 0) pointer = "/scene";
    else if (e.argument < first) pointer = "/camera";
    else if (e.argument - first < sc.view.size()) pointer += "/" + std::to_string(e.argument - first);
    failInCase(sc, pointer, std::string("view: ") + e.what());
  }
}

ConformanceCase makeCase(const SuiteCase& sc) {
  registerConformancePatterns();
  const RenderOptions options = renderOptions(sc);
  ViewingState state;
  try {
    state = makeViewingState(options);
  } catch (const UsageError& e) {
    failInCase(sc, "/view", std::string("view: ") + e.what());
  } catch (const ViewError& e) {
    failInCase(sc, "/view", std::string("view: ") + e.what());
  } catch (const AnimationError& e) {
    failInCase(sc, "/view", std::string("view: ") + e.what());
  } catch (const SceneError& e) {
    const bool camera = !sc.camera.empty() && std::string(e.what()).starts_with(sc.camera);
    failInCase(sc, camera ? "/camera" : "/scene", e.what());
  } catch (const GeneratorError& e) {
    failInCase(sc, "/scene", e.what());
  }
  const RenderRequest r = state.request();
  ConformanceCase c;
  c.name = sc.name;
  c.family = sc.name.find('/') != std::string::npos ? sc.name.substr(0, sc.name.find('/')) : "suite";
  c.description = sc.note;
  c.soup = r.soup();
  // A --light in the case's view travels with its triangles: every colour table made from
  // the case (software, reference, candidates) then shades with it.
  if (state.lightDirection()) c.soup.lightDirection = state.lightDirection();
  c.colorMode = r.colorMode;
  c.job = r.job;
  c.job.depthFormat = DepthFormat::Z24;
  c.view = r.view;
  c.camera = r.camera;
  c.samples = r.samples;
  if (r.samples > 1) {
    c.passes = r.passes;
    for (RenderJob& p : c.passes) p.depthFormat = DepthFormat::Z24;
  }
  return c;
}

const SuiteCase& findCase(const Suite& suite, const std::string& name) {
  for (const SuiteCase& c : suite.cases)
    if (c.name == name) return c;
  throw SuiteError(suite.path + ": no case named '" + name + "'");
}

ConformanceCase makeBundledCase(const std::string& name, const CaseContext& context) {
  return makeCase(findCase(loadSuite(bundledSuitePath(context.sourceDir)), name));
}

std::vector<std::string> checkSuite(const std::string& path) {
  std::vector<std::string> errors;
  Suite suite;
  try {
    suite = loadSuite(path);
  } catch (const std::exception& e) {
    errors.push_back(e.what());
    return errors;
  }
  for (const SuiteCase& c : suite.cases) {
    try {
      (void)makeCase(c);
    } catch (const std::exception& e) {
      errors.push_back(e.what());
    }
  }
  return errors;
}

void writeCaseFile(const std::string& path, const NewCase& c, bool overwrite) {
  fs::path file(path);
  if (file.extension() != ".json") file += ".json";
  std::error_code ec;
  if (fs::exists(file, ec) && !overwrite)
    throw SuiteError(file.string() + ": exists already (--force replaces it)");
  fs::create_directories(file.parent_path().empty() ? fs::path(".") : file.parent_path());
  const fs::path folder = fs::absolute(file).parent_path();
  // A name given relative (to the working folder) is written relative to the case, so that a
  // suite folder with its scenes inside moves as a whole; an absolute one stays absolute.
  auto relative = [&](const std::string& name) {
    if (name.empty() || isGeneratorSpec(name) || fs::path(name).is_absolute()) return name;
    return fs::absolute(name).lexically_normal().lexically_relative(folder).generic_string();
  };
  nlohmann::ordered_json doc{{"zbuf-case", kCaseFormatVersion}};  // in the order docs/suites.md gives
  if (!c.note.empty()) doc["note"] = c.note;
  if (!c.tags.empty()) doc["tags"] = c.tags;
  doc["scene"] = relative(c.scene);
  if (!c.camera.empty()) doc["camera"] = relative(c.camera);
  std::vector<std::string> view = c.view;
  for (std::size_t i = 0; i < view.size(); ++i) {
    if (view[i] == "--keys" && i + 1 < view.size()) view[i + 1] = relative(view[i + 1]);
    else if (view[i].starts_with("--keys=")) view[i] = "--keys=" + relative(view[i].substr(7));
  }
  doc["view"] = view;
  if (!c.drivers.empty()) doc["drivers"] = c.drivers;
  if (!c.bar.empty()) doc["bars"] = {{"candidate", barFromArguments(c.bar)}};
  if (c.weight) {
    if (!std::isfinite(*c.weight) || *c.weight < 0)
      throw SuiteError("--weight: expected the points the case is worth, a number of 0 or more");
    doc["weight"] = *c.weight;
  }
  if (!c.visibility.empty()) {
    if (std::find(kVisibilities.begin(), kVisibilities.end(), c.visibility) == kVisibilities.end())
      throw SuiteError("--visibility: expected visible, hidden, after_due_date or after_published, found '" +
                       c.visibility + "'");
    doc["visibility"] = c.visibility;
  }
  const std::string tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << doc.dump(2) << "\n";
    if (!out) throw SuiteError(tmp + ": cannot be written");
  }
  fs::rename(tmp, file);
}

}  // namespace zbuf
