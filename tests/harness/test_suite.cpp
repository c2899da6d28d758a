// Suites as data (harness/suite.h): the bundled suite loads, case files that are wrong in
// each way give one message naming the file, line and column, suite.json's defaults and a
// manifest's order apply, and a case written by writeCaseFile means exactly what the same
// `zbuf render` command line means.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <cmath>
#include <limits>

#include <CLI/CLI.hpp>

#include "renderer/session/render_options_cli11.h"
#include "harness/conformance_patterns.h"
#include "harness/suite.h"
#include "renderer/render/software_renderer.h"
#include "renderer/scene/generators.h"
#include "renderer/scene/triangle_colors.h"

namespace fs = std::filesystem;
using namespace zbuf;

namespace {

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("zbuf-suite-test-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

std::string loadError(const fs::path& suite) {
  try {
    const Suite s = loadSuite(suite.string());
    for (const SuiteCase& c : s.cases) (void)makeCase(c);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("the bundled suite holds 77 cases, each with a note, tags and a bar for every driver and format",
          "[suite]") {
  const Suite s = loadSuite(bundledSuitePath(ZBUF_SOURCE_DIR));
  CHECK(s.name == "bundled");
  REQUIRE(s.cases.size() == 77);
  CHECK(std::is_sorted(s.cases.begin(), s.cases.end(), [](const auto& a, const auto& b) { return a.name < b.name; }));
  for (const SuiteCase& c : s.cases) {
    CAPTURE(c.name);
    CHECK_FALSE(c.note.empty());
    REQUIRE_FALSE(c.tags.empty());
    CHECK(c.name.substr(0, c.name.find('/')) == c.tags.front());  // the family comes first
    for (const std::string& d : c.drivers)
      for (const std::string& f : c.depthFormats) CHECK_NOTHROW(c.bar(d, f));
  }
  // The bars are data, and they are the defaults a suite without suite.json gets.
  const std::map<std::string, BarSpec> defaults = defaultBars();
  for (const auto& [key, bar] : s.cases.front().bars) {
    CAPTURE(key);
    REQUIRE(defaults.count(key));
    CHECK(bar.tolerances.maxEdge == defaults.at(key).tolerances.maxEdge);
    CHECK(bar.tolerances.maxTie == defaults.at(key).tolerances.maxTie);
    CHECK(bar.tolerances.depthTolerance == defaults.at(key).tolerances.depthTolerance);
    CHECK(bar.tolerances.edgeSubpixels == defaults.at(key).tolerances.edgeSubpixels);
    CHECK(bar.tolerances.depthSteps == defaults.at(key).tolerances.depthSteps);
    CHECK(bar.tolerances.depthSlope == defaults.at(key).tolerances.depthSlope);
    CHECK(bar.tolerances.maxGap == defaults.at(key).tolerances.maxGap);
  }
  CHECK(s.cases.front().bars.count("candidate"));
}

TEST_CASE("a case file that is wrong gets one message naming the file, line and column", "[suite][errors]") {
  struct Bad {
    const char* what;
    std::string text;
    std::string place;     // "LINE:COL"
    std::string message;   // a part of the message
  };
  const std::vector<Bad> bads = {
      {"not JSON", "{\n  \"zbuf-case\": 1,\n  \"scene\": \"random:10\"\n  \"view\": []\n}\n", "4:3", "not valid JSON"},
      {"an unknown field", "{\n  \"zbuf-case\": 1,\n  \"scene\": \"random:10\",\n  \"veiw\": []\n}\n", "4:3",
       "unknown field 'veiw'"},
      {"another version", "{\n  \"zbuf-case\": 2,\n  \"scene\": \"random:10\"\n}\n", "2:3", "reads version 1"},
      {"no scene", "{\n  \"zbuf-case\": 1\n}\n", "1:1", "names no \"scene\""},
      {"a view that is not a list", "{\"zbuf-case\": 1,\n \"scene\": \"random:10\",\n \"view\": \"--size 10x10\"}\n", "3:2",
       "expected a list of strings"},
      {"an unknown view option", "{\"zbuf-case\": 1,\n \"scene\": \"random:10\",\n \"view\": [\"--sizee\", \"10x10\"]}\n",
       "3:11", "view: not an option of zbuf render: '--sizee'"},
      {"a bad view value", "{\"zbuf-case\": 1,\n \"scene\": \"random:10\",\n \"view\": [\"--size\", \"ten\"]}\n", "3:21",
       "--size: expected WIDTHxHEIGHT"},
      {"an impossible view", "{\"zbuf-case\": 1,\n \"scene\": \"random:10\",\n \"view\": [\"--d1\", \"1\", \"--d2\", \"3\"]}\n",
       "3:2", "d2 must be less than 2*d1"},
      {"the depth format in the view", "{\"zbuf-case\": 1,\n \"scene\": \"random:10\",\n \"view\": [\"--depth-format\", \"f32\"]}\n",
       "3:11", "depth_formats says"},
      {"an unknown driver", "{\"zbuf-case\": 1,\n \"scene\": \"random:10\",\n \"drivers\": [\"swiftshader\"]}\n", "3:14",
       "expected llvmpipe or softpipe, found 'swiftshader'"},
      {"a bar for nothing", "{\"zbuf-case\": 1,\n \"scene\": \"random:10\",\n \"bars\": {\"llvmpipe/z16\": {}}}\n", "3:11",
       "driver/format"},
      {"a bar count that is not one", "{\"zbuf-case\": 1,\n \"scene\": \"random:10\",\n \"bars\": {\"llvmpipe/z24\": {\n  \"edge\": -1}}}\n",
       "4:3", "edge: expected a pixel count"},
      {"a missing scene file", "{\"zbuf-case\": 1,\n \"scene\": \"no-such.sc\"}\n", "2:2", "no-such.sc"},
      {"a missing camera file", "{\"zbuf-case\": 1,\n \"scene\": \"random:10\",\n \"camera\": \"none.cam\"}\n", "3:2",
       "none.cam"},
      {"an unknown pattern", "{\"zbuf-case\": 1,\n \"scene\": \"pattern:nope\"}\n", "2:2", "no such pattern"},
      {"a scene file with a mistake", "{\"zbuf-case\": 1,\n \"scene\": \"bad.sc\"}\n", "2:2", "bad.sc:2:"},
      // A key's name written before it as a value does not move the place: the key is found
      // in the document, not by searching its text.
      {"a key whose name is also an earlier value", "{\"zbuf-case\": 1, \"note\": \"scene\",\n \"scene\": \"no-such.sc\"}\n",
       "2:2", "no-such.sc"},
      {"a list element that is not a string", "{\"zbuf-case\": 1,\n \"scene\": \"random:10\",\n \"tags\": [\"a\",\n  7]}\n",
       "4:3", "expected a list of strings, found 7 in it"},
      {"a second bad driver", "{\"zbuf-case\": 1,\n \"scene\": \"random:10\",\n \"drivers\": [\"llvmpipe\", \"llvmpipe2\"]}\n",
       "3:26", "found 'llvmpipe2'"},
  };
  for (const Bad& b : bads) {
    CAPTURE(b.what);
    const fs::path dir = freshDir("bad");
    write(dir / "family" / "bad.sc", "Composer format 2.1 ascii\nnorm 1 2 3\n");
    const fs::path file = dir / "family" / "case.json";
    write(file, b.text);
    const std::string e = loadError(dir);
    CAPTURE(e);
    CHECK(e.starts_with(file.string() + ":" + b.place + ":"));
    CHECK(e.find(b.message) != std::string::npos);
    CHECK(e.find('\n') == std::string::npos);
    // checkSuite reports the same mistake.
    const std::vector<std::string> errors = checkSuite(dir.string());
    REQUIRE(errors.size() == 1);
    CHECK(errors.front() == e);
  }
}

TEST_CASE("a mistake in suite.json is placed at its key in defaults, not at a key of the same name elsewhere", "[suite][errors]") {
  const fs::path dir = freshDir("badmanifest");
  write(dir / "a.json", R"({"zbuf-case": 1, "scene": "random:20"})");
  // "bars" and "edge" appear before the defaults' own, as a note and a bar of a case list.
  write(dir / "suite.json", "{\"zbuf-suite\": 1, \"note\": \"bars\",\n"
                            " \"defaults\": {\"bars\": {\"llvmpipe/z24\": {\"why\": \"edge\",\n"
                            "   \"edge\": \"some\"}}},\n"
                            " \"cases\": [\"a.json\", \"b.json\"]}\n");
  CHECK(loadError(dir).starts_with((dir / "suite.json").string() + ":3:4: bars: llvmpipe/z24: edge: expected a pixel count"));
  write(dir / "suite.json", "{\"zbuf-suite\": 1,\n \"cases\": [\"a.json\",\n  \"b.json\"]}\n");
  CHECK(loadError(dir) == (dir / "suite.json").string() + ":3:3: cases: b.json: no such case file");
}

TEST_CASE("suite.json's defaults apply, a case overrides them, and a manifest keeps its order", "[suite]") {
  const fs::path dir = freshDir("manifest");
  write(dir / "suite.json", R"({"zbuf-suite": 1, "name": "mine",
    "defaults": {"drivers": ["llvmpipe"], "depth_formats": ["z24"],
                 "bars": {"llvmpipe/z24": {"edge": 3, "why": "three edge pixels"}}},
    "cases": ["b.json", "sub/a.json"]})");
  write(dir / "b.json", R"({"zbuf-case": 1, "scene": "random:20", "view": ["--size", "40x30"]})");
  write(dir / "sub/a.json", R"({"zbuf-case": 1, "name": "first/a", "scene": "random:20",
    "drivers": ["softpipe"], "bars": {"softpipe/z24": {"tie": 0}, "candidate": {"edge": "any", "depth": "none"}}})");
  write(dir / "ignored.json", "not even JSON");  // not listed: a manifest's list is the suite
  const Suite s = loadSuite(dir.string());
  CHECK(s.name == "mine");
  REQUIRE(s.cases.size() == 2);
  CHECK(s.cases[0].name == "b");
  CHECK(s.cases[1].name == "first/a");
  CHECK(s.cases[0].drivers == std::vector<std::string>{"llvmpipe"});
  CHECK(s.cases[0].bar("llvmpipe", "z24").tolerances.maxEdge == 3);
  CHECK(s.cases[0].bar("llvmpipe", "z24").tolerances.maxTie == 0);  // the default bar's, kept
  CHECK(s.cases[0].bar("llvmpipe", "z24").rationale == "three edge pixels");
  CHECK(s.cases[1].drivers == std::vector<std::string>{"softpipe"});
  CHECK(s.cases[1].bar("softpipe", "z24").tolerances.maxTie == 0);
  CHECK(s.cases[1].bar("softpipe", "z24").tolerances.depthTolerance == 2.5e-4);
  // A candidate's own bar: any edge pixel, and no depth asked for.
  REQUIRE(s.cases[1].bars.count("candidate"));
  CHECK(std::isinf(s.cases[1].bars.at("candidate").tolerances.depthTolerance));
  // The fields not given: the default candidate bar's.
  CHECK(s.cases[1].bars.at("candidate").tolerances.maxTie == defaultBars().at("candidate").tolerances.maxTie);
  CHECK(s.cases[1].bars.at("candidate").tolerances.depthSlope == 1.0 / 256);
  // Without the list, the folder's cases (in name order), and the broken file is named.
  write(dir / "suite.json", R"({"zbuf-suite": 1})");
  CHECK(loadError(dir).starts_with((dir / "ignored.json").string() + ":1:"));
}

TEST_CASE("a case's weight and visibility come from it or from suite.json's defaults, and a bad one is placed",
          "[suite][grading]") {
  const fs::path dir = freshDir("grading");
  write(dir / "suite.json", R"({"zbuf-suite": 1,
  "defaults": {"weight": 2, "visibility": "after_due_date"}})");
  write(dir / "a.json", R"({"zbuf-case": 1, "scene": "random:20"})");
  write(dir / "b.json", R"({"zbuf-case": 1, "scene": "random:20", "weight": 0.5, "visibility": "hidden"})");
  const Suite s = loadSuite(dir.string());
  REQUIRE(s.cases.size() == 2);
  CHECK(s.cases[0].weight == 2);
  CHECK(s.cases[0].visibility == "after_due_date");
  CHECK(s.cases[1].weight == 0.5);
  CHECK(s.cases[1].visibility == "hidden");
  // Without suite.json: one point, visible.
  fs::remove(dir / "suite.json");
  CHECK(loadSuite(dir.string()).cases[0].weight == 1);
  CHECK(loadSuite(dir.string()).cases[0].visibility == "visible");
  write(dir / "b.json", "{\"zbuf-case\": 1, \"scene\": \"random:20\",\n \"weight\": -1}");
  CHECK(loadError(dir) == (dir / "b.json").string() +
                              ":2:2: weight: expected the points the case is worth, a number of 0 or more, found -1");
  write(dir / "b.json", "{\"zbuf-case\": 1, \"scene\": \"random:20\",\n \"visibility\": \"secret\"}");
  CHECK(loadError(dir) == (dir / "b.json").string() + ":2:2: visibility: expected one of visible, hidden, "
                                                        "after_due_date, after_published, found 'secret'");
}

TEST_CASE("suite add's --bar, --weight and --visibility are written as the case's candidate bar and grading",
          "[suite][grading]") {
  const fs::path dir = freshDir("bar-arguments");
  NewCase nc;
  nc.scene = "random:20";
  nc.bar = {"edge=0", "tie=any", "depth=2", "depth_slope=0.5", "why=the course's fill rule"};
  nc.weight = 3;
  nc.visibility = "hidden";
  writeCaseFile((dir / "a").string(), nc);
  const Suite s = loadSuite(dir.string());
  REQUIRE(s.cases.size() == 1);
  const Tolerances& t = s.cases[0].bars.at("candidate").tolerances;
  CHECK(t.maxEdge == 0);
  CHECK(t.maxTie == std::numeric_limits<std::uint64_t>::max());
  CHECK(t.depthSteps == 2);
  CHECK(t.depthSlope == 0.5);
  CHECK(t.maxGap == defaultBars().at("candidate").tolerances.maxGap);  // not given: the suite's candidate bar
  CHECK(s.cases[0].bars.at("candidate").rationale == "the course's fill rule");
  CHECK(s.cases[0].weight == 3);
  CHECK(s.cases[0].visibility == "hidden");
  // depth=any: depth is not compared at all.
  nc.bar = {"depth=any"};
  writeCaseFile((dir / "a").string(), nc, true);
  CHECK(std::isinf(loadSuite(dir.string()).cases[0].bars.at("candidate").tolerances.depthTolerance));
  // Each mistake names the argument, and no file is written.
  const std::vector<std::pair<std::string, std::string>> wrong{
      {"edge=x", "--bar edge=x: edge: expected a pixel count (0 or more) or any, found 'x'"},
      {"real=-1", "--bar real=-1: real: expected a pixel count (0 or more) or any, found '-1'"},
      {"depth=nan", "--bar depth=nan: depth: expected z24 steps (a number of 0 or more) or any, found 'nan'"},
      {"edge", "--bar edge: expected KEY=VALUE, such as edge=0 or depth=4"},
      {"dpth=1", "--bar dpth=1: unknown key 'dpth' (known: edge, tie, real, gap, depth, depth_slope, edge_subpixels, why)"}};
  for (const auto& [argument, message] : wrong) {
    nc.bar = {argument};
    CHECK_THROWS_WITH(writeCaseFile((dir / "b").string(), nc), message);
    CHECK_FALSE(fs::exists(dir / "b.json"));
  }
  nc.bar = {"depth=1", "depth=2"};
  CHECK_THROWS_WITH(writeCaseFile((dir / "b").string(), nc), "--bar depth=2: depth is given twice");
  nc.bar.clear();
  nc.visibility = "secret";
  CHECK_THROWS_WITH(writeCaseFile((dir / "b").string(), nc), Catch::Contains("--visibility: expected visible"));
  CHECK_FALSE(fs::exists(dir / "b.json"));
}

TEST_CASE("a case written by writeCaseFile draws what the same zbuf render command line draws", "[suite]") {
  const fs::path dir = freshDir("written");
  const std::string scene = std::string(ZBUF_SOURCE_DIR) + "/examples/table.sc";
  const std::string cam = std::string(ZBUF_SOURCE_DIR) + "/examples/table.cam";
  const std::vector<std::string> view{"--size", "200x150", "--rx", "10.5", "--samples", "4", "--frustum", "clip"};
  NewCase nc;
  nc.scene = scene, nc.camera = cam, nc.view = view, nc.note = "the example, turned", nc.tags = {"mine"};
  writeCaseFile((dir / "family" / "turned").string(), nc);
  CHECK_THROWS_WITH(writeCaseFile((dir / "family" / "turned").string(), nc), Catch::Contains("exists already"));
  // Absolute paths stay absolute; relative ones become relative to the case's folder.
  auto text = [](const fs::path& file) {
    std::ifstream in(file);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  CHECK(text(dir / "family" / "turned.json").find("\"scene\": \"" + scene + "\"") != std::string::npos);
  write(dir / "scenes" / "tri.sc", "Composer format 2.1 ascii\n");
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  NewCase local;
  local.scene = "scenes/tri.sc";
  writeCaseFile("family/local", local);
  fs::current_path(cwd);
  CHECK(text(dir / "family" / "local.json").find("\"scene\": \"../scenes/tri.sc\"") != std::string::npos);
  fs::remove(dir / "family" / "local.json");
  const Suite s = loadSuite(dir.string());
  REQUIRE(s.cases.size() == 1);
  CHECK(s.cases[0].name == "family/turned");
  const ConformanceCase c = makeCase(s.cases[0]);

  // The case against the same arguments read as the zbuf command reads them, through CLI11.
  RenderOptions options;
  CLI::App app;
  addRenderOptions(app, options);
  std::vector<std::string> args{scene, "--cam", cam};
  args.insert(args.end(), view.begin(), view.end());
  std::reverse(args.begin(), args.end());  // CLI11 takes a vector last argument first
  app.parse(args);
  const RenderRequest r = prepare(options);
  CHECK(c.soup.positions == r.soup().positions);
  CHECK(c.job.eyeFromWorld == r.job.eyeFromWorld);
  CHECK(c.job.clipFromEye == r.job.clipFromEye);
  CHECK(c.job.frustumMode == FrustumMode::Clip);
  REQUIRE(c.passes.size() == 4);
  for (int k = 0; k < 4; ++k) CHECK(c.passes[k].clipFromEye == r.passes[k].clipFromEye);
}

TEST_CASE("patterns are scenes like any generator, and --projection clip-space puts NDC on the canvas", "[suite][pattern]") {
  registerConformancePatterns();
  CHECK(isGeneratorSpec("pattern:strips"));
  for (const PatternInfo& p : conformancePatterns()) {
    CAPTURE(p.name);
    const Scene s = generateScene("pattern:" + p.name);
    REQUIRE(s.objects.size() == 1);
    CHECK(std::get<PolySet>(s.objects[0].shape).polygonCount() > 0);
  }
  CHECK_THROWS_WITH(generateScene("pattern:strips", 10), Catch::Contains("--max-triangles"));
  ViewParams v;
  v.width = 256, v.height = 192;
  v.projection.kind = Projection::ClipSpace;
  v.rx = 30;  // the sliders do not apply
  const ViewMatrices m = makeViewMatrices(v, std::nullopt);
  CHECK(m.eyeFromWorld == glm::dmat4(1.0));
  CHECK(m.clipFromEye == glm::dmat4(1.0));
  const ViewMatrices shifted = makeViewMatrices(v, std::nullopt, {0.5, -0.25});
  CHECK(shifted.clipFromEye[3][0] == 2 * 0.5 / 256);
  CHECK(shifted.clipFromEye[3][1] == -2 * 0.25 / 192);
}

TEST_CASE("a case's keyframe file is written relative to the case and read from the case's folder",
          "[suite][animation]") {
  const fs::path dir = freshDir("keyed");
  write(dir / "scenes" / "keys.json",
        R"({"zbuf-keys": 1, "objects": [{"object": "*", "spin": [{"frame": 0, "value": 0}, {"frame": 4, "value": 40}]}]})");
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  NewCase nc;
  nc.scene = "random:200:seed=3";
  nc.view = {"--size", "64x48", "--samples", "4", "--keys", "scenes/keys.json", "--frame", "2", "--shutter", "1"};
  writeCaseFile("family/spun", nc);
  fs::current_path(cwd);
  std::ifstream in(dir / "family" / "spun.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text.find("\"../scenes/keys.json\"") != std::string::npos);
  // Loaded from elsewhere, the case still finds its keys, and its passes move.
  const Suite s = loadSuite(dir.string());
  REQUIRE(s.cases.size() == 1);
  const ConformanceCase c = makeCase(s.cases[0]);
  REQUIRE(c.passes.size() == 4);
  for (const RenderJob& pass : c.passes) {
    CHECK(pass.time >= 2);
    CHECK(pass.time < 3);
    REQUIRE(pass.motion);
    CHECK(passSoup(pass, c.soup)->positions != c.soup.positions);
  }
  // A keyframe file that names what the scene lacks is the case's mistake, placed at its view.
  write(dir / "scenes" / "keys.json",
        R"({"zbuf-keys": 1, "objects": [{"object": "ball", "spin": [{"frame": 0, "value": 0}]}]})");
  try {
    makeCase(loadSuite(dir.string()).cases[0]);
    FAIL("no error");
  } catch (const SuiteError& e) {
    CHECK_THAT(e.what(), Catch::Contains("view: ") && Catch::Contains("keys.json:1:41: object 'ball' is not in the scene"));
  }
}

TEST_CASE("every bundled case draws the same picture, depth and counts with its corners shared and apart",
          "[suite][shared][render]") {
  // What zbuf conform proves of the soup as loaded holds for both forms.
  const Suite s = loadSuite(bundledSuitePath(ZBUF_SOURCE_DIR));
  std::size_t sharedAsLoaded = 0;
  for (const SuiteCase& sc : s.cases) {
    CAPTURE(sc.name);
    const ConformanceCase c = makeCase(sc);
    sharedAsLoaded += c.soup.hasSharedCorners();
    TriangleSoup shared = c.soup, apart = c.soup;
    shared.shareCorners(1.0);
    apart.unshareCorners();
    const std::vector<RenderJob> passes = c.passes.empty() ? std::vector<RenderJob>{c.job} : c.passes;
    const std::vector<std::uint32_t> colors =
        renderColors(c.soup, c.colorMode, c.job.shading);
    const RenderResult a = renderSoftware(apart, colors, passes), b = renderSoftware(shared, colors, passes);
    CHECK(a.rgb == b.rgb);
    CHECK(a.depth == b.depth);
    CHECK(a.depthZ24 == b.depthZ24);
    CHECK(a.counts == b.counts);
  }
  CHECK(sharedAsLoaded > 5);  // the meshes among them were shared by triangulate() already
}
