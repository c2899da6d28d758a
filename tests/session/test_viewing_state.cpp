// The viewing state (renderer/session): what every front end drives.
#include <cstdio>
#include <random>

#include <catch2/catch.hpp>

#include "renderer/session/render_options.h"
#include "renderer/scene/generators.h"
#include "renderer/session/viewing_state.h"
#include "renderer/view/sample_offsets.h"

using namespace zbuf;

namespace {

const std::string kExamples = std::string(ZBUF_SOURCE_DIR) + "/examples/";

RenderRequest parseAndPrepare(const std::vector<std::string>& args) { return prepare(parseRenderArguments(args)); }

}  // namespace

TEST_CASE("A state's command line, parsed back by zbuf render's options, gives the very same request",
          "[session][command-line]") {
  const unsigned seed = GENERATE(1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u);
  INFO("seed " << seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  ViewingState state;
  SceneLoadSettings settings;
  if (seed % 2) {
    state.setCameraFile(kExamples + "table.cam", loadCameraFile(kExamples + "table.cam", settings));
    state.setScene(loadSceneSource(kExamples + "table.sc", settings));
  } else {
    settings.sphereSlices = 12;
    state.setScene(loadSceneSource("random:300:seed=" + std::to_string(seed), settings));
  }
  ViewParams v = state.view();
  v.d1 *= 1 + 0.3 * u(rng);
  v.d2 = v.d1 * (0.5 + 0.4 * u(rng));
  v.fov = 40 + 30 * u(rng);
  v.rx = 180 * u(rng), v.ry = 180 * u(rng), v.rz = 180 * u(rng);
  v.tx = u(rng) / 3, v.ty = u(rng) / 7, v.tz = u(rng) / 9;
  v.width = 100 + int(seed) * 37, v.height = 80 + int(seed) * 11;
  state.setView(v);
  ProjectionParams q;
  q.kind = Projection(seed % 4);
  q.alpha = 30 * u(rng), q.beta = 60 * u(rng), q.length = 0.5 + u(rng) / 4, q.phi = 45 + 20 * u(rng);
  q.face = ObliqueFace(seed % 3);
  state.setProjection(q);
  state.setSamples(int(seed % 4) + 1);
  state.setColorMode(seed % 3 ? ColorMode::Random : ColorMode::Material);
  state.setDepthFormat(seed % 2 ? DepthFormat::Z24 : DepthFormat::F32);
  const RenderRequest ours = state.request();
  const RenderRequest parsed = parseAndPrepare(renderArguments(state));
  CHECK(parsed.view.d1 == ours.view.d1);
  CHECK(parsed.view.rz == ours.view.rz);
  CHECK(parsed.view.projection.kind == ours.view.projection.kind);
  CHECK(parsed.job.eyeFromWorld == ours.job.eyeFromWorld);
  CHECK(parsed.job.clipFromEye == ours.job.clipFromEye);
  REQUIRE(parsed.passes.size() == ours.passes.size());
  for (std::size_t k = 0; k < ours.passes.size(); ++k) CHECK(parsed.passes[k].clipFromEye == ours.passes[k].clipFromEye);
  CHECK(parsed.colors() == ours.colors());
  CHECK(parsed.depthFormat == ours.depthFormat);
  CHECK(parsed.soup().positions == ours.soup().positions);
}

TEST_CASE("A setter that would make the view impossible throws and leaves the state as it was", "[session][view]") {
  ViewingState state;
  state.setScene(loadSceneSource("sphere:8x4", {}));
  const ViewParams before = state.view();
  ViewParams bad = before;
  bad.d2 = 2 * bad.d1;
  CHECK_THROWS_WITH(state.setView(bad), Catch::Contains("d2 must be less than 2*d1"));
  CHECK(state.view().d2 == before.d2);
  CHECK_THROWS_AS(state.setCanvasSize(0, 10), ViewError);
  CHECK(state.view().width == before.width);
  CHECK_THROWS_AS(state.setSamples(0), ViewError);
  CHECK_THROWS_AS(state.setSamples(kMaxSamples + 1), ViewError);
  CHECK(state.samples() == 1);
}

TEST_CASE("A camera file wins over the scene's camera, survives a new scene and resets the sliders",
          "[session][camera]") {
  ViewingState state;
  state.setScene(loadSceneSource(kExamples + "table.sc", {}));
  ViewParams v = state.view();
  v.rx = 30;
  state.setView(v);
  const Camera cam = loadCameraFile(kExamples + "table.cam", {});
  state.setCameraFile(kExamples + "table.cam", cam);
  CHECK(state.view().rx == 0);
  CHECK(state.view().d1 == Approx(cam.focalDistance));
  state.setScene(loadSceneSource("random:50", {}));
  REQUIRE(state.camera());
  CHECK(*state.camera() == cam);
  CHECK(state.cameraFile() == kExamples + "table.cam");
  state.clearCameraFile();
  CHECK_FALSE(state.camera());  // the generator has none
  CHECK(state.view().d1 == ViewParams{}.d1);
  CHECK_THROWS_AS(loadCameraFile("random:5", {}), SceneError);
  CHECK_THROWS_WITH(loadSceneSource(kExamples + "missing.sc", {}), Catch::Contains("missing.sc"));
}

TEST_CASE("The current view saved as a camera gives the same modelview when it is loaded", "[session][camera]") {
  ViewingState state;
  state.setCameraFile(kExamples + "table.cam", loadCameraFile(kExamples + "table.cam", {}));
  state.setScene(loadSceneSource(kExamples + "table.sc", {}));
  ViewParams v = state.view();
  v.rx = 20, v.ry = -35, v.rz = 10, v.tx = 0.3, v.ty = -0.2, v.tz = 0.5;
  state.setView(v);
  const glm::dmat4 before = makeViewMatrices(state.view(), state.camera()).eyeFromWorld;
  state.setCameraFile("saved.cam", state.currentCamera());
  const glm::dmat4 after = makeViewMatrices(state.view(), state.camera()).eyeFromWorld;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) CHECK(after[c][r] == Approx(before[c][r]).margin(1e-5));
}

TEST_CASE("Triangle origins name the object and polygon of every scene triangle", "[session][scene]") {
  Scene scene;
  auto polys = [](std::vector<int> sizes) {
    PolySet ps;
    for (int k : sizes) {
      for (int i = 0; i < k; ++i)
        ps.positions.push_back({float(std::cos(6.28 * i / k)), float(std::sin(6.28 * i / k)), float(ps.positions.size())});
      ps.polygonStart.push_back(std::uint32_t(ps.positions.size()));
    }
    Object o;
    o.shape = ps;
    return o;
  };
  scene.objects.push_back(polys({3, 4, 2, 5}));  // 1 + 2 + 0 + 3 triangles
  scene.objects.back().name = "first";
  scene.objects.push_back(polys({}));            // no triangles at all
  scene.objects.push_back(Object{std::string("ball"), {}, Sphere{}});
  scene.objects.push_back(polys({2, 6}));        // 0 + 4
  const TessellationOptions t{5, 3};             // the sphere: 2 * 5 * 2 = 20 triangles
  const TriangleSoup soup = triangulate(scene, t);
  const TriangleOrigins origins(scene, t);
  REQUIRE(origins.triangles() == soup.input);
  REQUIRE(soup.input == 6 + 20 + 4);
  struct Expect {
    std::uint32_t triangle;
    std::size_t object, polygon;
    std::uint32_t within;
  };
  for (const Expect& e : {Expect{0, 0, 0, 0}, Expect{1, 0, 1, 0}, Expect{2, 0, 1, 1}, Expect{3, 0, 3, 0},
                          Expect{5, 0, 3, 2}, Expect{6, 2, 0, 0}, Expect{25, 2, 0, 19}, Expect{26, 3, 1, 0},
                          Expect{29, 3, 1, 3}}) {
    INFO("triangle " << e.triangle);
    const auto o = origins.find(e.triangle);
    REQUIRE(o);
    CHECK(o->object == e.object);
    CHECK(o->polygon == e.polygon);
    CHECK(o->triangleInPolygon == e.within);
  }
  CHECK(origins.find(0)->objectName == std::optional<std::string>("first"));
  CHECK(origins.find(6)->sphere);
  CHECK_FALSE(origins.find(30));
}

TEST_CASE("A copied command line survives the shell, whatever the file name", "[session][command-line]") {
  const std::vector<std::string> args{"render", "my scene's file.sc", "--cam", "a\"b$c`d\\e.cam", "--d1", "5"};
  const std::string command = "printf '%s\\n' " + shellCommand(args);
  FILE* p = ::popen(command.c_str(), "r");
  REQUIRE(p);
  std::string out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  ::pclose(p);
  std::string expected;
  for (const std::string& a : args) expected += a + "\n";
  CHECK(out == expected);
  CHECK(shellCommand({"zbuf", "render", "random:10:seed=3", "--d1", "-1.5e-3"}) ==
        "zbuf render random:10:seed=3 --d1 -1.5e-3");
}
