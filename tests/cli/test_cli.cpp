// The CLI as a user drives it: run `zbuf render`, read the picture back, check the counts
// in the JSON, and check that bad input is one line on stderr and exit status 2.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "renderer/io/image_io.h"
#include "renderer/io/machine_info.h"
#include "renderer/io/module_loader.h"
#include "tests/support/run_zbuf.h"

namespace fs = std::filesystem;

using zbuf::test::outDir;
using zbuf::test::Run;
using zbuf::test::runZbuf;

TEST_CASE("zbuf render writes the picture, the depth and a JSON result whose counts add up", "[cli]") {
  const fs::path dir = outDir();
  const std::string png = (dir / "c.png").string(), exr = (dir / "d.exr").string(),
                    vis = (dir / "v.png").string(), json = (dir / "r.json").string();
  fs::remove(png), fs::remove(json);
  const Run r = runZbuf("render random:2000:seed=3 --size 160x120 -o '" + png + "' --depth '" + exr +
                     "' --depth-vis '" + vis + "' --json '" + json + "' --repeat 3");
  REQUIRE(r.status == 0);
  int w = 0, h = 0;
  const std::vector<std::uint8_t> rgb = zbuf::readRgb8(png, w, h);
  CHECK(w == 160);
  CHECK(h == 120);
  std::ifstream in(json);
  const nlohmann::json doc = nlohmann::json::parse(in);
  const auto& c = doc["counts"];
  CHECK(c["input"] == 2000);
  CHECK(c["degenerate_3d"].get<int>() + c["outside"].get<int>() + c["backfacing"].get<int>() +
            c["degenerate_2d"].get<int>() + c["rasterized"].get<int>() == 2000);
  CHECK(doc["modelview"].size() == 16);
  CHECK(doc["projection"].size() == 16);
  CHECK(doc["view"]["projection"]["kind"] == "perspective");
  CHECK(doc["redraw_ms"]["all"].size() == 3);
  CHECK(doc["redraw_ms"]["first"] == doc["redraw_ms"]["all"][0]);
  CHECK(doc["prepare_ms"].get<double>() >= 0);
  // Every written fragment of the last pixel to be written is on screen: count the
  // coloured pixels and compare with what the depth image says was covered.
  std::size_t coloured = 0;
  for (std::size_t i = 0; i < rgb.size(); i += 3) coloured += (rgb[i] | rgb[i + 1] | rgb[i + 2]) != 0;
  const zbuf::Image depth = zbuf::readImage(exr);
  std::size_t covered = 0;
  for (float z : depth.pixels) covered += z < 1.0f;
  CHECK(coloured == covered);
  CHECK(coloured > 1000);
  CHECK(coloured <= c["fragments_written"].get<std::size_t>());
}

TEST_CASE("zbuf render --json names the projection and its parameters beside P's matrix", "[cli][projection]") {
  const std::string json = (outDir() / "oblique.json").string();
  REQUIRE(runZbuf("render random:200:seed=3 --size 64x48 --projection oblique --oblique 0.7,30 --face zy -q --json '" +
                  json + "'")
              .status == 0);
  std::ifstream in(json);
  const nlohmann::json doc = nlohmann::json::parse(in);
  CHECK(doc["projection"].size() == 16);
  const auto& q = doc["view"]["projection"];
  CHECK(q["kind"] == "oblique");
  CHECK(q["length"] == 0.7);
  CHECK(q["phi"] == 30.0);
  CHECK(q["face"] == "zy");
}

TEST_CASE("bad options and values exit with status 2 and one line naming the problem", "[cli][errors]") {
  struct Case {
    const char* args;
    const char* message;
  };
  const Case cases[] = {
      {"render random:10 --d1 1 --d2 5", "d2 must be less than 2*d1"},
      {"render random:10 --fov 180", "fov must be between 0 and 180"},
      {"render random:10 --size 100", "--size: expected WIDTHxHEIGHT"},
      {"render random:10 --colors blue", "--colors: expected random, id, material or shaded"},
      {"render teapot:4 --colors shaded --light 0,0,0", "--light: expected a direction X,Y,Z that is not zero"},
      {"render teapot:4 --light 1,2", "--light: expected a direction X,Y,Z"},
      {"render torus:1,2,8x8", "the tube radius r must be less than R"},
      {"render terrain:depth=12", "makes 33554432 triangles, more than the budget"},
      {"generate examples/table.sc -o x.sc", "is not a generator"},
      {"generate teapot:4", "--output is required"},
      {"render random:10 --depth-format z16", "--depth-format: expected z24 or f32"},
      {"render random:10 --shading phong", "--shading: expected flat or smooth, found 'phong'"},
      {"render random:10 --repeat 0", "--repeat"},
      {"render random:10 --samples 0", "--samples: expected 1 to 256"},
      {"render random:10 --samples 300", "--samples: expected 1 to 256"},
      {"render random:ten", "expected a triangle count"},
      {"render /no/such/scene.sc", "/no/such/scene.sc: no such file"},
      {"render random:10 --no-such-option", "--no-such-option"},
      {"render random:10 --depth d.png", "--depth: d.png: depth is float window z and needs .exr or .tif"},
      {"render random:10 -o /no/such/folder/c.png", "-o: /no/such/folder/c.png: the folder /no/such/folder does not exist"},
      {"render random:10 --json /no/such/folder/r.json", "the folder /no/such/folder does not exist"},
      {"render", "SCENE"},
      {"frobnicate", "frobnicate"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.args);
    const Run r = runZbuf(c.args);
    CHECK(r.status == 2);
    CHECK(r.err.find(c.message) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
}

TEST_CASE("zbuf info on a file with a node tree says how many nodes and points at zbuf tree", "[cli][hierarchy]") {
  const std::string examples = std::string(ZBUF_SOURCE_DIR) + "/examples/";
  const std::filesystem::path out = outDir() / ("info-" + std::to_string(::getpid()) + ".txt");
  const std::string lines[][2] = {
      {examples + "arm.gltf", "hierarchy: 8 nodes, 6 levels below the root (zbuf tree " + examples + "arm.gltf prints it)\n"},
      {"arm:", "hierarchy: 8 nodes, 6 levels below the root (zbuf tree arm: prints it)\n"},
  };
  for (const auto& [source, line] : lines) {
    CAPTURE(source);
    REQUIRE(runZbuf("info " + source, out.string()).status == 0);
    std::ifstream in(out);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(text.find(line) != std::string::npos);
  }
  // A flat Composer file has no tree to point at.
  REQUIRE(runZbuf("info " + examples + "table.sc", out.string()).status == 0);
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text.find("hierarchy:") == std::string::npos);
  std::filesystem::remove(out);
}

TEST_CASE("zbuf generate writes a primitive as a Composer file that renders as the same picture", "[cli][primitives]") {
  const fs::path dir = outDir();
  const std::string sc = (dir / "torus.sc").string(), a = (dir / "gen-a.png").string(),
                    b = (dir / "gen-b.png").string();
  fs::remove(sc);
  REQUIRE(runZbuf("generate torus:1,0.3,32x16 -o '" + sc + "'").status == 0);
  std::ifstream in(sc);
  std::stringstream text;
  text << in.rdbuf();
  CHECK(text.str().starts_with("Composer format 2.1 ascii"));
  CHECK(text.str().find("directional_light") != std::string::npos);  // the shaded mode's light goes with it
  // The same triangles in the same order, so the same colours and the same picture, shaded too.
  const std::string view = " --size 120x90 --rx -40 --colors shaded -o ";
  REQUIRE(runZbuf("render torus:1,0.3,32x16" + view + "'" + a + "'").status == 0);
  REQUIRE(runZbuf("render '" + sc + "'" + view + "'" + b + "'").status == 0);
  int w = 0, h = 0;
  const std::vector<std::uint8_t> fromSpec = zbuf::readRgb8(a, w, h), fromFile = zbuf::readRgb8(b, w, h);
  CHECK(fromSpec == fromFile);
  std::size_t lit = 0;
  for (std::size_t i = 0; i < fromSpec.size(); i += 3) lit += (fromSpec[i] | fromSpec[i + 1] | fromSpec[i + 2]) != 0;
  CHECK(lit > 1000);
  // A patch file renders directly; a broken one names its place.
  CHECK(runZbuf("render '" + std::string(ZBUF_SOURCE_DIR) + "/examples/teapot.bpt' --size 64x48").status == 0);
  const std::string bad = (dir / "bad.bpt").string();
  std::ofstream(bad) << "1\n1 2 3\n";
  const Run r = runZbuf("render '" + bad + "'");
  CHECK(r.status == 2);
  CHECK(r.err.find("bad.bpt:3:1: expected control point index 4 of 16 of patch 1") != std::string::npos);
}

TEST_CASE("hostile files and budgets exit with status 2 and one line that names the file", "[cli][errors][limits]") {
  const fs::path dir = outDir();
  const std::string examples = std::string(ZBUF_SOURCE_DIR) + "/examples/";
  std::ifstream camIn(examples + "table.cam");
  std::stringstream cam;
  cam << camIn.rdbuf();
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = cam.str();
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  std::ofstream(dir / "negative.cam") << replaced("focalDistance 9.6566", "focalDistance -2");
  std::ofstream(dir / "zero-fov.cam") << replaced("verticalFOV 0.785398", "verticalFOV 0");
  std::ofstream(dir / "control.sc") << "Composer format 2.1 ascii\ncamera \x1b]0;title\x07 {\n";
  std::ofstream(dir / "spheres.sc") << "Composer format 2.1 ascii\nsphere { name NULL numMaterials 0 origin 0 0 0 "
                                       "radius 1 xaxis 1 0 0 xlength 1 yaxis 0 1 0 ylength 1 zaxis 0 0 1 zlength 1 }\n";
  const std::string d = std::string("'").append(dir.string()).append("/");
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"render " + examples + "table.sc --cam " + d + "negative.cam'", "negative.cam: the camera's focalDistance is -2"},
      {"render " + examples + "table.sc --cam " + d + "zero-fov.cam'", "zero-fov.cam: the camera's verticalFOV is 0"},
      {"info " + d + "control.sc'", "control.sc:2:8: expected '{', found '\\x1b]0;title\\x07'"},
      {"info " + examples + "table.sc --binary-layout foo", "--binary-layout: expected be32"},
      {"convert " + examples + "table.sc " + d + "t.bin' --binary-layout foo", "--binary-layout: expected be32"},
      {"info random:20000000", "more than the budget of 10000000 triangles (--max-triangles raises it)"},
      {"render " + d + "spheres.sc' --sphere-res 100000x100000", "spheres.sc: the scene makes 19999800000 triangles"},
      {"info /dev/zero", "/dev/zero:1:1: not a Composer file"},
      {"info " + d + "control.sc' --max-file-mb 0", "--max-file-mb"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.args);
    const Run r = runZbuf(c.args);
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains(c.message));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(std::none_of(r.err.begin(), r.err.end() - 1, [](char ch) { return (unsigned char)ch < 0x20; }));
  }
  // A scene through a pipe: the format probe must not eat the header.
  CHECK(runZbuf("info /dev/stdin < " + examples + "table.sc").status == 0);
  CHECK(runZbuf("render /dev/stdin -o " + d + "pipe.png' < " + examples + "table.sc").status == 0);
  CHECK(runZbuf("info " + d + "spheres.sc' --max-triangles 100").err.find("makes 960 triangles") != std::string::npos);
  CHECK(runZbuf("info " + d + "spheres.sc' --max-triangles 960").status == 0);
}

TEST_CASE("every output file is the same bytes on every run and for every thread count", "[cli][determinism]") {
  const fs::path dir = outDir() / "determinism";
  fs::create_directories(dir);
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::string example = std::string(ZBUF_SOURCE_DIR) + "/examples/table.sc";
  const char* names[] = {"c.png", "d.exr", "d.tif", "v.png", "s.sc", "s.bin"};
  std::vector<std::string> first;
  for (const char* threads : {"1", "2", "0", "2"}) {
    CAPTURE(threads);
    const std::string o = dir.string() + "/";
    REQUIRE(runZbuf("render random:3000:seed=9 --size 200x150 --samples 4 --threads " + std::string(threads) + " -o " +
                    o + "c.png --depth " + o + "d.exr --depth-vis " + o + "v.png --json " + o + "r.json")
                .status == 0);
    REQUIRE(runZbuf("render random:3000:seed=9 --size 200x150 --samples 4 --threads " + std::string(threads) +
                    " --depth " + o + "d.tif")
                .status == 0);
    REQUIRE(runZbuf("convert " + example + " " + o + "s.bin").status == 0);
    REQUIRE(runZbuf("convert " + o + "s.bin " + o + "s.sc").status == 0);
    std::vector<std::string> now;
    for (const char* n : names) now.push_back(slurp(dir / n));
    // The JSON result holds the measured redraw and preparing times by design; everything else
    // in it is fixed.
    nlohmann::json j = nlohmann::json::parse(slurp(dir / "r.json"));
    j.erase("redraw_ms");
    j.erase("prepare_ms");
    now.push_back(j.dump());
    if (first.empty()) {
      first = now;
      for (const std::string& bytes : first) CHECK_FALSE(bytes.empty());
      continue;
    }
    for (std::size_t i = 0; i < now.size(); ++i) {
      CAPTURE(i < std::size(names) ? names[i] : "r.json");
      CHECK(now[i] == first[i]);
    }
  }
  CHECK(first[1].find("DateTime") == std::string::npos);  // no wall-clock time in the EXR header
}

TEST_CASE("a render over a second shows its passes on a terminal and nothing in a pipe", "[cli][progress]") {
  // script(1) gives zbuf a terminal; a plain run gives it a file.
  const fs::path dir = outDir();
  const std::string log = (dir / "progress.txt").string();
  const std::string render = std::string("'") + ZBUF_EXE + "' render random:2000 --size 1920x1080 --samples 256 -o '" +
                             (dir / "p.png").string() + "'";
  const std::string cmd = "script -qfec \"" + render + "\" /dev/null > '" + log + "' 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  CHECK_THAT(ss.str(), Catch::Contains("/256, ") && Catch::Contains("s left"));
  const Run plain = runZbuf("render random:2000 --size 1920x1080 --samples 256");
  CHECK(plain.status == 0);
  CHECK(plain.err.find("s left") == std::string::npos);
}

TEST_CASE("zbuf render draws the example scene through its camera file", "[cli][composer]") {
  const fs::path dir = outDir();
  const std::string json = (dir / "table.json").string(), png = (dir / "table.png").string();
  const std::string scene = std::string(ZBUF_SOURCE_DIR) + "/examples/table.sc";
  const std::string cam = std::string(ZBUF_SOURCE_DIR) + "/examples/table.cam";
  REQUIRE(runZbuf("render '" + scene + "' --cam '" + cam + "' -o '" + png + "' --json '" + json + "'").status == 0);
  std::ifstream in(json);
  const nlohmann::json doc = nlohmann::json::parse(in);
  CHECK(doc["view"]["camera"] == true);
  CHECK(doc["view"]["d1"].get<double>() == Approx(9.6566));  // the .cam's focal distance, not the .sc's 10
  CHECK(doc["counts"]["input"] == 1012);
  CHECK(doc["counts"]["outside"] == 0);
  CHECK(doc["counts"]["rasterized"].get<int>() > 400);
}

TEST_CASE("zbuf convert turns ASCII to binary and back exactly, and zbuf info reads both", "[cli][composer]") {
  const fs::path dir = outDir();
  const std::string scene = std::string(ZBUF_SOURCE_DIR) + "/examples/table.sc";
  const std::string bin = (dir / "table.scb").string(), back = (dir / "table-back.sc").string(),
                    direct = (dir / "table-direct.sc").string();
  REQUIRE(runZbuf("convert '" + scene + "' '" + bin + "' --layout be32").status == 0);
  REQUIRE(runZbuf("convert '" + bin + "' '" + back + "'").status == 0);
  REQUIRE(runZbuf("convert '" + scene + "' '" + direct + "' --to ascii").status == 0);
  auto text = [](const std::string& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  };
  CHECK(text(bin).starts_with("Composer format 2.1 binary\n"));
  CHECK(text(back) == text(direct));
  CHECK(runZbuf("info '" + bin + "'").status == 0);
  const Run bad = runZbuf("info '" + std::string(ZBUF_SOURCE_DIR) + "/tests/data/composer/bad/too-few-polys.sc'");
  CHECK(bad.status == 2);
  CHECK(bad.err.find("too-few-polys.sc:31:1: expected 'poly', found '}'") != std::string::npos);
}

TEST_CASE("zbuf render --samples averages shifted passes and --progressive writes each stage", "[cli][samples]") {
  const fs::path dir = outDir() / "progressive";
  fs::remove_all(dir);
  const std::string json = (outDir() / "samples.json").string();
  REQUIRE(runZbuf("render sphere:16x8 --size 80x60 --samples 8 --progressive '" + dir.string() + "' --json '" + json + "'").status == 0);
  for (int k = 1; k <= 8; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "pass-%03d.png", k);
    CHECK(fs::exists(dir / name));
  }
  CHECK_FALSE(fs::exists(dir / "pass-009.png"));
  std::ifstream in(json);
  const nlohmann::json doc = nlohmann::json::parse(in);
  CHECK(doc["samples"] == 8);
  CHECK(doc["sample_offsets"].size() == 8);
  CHECK(doc["pass_counts"].size() == 8);
  CHECK(doc["counts"]["input"] == 8 * 16 * 7 * 2);  // summed over the passes
}

TEST_CASE("zbuf compare exits 0 for the same picture, 1 for a different one, 2 for a missing file", "[cli][compare]") {
  const fs::path dir = outDir();
  const std::string a = (dir / "cmp-a.png").string(), b = (dir / "cmp-b.png").string(), mask = (dir / "cmp-mask.png").string();
  REQUIRE(runZbuf("render random:300:seed=1 --size 64x48 -o '" + a + "'").status == 0);
  REQUIRE(runZbuf("render random:300:seed=1 --size 64x48 --tx 0.01 -o '" + b + "'").status == 0);
  CHECK(runZbuf("compare '" + a + "' '" + a + "'").status == 0);
  CHECK(runZbuf("compare '" + a + "' '" + b + "' --mask '" + mask + "'").status == 1);
  CHECK(fs::exists(mask));
  CHECK(runZbuf("compare '" + a + "' '" + b + "' --failpercent 100").status == 0);
  const Run missing = runZbuf("compare '" + a + "' /no/such.png");
  CHECK(missing.status == 2);
  CHECK(missing.err.find("/no/such.png") != std::string::npos);
}

#ifdef ZBUF_HAVE_REFERENCE
TEST_CASE("zbuf conform runs a filtered shard, writes the report and JUnit, and merges shards", "[cli][conformance]") {
  const fs::path dir = outDir() / "conform";
  fs::remove_all(dir);
  const std::string s1 = (dir / "s1").string(), s2 = (dir / "s2").string(), merged = (dir / "merged").string();
  const std::string junit = (dir / "junit.xml").string();
  REQUIRE(runZbuf("conform --filter 'degenerate/*' --shard 1/2 --out '" + s1 + "' --junit '" + junit + "'").status == 0);
  REQUIRE(runZbuf("conform --filter 'degenerate/*' --shard 2/2 --out '" + s2 + "'").status == 0);
  REQUIRE(runZbuf("conform --merge '" + s1 + "' '" + s2 + "' --out '" + merged + "'").status == 0);
  std::ifstream html(fs::path(merged) / "index.html");
  std::stringstream text;
  text << html.rdbuf();
  for (const char* name : {"degenerate/zero-area-3d", "degenerate/edge-on", "degenerate/subpixel"})
    CHECK(text.str().find(name) != std::string::npos);
  std::ifstream xml(junit);
  std::stringstream x;
  x << xml.rdbuf();
  CHECK(x.str().find("<testsuite name=\"degenerate\"") != std::string::npos);
  CHECK(x.str().find("failures=\"0\"") != std::string::npos);
  const Run none = runZbuf("conform --filter 'no-such/*' --out '" + (dir / "none").string() + "'");
  CHECK(none.status == 1);
  // Shards count from 1; a shard the filter's three cases do not reach is valid and empty, and
  // the four merge into all three cases.
  std::string parts;
  for (int k = 1; k <= 4; ++k) {
    std::string name(1, 'q');  // appended: gcc 12's -Wrestrict misreads "q" + std::to_string(k)
    name += std::to_string(k);
    const std::string part = (dir / name).string(), log = part + ".txt";
    const Run r = runZbuf("conform --filter 'degenerate/*' --shard " + std::to_string(k) + "/4 --out '" + part + "'", log);
    CHECK(r.status == 0);
    parts += " '" + part + "'";
    if (k == 4) {
      std::ifstream in(log);
      std::stringstream t;
      t << in.rdbuf();
      CHECK(t.str().find("note: shard 4/4 holds none of the 3 cases that match: nothing to run") != std::string::npos);
    }
  }
  const std::string quarters = (dir / "quarters").string(), quartersLog = quarters + ".txt";
  CHECK(runZbuf("conform --merge" + parts + " --out '" + quarters + "'", quartersLog).status == 0);
  std::ifstream q(quartersLog);
  std::stringstream qt;
  qt << q.rdbuf();
  CHECK(qt.str().find("12 passed, 0 failed") != std::string::npos);  // 3 cases x 2 drivers x 2 depth formats
}
#endif

TEST_CASE("zbuf --help and zbuf render --help explain the options and exit 0", "[cli]") {
  CHECK(runZbuf("--help").status == 0);
  CHECK(runZbuf("render --help").status == 0);
}

TEST_CASE("zbuf bench prints and writes each workload's first redraw and where its time went", "[cli][bench]") {
  const std::string json = (outDir() / "bench.json").string(), table = (outDir() / "bench.txt").string();
  const Run r = runZbuf("bench --workload W1 --workload W5 --frames 2 --warmup 0 --json '" + json + "'", table);
  REQUIRE(r.status == 0);
  std::ifstream tableIn(table);
  std::stringstream printed;
  printed << tableIn.rdbuf();
  CHECK(printed.str().find("first ms") != std::string::npos);
  CHECK(printed.str().find("frustum    vertex     setup    raster   resolve") != std::string::npos);
  std::ifstream in(json);
  const nlohmann::json doc = nlohmann::json::parse(in);
  REQUIRE(doc["workloads"].size() == 2);
  for (const auto& w : doc["workloads"]) {
    CAPTURE(w["name"]);
    CHECK(w["first_ms"].get<double>() > 0);
    CHECK(w["prepare_ms"].get<double>() > 0);
    double sum = 0;
    for (const char* stage : {"clear", "frustum", "vertex", "setup", "raster", "resolve"}) {
      CHECK(w["stages_ms"][stage].get<double>() >= 0);
      sum += w["stages_ms"][stage].get<double>();
    }
    CHECK(w["stages_ms"]["raster"].get<double>() > 0);
    CHECK(sum <= w["median_ms"].get<double>() * 2);  // a mean beside a median, of the same redraws
  }
  CHECK(doc["workloads"][1]["stages_ms"]["frustum"].get<double>() > 0);  // W5 has 8 passes
}

TEST_CASE("zbuf bench --scene --samples times a scene of one's own with that many passes, and refuses a count out of range",
          "[cli][bench]") {
  const std::string json = (outDir() / "bench-scene-samples.json").string();
  REQUIRE(runZbuf("bench --scene sphere:20x11 --size 64x48 --samples 4 --frames 2 --warmup 0 --json '" + json + "'")
              .status == 0);
  std::ifstream in(json);
  const nlohmann::json doc = nlohmann::json::parse(in);
  REQUIRE(doc["workloads"].size() == 1);
  const nlohmann::json& w = doc["workloads"][0];
  CHECK(w["name"] == "S1");
  CHECK(w["samples"] == 4);
  CHECK(w["width"] == 64);
  CHECK(w["stages_ms"]["frustum"].get<double>() > 0);  // several passes: the frustum rule judged for all
  for (const char* bad : {"0", "257"}) {
    CAPTURE(bad);
    const Run r = runZbuf(std::string("bench --scene sphere:20x11 --samples ") + bad);
    CHECK(r.status == 2);
    CHECK(r.err == std::string("zbuf: --samples: expected 1 to 256, found ") + bad + "\n");
  }
}

TEST_CASE("zbuf bench --between runs other work on every core between the redraws, says which, and refuses "
          "a name it does not know or a run it cannot mean",
          "[cli][bench]") {
  for (const char* between : {"nothing", "caches", "branches"}) {
    CAPTURE(between);
    const std::string json = (outDir() / (std::string("bench-between-") + between + ".json")).string();
    const std::string table = (outDir() / (std::string("bench-between-") + between + ".txt")).string();
    const Run r = runZbuf(std::string("bench --workload W2 --frames 2 --warmup 1 --between ") + between + " --json '" +
                              json + "'",
                          table);
    REQUIRE(r.status == 0);
    std::ifstream tableIn(table);
    std::stringstream printed;
    printed << tableIn.rdbuf();
    CHECK(printed.str().find(std::string("between redraws: ") + between + " (") != std::string::npos);
    std::ifstream in(json);
    const nlohmann::json doc = nlohmann::json::parse(in);
    CHECK(doc["between"] == between);
    REQUIRE(doc["workloads"].size() == 1);
    CHECK(doc["workloads"][0]["median_ms"].get<double>() > 0);
  }
  const Run unknown = runZbuf("bench --workload W2 --frames 1 --between sideways");
  CHECK(unknown.status == 2);
  CHECK(unknown.err == "zbuf: --between: expected nothing, caches or branches, found sideways\n");
  const Run edit = runZbuf("bench --edit --between caches");
  CHECK(edit.status == 2);
  CHECK(edit.err == "zbuf: --between: not with --edit\n");
  // With --reference llvmpipe's frame is what comes between (or, built without OSMesa, the
  // option itself is refused): never both.
  CHECK(runZbuf("bench --workload W2 --frames 1 --between branches --reference").status == 2);
}

TEST_CASE("zbuf bench names the processor, its family, the instruction sets the kernels use and the clock source",
          "[cli][bench][machine]") {
  const std::string json = (outDir() / "bench-machine.json").string(), table = (outDir() / "bench-machine.txt").string();
  REQUIRE(runZbuf("bench --workload W2 --frames 1 --warmup 0 --json '" + json + "'", table).status == 0);
  std::ifstream tableIn(table);
  std::stringstream printed;
  printed << tableIn.rdbuf();
  std::ifstream in(json);
  const nlohmann::json machine = nlohmann::json::parse(in)["machine"];
  // What /proc/cpuinfo and sysfs say, read here by other means than machine_info.cpp's.
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string all((std::istreambuf_iterator<char>(cpuinfo)), std::istreambuf_iterator<char>());
  const std::string first = all.substr(0, all.find("\n\n"));
  const auto value = [&](const std::string& key) {
    const std::size_t at = first.find("\n" + key + "\t");
    if (at == std::string::npos) return std::string();
    const std::size_t colon = first.find(": ", at);
    return first.substr(colon + 2, first.find('\n', colon) - colon - 2);
  };
  CHECK(machine["cpu"] == value("model name"));
  if (!value("cpu family").empty()) {
    CHECK(machine["family"] == std::stoi(value("cpu family")));
    CHECK(machine["model"] == std::stoi(value("model")));
  }
  std::string flags = " ";  // appended, not " " + ... + " ": gcc 12 warns falsely (-Wrestrict) on the chain
  flags.append(value("flags")).append(" ");
  for (const char* feature : zbuf::kFeatures) {
    CAPTURE(feature);
    const bool listed = std::find(machine["features"].begin(), machine["features"].end(), feature) != machine["features"].end();
    CHECK(listed == (flags.find(std::string(" ") + feature + " ") != std::string::npos));
  }
  std::ifstream clock("/sys/devices/system/clocksource/clocksource0/current_clocksource");
  std::string source;
  std::getline(clock, source);
  CHECK(machine["clock_source"] == source);
  CHECK(printed.str().find("cpu: ") != std::string::npos);
  CHECK(printed.str().find("clock source " + (source.empty() ? std::string("unknown") : source)) != std::string::npos);
}

#ifndef ZBUF_LINK_MODULES  // a sanitizer build links the modules in; CTest reports this test skipped there
TEST_CASE("zbuf starts without image libraries, Mesa or LLVM, loads libpng and OpenEXR for PNG and EXR, and OpenImageIO only for other formats", "[cli][startup]") {
  // The dynamic loader's list of what the program needs at start (ldd's way).
  const std::string listed = (outDir() / "needed.txt").string();
  REQUIRE(std::system(("LD_TRACE_LOADED_OBJECTS=1 '" + std::string(ZBUF_EXE) + "' > '" + listed + "'").c_str()) == 0);
  std::ifstream in(listed);
  std::stringstream needed;
  needed << in.rdbuf();
  CHECK(needed.str().find("libc.so") != std::string::npos);
  for (const char* heavy : {"OpenImageIO", "OpenEXR", "libpng", "OSMesa", "LLVM", "GLU"}) {
    CAPTURE(heavy);
    CHECK(needed.str().find(heavy) == std::string::npos);
  }
  // With the modules out of reach, what needs neither still works...
  const std::string noModules = "ZBUF_MODULE_DIR=/nonexistent ";
  const std::string example = std::string(ZBUF_SOURCE_DIR) + "/examples/table.sc";
  const std::string exe = std::string("'") + ZBUF_EXE + "' ";
  CHECK(std::system((noModules + exe + "--help > /dev/null").c_str()) == 0);
  CHECK(std::system((noModules + exe + "info '" + example + "' > /dev/null").c_str()) == 0);
  CHECK(std::system((noModules + exe + "render '" + example + "' --repeat 2 > /dev/null").c_str()) == 0);
  // ...and what needs one says which file could not be written and why, with exit status 2.
  const std::string err = (outDir() / "no-module.txt").string();
  const std::string png = (outDir() / "no-module.png").string();
  auto slurp = [](const std::string& path) {
    std::ifstream f(path);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  };
  int raw = std::system((noModules + exe + "render '" + example + "' -o '" + png + "' 2> '" + err + "'").c_str());
  CHECK(WEXITSTATUS(raw) == 2);
  CHECK(slurp(err) == "zbuf: " + png + ": cannot read or write images: libzbuf-pngexr.so was not found: looked for "
                          "/nonexistent/libzbuf-pngexr.so (absent); set ZBUF_MODULE_DIR or reinstall zbuf\n");
  // PNG and EXR, written and read, need only libzbuf-pngexr.so; another format needs
  // libzbuf-imageio.so (OpenImageIO), and says so.
  const std::filesystem::path onlyPngExr = outDir() / "only-pngexr-modules";
  std::filesystem::create_directories(onlyPngExr);
  std::filesystem::remove(onlyPngExr / "libzbuf-pngexr.so");
  std::filesystem::create_symlink(std::filesystem::path(zbuf::moduleDirectory("libzbuf-pngexr.so")) / "libzbuf-pngexr.so",
                                  onlyPngExr / "libzbuf-pngexr.so");
  const std::string pngExrOnly = "ZBUF_MODULE_DIR='" + onlyPngExr.string() + "' ";
  const std::string a = (outDir() / "pngexr-only.png").string(), z = (outDir() / "pngexr-only.exr").string();
  CHECK(std::system((pngExrOnly + exe + "render '" + example + "' -o '" + a + "' --depth '" + z + "' > /dev/null").c_str()) == 0);
  CHECK(std::system((pngExrOnly + exe + "compare '" + a + "' '" + a + "' --depth-a '" + z + "' --depth-b '" + z +
                     "' > /dev/null").c_str()) == 0);
  const std::string tif = (outDir() / "pngexr-only.tif").string();
  raw = std::system((pngExrOnly + exe + "render '" + example + "' -o '" + tif + "' 2> '" + err + "'").c_str());
  CHECK(WEXITSTATUS(raw) == 2);
  CHECK(slurp(err).find(tif + ": cannot read or write images: libzbuf-imageio.so was not found") != std::string::npos);
#ifdef ZBUF_HAVE_REFERENCE
  raw = std::system((noModules + exe + "reference '" + example + "' 2> '" + err + "'").c_str());
  CHECK(WEXITSTATUS(raw) == 2);
  CHECK(slurp(err).find("the OpenGL reference (OSMesa) cannot be loaded: libzbuf-reference.so was not found") !=
        std::string::npos);
#endif
}
#endif

TEST_CASE("zbuf bench --edit times drag and dab steps that patch the scene, and a rebuild beside them",
          "[cli][bench][editing]") {
  const std::string json = (outDir() / "bench-edit.json").string(), table = (outDir() / "bench-edit.txt").string();
  const Run r = runZbuf("bench --edit --scene grid:20x20 --frames 3 --warmup 1 --size 64x64 --json '" + json + "'", table);
  REQUIRE(r.status == 0);
  std::ifstream tableIn(table);
  std::stringstream printed;
  printed << tableIn.rdbuf();
  CHECK(printed.str().find("rebuild ms") != std::string::npos);
  CHECK(printed.str().find("machine: ") != std::string::npos);
  std::ifstream in(json);
  const nlohmann::json doc = nlohmann::json::parse(in);
  REQUIRE(doc["scenes"].size() == 1);
  const nlohmann::json& scene = doc["scenes"][0];
  CHECK(scene["triangles"] == 800);
  REQUIRE(scene["steps"].size() == 2);
  CHECK(scene["steps"][0]["kind"] == "drag");
  CHECK(scene["steps"][0]["vertices"] == 6);  // the grid's centre, a corner of six triangles
  CHECK(scene["steps"][1]["kind"] == "dab");
  CHECK(scene["steps"][1]["vertices"].get<double>() > 0);
  for (const auto& step : scene["steps"]) CHECK(step["median_ms"].get<double>() > 0);
  CHECK(scene["rebuild_ms"].get<double>() > 0);
  // The rebuilds are the first scene's and the first dab's (its materials); every drag step
  // after the first patched (a dab that paints nothing new changes nothing, and is no step).
  CHECK(scene["patched"].get<int>() + scene["copied"].get<int>() >= 4);
  CHECK(scene["rebuilt"]["first scene"] == 1);
  CHECK(scene["rebuilt"]["a transform or a material binding changed"] == 1);
  CHECK(scene["rebuilt"]["a triangle became degenerate or stopped being so"] == 0);
  const Run bad = runZbuf("bench --edit --sweep");
  CHECK(bad.status == 2);
  CHECK(bad.err == "zbuf: --edit: not with --sweep\n");
}

TEST_CASE("zbuf bench --sweep writes one CSV and JSON row per triangle count and canvas size", "[cli][bench]") {
  const std::string csv = (outDir() / "sweep.csv").string(), json = (outDir() / "sweep.json").string();
  REQUIRE(runZbuf("bench --sweep --sweep-triangles 100,2000 --sweep-canvas 64 --frames 1 --warmup 0 --csv '" + csv +
                  "' --json '" + json + "'")
              .status == 0);
  std::ifstream in(csv);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  REQUIRE(lines.size() == 4);
  CHECK(lines[0] ==
        "axis,triangles,width,height,fragments_tested,zbuf_median_ms,zbuf_min_ms,llvmpipe_median_ms,llvmpipe_min_ms");
  CHECK(lines[1].rfind("triangles,100,512,512,", 0) == 0);
  CHECK(lines[2].rfind("triangles,2000,512,512,", 0) == 0);
  CHECK(lines[3].rfind("canvas,10000,64,64,", 0) == 0);
  std::ifstream jin(json);
  const nlohmann::json doc = nlohmann::json::parse(jin);
  REQUIRE(doc["points"].size() == 3);
  CHECK(doc["machine"]["cpus"].get<int>() > 0);  // named as the workload table names it
  CHECK(doc["points"][1]["scene"] == "random:2000:seed=1:size=0.223607");  // size 10 / sqrt(N)
  CHECK(doc["points"][2]["fragments_tested"].get<long long>() > 0);
  const Run bad = runZbuf("bench --sweep --sweep-canvas 64,0");
  CHECK(bad.status == 2);
  CHECK(bad.err == "zbuf: --sweep-canvas: expected positive whole numbers separated by commas, found '0'\n");
}
