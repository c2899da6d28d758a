// The view options' one table (session/render_options.h) and the enums' name tables: every
// name reads back to its value, every error lists what is accepted, and the library's reader
// of a suite case's arguments agrees with the CLI11 reader of the zbuf command.
#include <algorithm>
#include <set>

#include <catch2/catch.hpp>

#include "renderer/session/mesh_editing.h"
#include "renderer/session/render_options.h"
#include "renderer/session/render_options_cli11.h"

using namespace zbuf;

namespace {

template <class Table>
void checkTable(const Table& table, const char* what) {
  INFO(what);
  std::set<std::string> seen;
  for (const auto& entry : table.entries) {
    INFO(entry.name);
    CHECK(seen.insert(std::string(entry.name)).second);  // no name twice
    REQUIRE(table.parse(entry.name).has_value());
    CHECK(*table.parse(entry.name) == entry.value);
    CHECK(table.name(entry.value) == entry.name);  // and back
    CHECK(table.list().find(std::string(entry.name)) != std::string::npos);
    CHECK(table.expected("--x", "bogus").find(std::string(entry.name)) != std::string::npos);
  }
  CHECK_FALSE(table.parse("bogus").has_value());
  CHECK_FALSE(table.parse("").has_value());
}

// CLI11 takes a vector last argument first.
RenderOptions throughCli11(std::vector<std::string> args) {
  RenderOptions o;
  CLI::App app;
  addRenderOptions(app, o);
  std::reverse(args.begin(), args.end());
  app.parse(args);
  return o;
}

std::string errorOf(const std::vector<std::string>& args, std::size_t* argument = nullptr) {
  try {
    (void)parseRenderArguments(args);
  } catch (const RenderArgumentError& e) {
    if (argument) *argument = e.argument;
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("every enum's name table reads each name to its value and writes it back", "[options][names]") {
  checkTable(kColorModeNames, "colour mode");
  checkTable(kShadingNames, "shading");
  checkTable(kDepthFormatNames, "depth format");
  checkTable(kProjectionNames, "projection");
  checkTable(kObliqueFaceNames, "oblique face");
  checkTable(kFrustumModeNames, "frustum mode");
  checkTable(kEditViewNames, "edit view");
  // The wrappers the rest of the code calls read the same tables.
  CHECK(parseProjection("clip-space") == Projection::ClipSpace);
  CHECK(toString(Projection::ClipSpace) == "clip-space");
  CHECK(parseDepthFormat("f32") == DepthFormat::F32);
  CHECK(toString(Shading::Smooth) == "smooth");
}

TEST_CASE("an option's error lists every name its table accepts, clip-space among the projections",
          "[options][names][errors]") {
  const std::string e = errorOf({"random:10", "--projection", "fisheye"});
  CHECK(e == "--projection: expected perspective, orthographic, axonometric, oblique or clip-space, found 'fisheye'");
  CHECK(errorOf({"random:10", "--colors", "blue"}) == "--colors: expected random, id, material or shaded, found 'blue'");
  CHECK(errorOf({"random:10", "--frustum", "cull"}) == "--frustum: expected discard or clip, found 'cull'");
  CHECK(errorOf({"random:10", "--depth-format", "z16"}) == "--depth-format: expected z24 or f32, found 'z16'");
  // And the help of the zbuf command says the same names.
  RenderOptions o;
  CLI::App app;
  addRenderOptions(app, o);
  const std::string help = app.help();
  for (const auto& entry : kProjectionNames.entries) CHECK(help.find(std::string(entry.name)) != std::string::npos);
  for (const RenderOptionSpec& spec : renderOptionSpecs()) CHECK(help.find(spec.name) != std::string::npos);
}

TEST_CASE("a suite's arguments are read as the zbuf command reads them, in either form", "[options][cli]") {
  const std::vector<std::vector<std::string>> lines = {
      {"random:100:seed=3"},
      {"sphere:8x4", "--size", "64x48", "--d1", "7.5", "--d2", "3", "--fov", "30", "--rx", "-10", "--ry", "1e1",
       "--rz", "0.5", "--tx", "1", "--ty", "-1", "--tz", "0.25"},
      {"grid:3x3", "--colors", "shaded", "--light", "1,0,0", "--shading", "smooth", "--depth-format", "f32"},
      {"grid:3x3", "--projection", "oblique", "--oblique", "0.5,30", "--face", "xz", "--samples", "8"},
      {"grid:3x3", "--projection", "axonometric", "--axonometric", "trimetric:10,20", "--frustum", "clip"},
      {"grid:3x3", "--dof", "0.1,5", "--motion", "*:move=1,0,0", "--motion", "#0:spin=10", "--shutter", "0.5"},
      {"grid:3x3", "--keys", "k.json", "--frame", "4", "--sphere-res", "10x5", "--binary-layout", "le64",
       "--max-triangles", "77", "--max-file-mb", "3"},
  };
  for (const std::vector<std::string>& args : lines) {
    INFO(shellCommand(args));
    const RenderOptions a = parseRenderArguments(args), b = throughCli11(args);
    // "--x=V" means "--x V".
    std::vector<std::string> joined{args[0]};
    for (std::size_t i = 1; i + 1 < args.size(); i += 2) joined.push_back(args[i] + "=" + args[i + 1]);
    const RenderOptions c = parseRenderArguments(joined);
    for (const RenderOptions* o : {&b, &c}) {
      CHECK(o->scene == a.scene);
      CHECK(o->width == a.width);
      CHECK(o->height == a.height);
      CHECK(o->d1 == a.d1);
      CHECK(o->ry == a.ry);
      CHECK(o->tz == a.tz);
      CHECK(o->colorMode == a.colorMode);
      CHECK(o->light == a.light);
      CHECK(o->shading == a.shading);
      CHECK(o->depthFormat == a.depthFormat);
      CHECK(o->projection == a.projection);
      CHECK(o->samples == a.samples);
      CHECK(o->frustumMode == a.frustumMode);
      CHECK(o->dof.has_value() == a.dof.has_value());
      CHECK(o->motion == a.motion);
      CHECK(o->shutter == a.shutter);
      CHECK(o->keys == a.keys);
      CHECK(o->frame == a.frame);
      CHECK(o->sphereSlices == a.sphereSlices);
      CHECK(o->binaryLayout == a.binaryLayout);
      CHECK(o->limits.maxTriangles == a.limits.maxTriangles);
      CHECK(o->limits.maxFileMb == a.limits.maxFileMb);
    }
  }
  const RenderOptions o = parseRenderArguments(lines[1]);
  CHECK(o.ry == 10.0);
  CHECK(o.width == 64);
  CHECK(parseRenderArguments(lines[5]).motion == std::vector<std::string>{"*:move=1,0,0", "#0:spin=10"});
}

TEST_CASE("a wrong argument is named by its place in the list", "[options][errors]") {
  std::size_t at = 99;
  CHECK(errorOf({"random:10", "--size", "10x10", "--sizee", "3"}, &at) == "not an option of zbuf render: '--sizee'");
  CHECK(at == 3);
  CHECK(errorOf({"random:10", "--d1", "5", "--d1", "6"}, &at) == "--d1: given twice (it takes one value)");
  CHECK(at == 3);
  CHECK(errorOf({"random:10", "--size", "ten"}, &at) == "--size: expected WIDTHxHEIGHT such as 400x300, found 'ten'");
  CHECK(at == 2);
  CHECK(errorOf({"random:10", "--samples=0"}, &at) == "--samples: expected 1 to 256, found 0");
  CHECK(at == 1);
  CHECK(errorOf({"random:10", "--fov"}, &at) == "--fov: expected a value after it");
  CHECK(at == 1);
  CHECK(errorOf({"random:10", "extra"}, &at) == "not an option of zbuf render: 'extra'");
  CHECK(at == 1);
  CHECK(errorOf({"--size", "10x10"}, &at) == "expected the scene first (a file or a generator)");
  CHECK(errorOf({"random:10", "--light", "0,0,0"}).starts_with("--light: expected a direction"));
  CHECK(errorOf({"random:10", "--d1", "5x"}) == "--d1: expected a number, found '5x'");
}

TEST_CASE("the rules between options are checked before anything loads", "[options][errors]") {
  RenderOptions o = parseRenderArguments({"no-such-file.sc", "--motion", "*:move=1,0,0", "--keys", "k.json"});
  CHECK_THROWS_WITH(makeViewingState(o), "--motion and --keys: give one or the other");
  o = parseRenderArguments({"no-such-file.sc", "--shutter", "1"});
  CHECK_THROWS_WITH(makeViewingState(o), "--shutter: needs something that moves (--motion or --keys)");
  o = parseRenderArguments({"no-such-file.sc", "--frame", "2"});
  CHECK_THROWS_WITH(o.check(), "--frame: needs something that moves (--motion or --keys)");
}

TEST_CASE("options applied to a loaded state draw what makeViewingState draws from nothing", "[options][session]") {
  const std::vector<std::string> args{"sphere:12x6", "--size", "90x70",   "--colors", "shaded", "--light",
                                      "1,0,0",       "--shading", "smooth", "--rx",     "20",     "--samples",
                                      "3",           "--projection", "orthographic"};
  const RenderOptions options = parseRenderArguments(args);
  const RenderRequest direct = makeViewingState(options).request();
  // A state that drew something else first, as the viewer's does before its options apply.
  ViewingState state;
  state.setScene(loadSceneSource("sphere:12x6", options.loadSettings()));
  state.setCanvasSize(300, 200);
  state.setColorMode(ColorMode::Id);
  state.setProjection(ProjectionParams{Projection::Oblique});
  options.applyTo(state);
  const RenderRequest applied = state.request();
  CHECK(applied.view.width == 90);
  CHECK(applied.job.clipFromEye == direct.job.clipFromEye);
  CHECK(applied.job.eyeFromWorld == direct.job.eyeFromWorld);
  CHECK(applied.colors() == direct.colors());
  CHECK(applied.shading == Shading::Smooth);
  CHECK(applied.passes.size() == 3);
  CHECK(renderArguments(state) == renderArguments(makeViewingState(options)));
}
