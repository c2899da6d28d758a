// Depth of field and motion blur as accumulation passes: the lens and shutter distributions
// (view/sample_offsets.h), the lens-shifted matrices (view/view.h), a scene's triangles at a
// time (animation/scene_animation.h) and the passes a viewing state hands out.
#include <algorithm>
#include <cmath>
#include <set>

#include <catch2/catch.hpp>

#include "renderer/animation/scene_animation.h"
#include "renderer/math/transform.h"
#include "renderer/render/software_renderer.h"
#include "renderer/session/render_options.h"
#include "renderer/session/viewing_state.h"
#include "renderer/view/sample_offsets.h"

using namespace zbuf;

namespace {

const std::string kExamples = std::string(ZBUF_SOURCE_DIR) + "/examples/";

ViewingState stateFor(const std::vector<std::string>& args) { return makeViewingState(parseRenderArguments(args)); }

std::vector<std::uint8_t> picture(ViewingState state) {
  const RenderRequest r = state.request();
  SoftwareRenderer renderer;
  renderer.redraw(r.soup(), r.colors(), r.passes);
  return renderer.rgb();
}

}  // namespace

TEST_CASE("lens points fill the unit disc, low-discrepancy and apart from the sub-pixel offsets", "[blur][dof][samples]") {
  CHECK(lensOffsets(1) == std::vector<glm::dvec2>{{0, 0}});
  for (int n : {2, 8, 24, 66, 256}) {
    CAPTURE(n);
    const std::vector<glm::dvec2> lens = lensOffsets(n);
    REQUIRE(lens.size() == std::size_t(n));
    glm::dvec2 mean(0);
    for (const glm::dvec2& p : lens) {
      CHECK(glm::length(p) <= 1 + 1e-12);
      mean += p / double(n);
    }
    // No side of the lens favoured: the mean of 24 uniform random points on the disc is
    // sqrt(1/48) = 0.14 from the centre on average; bases 5 and 7 give 0.11 at 24, 0.06 at 66.
    if (n >= 24) CHECK(glm::length(mean) < 0.12);
    std::set<std::pair<double, double>> distinct;
    for (const glm::dvec2& p : lens) distinct.insert({p.x, p.y});
    CHECK(distinct.size() == std::size_t(n));
  }
  // Equal areas get equal shares: the inner disc of half the radius holds about a quarter.
  const std::vector<glm::dvec2> many = lensOffsets(256);
  const auto inner = std::count_if(many.begin(), many.end(), [](const glm::dvec2& p) { return glm::length(p) < 0.5; });
  CHECK(inner >= 54);
  CHECK(inner <= 74);
}

namespace {

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = double(a.size());
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) ma += a[i] / n, mb += b[i] / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

}  // namespace

// With --dof and --motion together pass k has a time and a lens point; were the two drawn from
// one sequence (both phi_3, as once), the lens would sweep across with time: 0.99 correlated.
TEST_CASE("a pass's shutter time and its lens point are independent", "[blur][dof][motion][samples]") {
  for (int n : {8, 15, 24, 66, 100, 256}) {
    CAPTURE(n);
    const std::vector<double> t = shutterTimes(n);
    const std::vector<glm::dvec2> lens = lensOffsets(n);
    std::vector<double> x, y;
    for (const glm::dvec2& p : lens) x.push_back(p.x), y.push_back(p.y);
    CHECK(std::abs(correlation(t, x)) < 0.35);
    CHECK(std::abs(correlation(t, y)) < 0.35);
  }
}

TEST_CASE("shutter times are the strata midpoints, each used once, not in pass order", "[blur][motion][samples]") {
  CHECK(shutterTimes(1) == std::vector<double>{0.5});
  for (int n : {2, 3, 8, 15, 24, 100}) {
    CAPTURE(n);
    std::vector<double> t = shutterTimes(n);
    REQUIRE(t.size() == std::size_t(n));
    const std::vector<double> unsorted = t;
    std::sort(t.begin(), t.end());
    for (int i = 0; i < n; ++i) CHECK(t[std::size_t(i)] == Approx((i + 0.5) / n));
    if (n >= 8) CHECK(unsorted != t);  // time does not run in step with k
  }
}

TEST_CASE("a lens shift is the Red Book's accPerspective: the window slides, the eye moves, the focal plane stays",
          "[blur][dof][matrices]") {
  ViewParams v;
  v.d1 = 6, v.d2 = 5, v.fov = 50, v.rx = 20, v.ry = -30, v.width = 320, v.height = 200;
  const glm::dvec2 pix(0.25, -0.125), eye(0.3, -0.2);
  const double focus = 4.5;
  const ViewMatrices plain = makeViewMatrices(v, std::nullopt);
  const ViewMatrices lens = makeViewMatrices(v, std::nullopt, pix, LensShift{eye, focus});
  const Frustum& f = plain.frustum;
  const double dx = -(pix.x * (f.right - f.left) / v.width + eye.x * f.zNear / focus);
  const double dy = -(pix.y * (f.top - f.bottom) / v.height + eye.y * f.zNear / focus);
  CHECK(lens.clipFromEye == frustum(f.left + dx, f.right + dx, f.bottom + dy, f.top + dy, f.zNear, f.zFar));
  CHECK(lens.eyeFromWorld == translation({-eye.x, -eye.y, 0}) * plain.eyeFromWorld);
  // A point on the focal plane lands where the pinhole camera puts it (less the sub-pixel
  // shift); points off it move, the more the farther.
  const glm::dmat4 pinhole = makeViewMatrices(v, std::nullopt, pix).clipFromEye;
  auto ndc = [](const glm::dmat4& m, glm::dvec3 pEye) {
    const glm::dvec4 c = m * glm::dvec4(pEye, 1);
    return glm::dvec2(c) / c.w;
  };
  const glm::dvec3 onFocus(0.4, 0.3, -focus);
  const glm::dvec2 a = ndc(pinhole, onFocus), b = ndc(lens.clipFromEye, onFocus - glm::dvec3(eye, 0));
  CHECK(a.x == Approx(b.x).margin(1e-12));
  CHECK(a.y == Approx(b.y).margin(1e-12));
  const glm::dvec3 far(0.4, 0.3, -8);
  CHECK(glm::length(ndc(pinhole, far) - ndc(lens.clipFromEye, far - glm::dvec3(eye, 0))) > 0.01);
  // No lens point, no change: one pass of depth of field is the pinhole picture.
  CHECK(makeViewMatrices(v, std::nullopt, pix, LensShift{{0, 0}, focus}).eyeFromWorld == plain.eyeFromWorld);
}

TEST_CASE("depth of field is refused for a parallel projection and for a bad aperture or focus", "[blur][dof][errors]") {
  ViewParams v;
  v.projection.kind = Projection::Orthographic;
  CHECK_THROWS_WITH(makeViewMatrices(v, std::nullopt, {0, 0}, LensShift{{0.1, 0}, 5}),
                    "depth of field needs the perspective projection (the view is orthographic)");
  CHECK_THROWS_WITH(validate(DepthOfField{-1, 5}), "--dof: the aperture must be zero or more (it is -1)");
  CHECK_THROWS_WITH(validate(DepthOfField{0.1, 0}), "--dof: the focus distance must be positive (it is 0)");
  CHECK_THROWS_WITH(stateFor({kExamples + "table.sc", "--dof", "0.1"}),
                    "--dof: expected APERTURE,FOCUS such as 0.1,5, found '0.1'");
  CHECK_THROWS_WITH(stateFor({kExamples + "table.sc", "--dof", "0.1,5", "--projection", "orthographic"}).request(),
                    "depth of field needs the perspective projection (the view is orthographic)");
}

TEST_CASE("a moving object's triangles move, index for index, and the others stay bit for bit", "[blur][motion][scene]") {
  const auto scene = loadSceneSource(kExamples + "table.sc", {});
  auto animation = std::make_shared<const Animation>(parseMotionOptions({"egg:move=1,0,0:spin=90,0,1,0"}));
  const SceneAnimation bound(animation, scene->scene, std::shared_ptr<const TriangleSoup>(scene, &scene->soup), scene->origins);
  const auto rest = bound.soupAt(0), moved = bound.soupAt(1), half = bound.soupAt(0.5);
  REQUIRE(moved->size() == scene->soup.size());
  CHECK(moved->index == scene->soup.index);
  CHECK(moved->materialRgb == scene->soup.materialRgb);
  CHECK(rest->positions == scene->soup.positions);  // time 0: nothing has moved yet
  std::size_t movedCorners = 0;
  for (std::size_t row = 0; row < scene->soup.size(); ++row) {
    const bool egg = scene->origins.find(scene->soup.index[row])->objectName == std::string("egg");
    for (std::size_t c = 3 * row; c < 3 * row + 3; ++c) {
      if (!egg) {
        CHECK(moved->positions[c] == scene->soup.positions[c]);
        continue;
      }
      ++movedCorners;
      // The egg's centre is (1.7, 0.3, -1.2): turned 90 degrees about y through it, then moved 1 in x.
      const glm::dvec3 p = glm::dvec3(scene->soup.positions[c]) - glm::dvec3(1.7, 0.3, -1.2);
      const glm::dvec3 expected = glm::dvec3(p.z, p.y, -p.x) + glm::dvec3(1.7 + 1, 0.3, -1.2);
      CHECK(glm::length(glm::dvec3(moved->positions[c]) - expected) < 1e-5);
      CHECK(half->positions[c] != scene->soup.positions[c]);
    }
  }
  CHECK(movedCorners == 3 * 960);
}

TEST_CASE("keyed triangles and vertices move alone, and a vertex moves in every triangle of its polygon that uses it",
          "[blur][animation][scene]") {
  const auto scene = loadSceneSource(kExamples + "table.sc", {});
  // The floor is a quad mesh: polygon 3 is a quad (two triangles, fan v0 v1 v2 and v0 v2 v3).
  auto animation = std::make_shared<const Animation>(parseKeyframes(R"({"zbuf-keys": 1,
    "vertices": [{"object": "floor", "polygon": 3, "vertex": 2, "translate": [{"frame": 0, "value": [0, 0, 0]}, {"frame": 10, "value": [0, 1, 0]}]}],
    "triangles": [{"triangle": 20, "translate": [{"frame": 0, "value": [0, 0, 0]}, {"frame": 10, "value": [0, 0, 2]}]}]})",
                                                                      "k.json"));
  const SceneAnimation bound(animation, scene->scene, std::shared_ptr<const TriangleSoup>(scene, &scene->soup), scene->origins);
  const auto moved = bound.soupAt(10);
  std::size_t changed = 0;
  for (std::size_t c = 0; c < moved->positions.size(); ++c) {
    if (moved->positions[c] == scene->soup.positions[c]) continue;
    ++changed;
    const glm::vec3 d = moved->positions[c] - scene->soup.positions[c];
    const std::uint32_t triangle = scene->soup.index[c / 3];
    const glm::vec3 expected = triangle == 20 ? glm::vec3(0, 0, 2) : glm::vec3(0, 1, 0);
    CHECK(glm::length(d - expected) < 1e-6f);  // moved in double, rounded to float once
  }
  CHECK(changed == 3 + 2);  // triangle 20's three corners, and vertex 2 in both triangles of the quad
}

TEST_CASE("a track whose target is not in the scene is named at its place", "[blur][animation][errors]") {
  const auto scene = loadSceneSource(kExamples + "table.sc", {});
  auto fails = [&](const std::string& text) {
    try {
      SceneAnimation(std::make_shared<const Animation>(parseKeyframes(text, "k.json")), scene->scene,
                     std::shared_ptr<const TriangleSoup>(scene, &scene->soup), scene->origins);
    } catch (const AnimationError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string keys = R"([{"frame": 0, "value": [0, 0, 0]}])";
  CHECK(fails(R"({"zbuf-keys": 1, "objects": [{"object": "eg", "translate": )" + keys + "}]}") ==
        "k.json:1:41: object 'eg' is not in the scene (its objects: floor, cube, tetrahedron, ell, egg)");
  CHECK(fails(R"({"zbuf-keys": 1, "objects": [{"object": 5, "translate": )" + keys + "}]}") ==
        "k.json:1:41: object #5 is not in the scene (it has 5 objects, #0 to #4)");
  CHECK(fails(R"({"zbuf-keys": 1, "triangles": [{"triangle": 5000, "translate": )" + keys + "}]}") ==
        "k.json:1:45: triangle 5000 is not in the scene (it has 1012 triangles)");
  CHECK(fails(R"({"zbuf-keys": 1, "vertices": [{"object": "egg", "polygon": 0, "vertex": 0, "translate": )" + keys + "}]}") ==
        "k.json:1:42: object 'egg' is a sphere: only a polygon set's vertices can be keyed");
  CHECK(fails(R"({"zbuf-keys": 1, "vertices": [{"object": 1, "polygon": 6, "vertex": 0, "translate": )" + keys + "}]}") ==
        "k.json:1:42: object #1 has 6 polygons, no polygon 6");
  CHECK(fails(R"({"zbuf-keys": 1, "vertices": [{"object": 1, "polygon": 5, "vertex": 4, "translate": )" + keys + "}]}") ==
        "k.json:1:42: polygon 5 of object #1 has 4 vertices, no vertex 4");
}

TEST_CASE("each pass of a motion-blurred redraw draws at its own time within the shutter", "[blur][motion][session]") {
  ViewingState state = stateFor({kExamples + "table.sc", "--samples", "8", "--motion", "egg:move=0,1,0", "--shutter", "0.5"});
  const RenderRequest r = state.request();
  REQUIRE(r.passes.size() == 8);
  const std::vector<double> times = shutterTimes(8);
  for (std::size_t k = 0; k < 8; ++k) {
    CAPTURE(k);
    CHECK(r.passes[k].time == Approx(0.5 * times[k]));
    REQUIRE(r.passes[k].motion);
    CHECK(passSoup(r.passes[k], r.soup())->size() == r.soup().size());
  }
  // The command line gives the same request back.
  std::vector<std::string> args = renderArguments(state);
  const RenderRequest again = stateFor(args).request();
  for (std::size_t k = 0; k < 8; ++k) {
    CHECK(again.passes[k].time == r.passes[k].time);
    CHECK(passSoup(again.passes[k], again.soup())->positions == passSoup(r.passes[k], r.soup())->positions);
    CHECK(again.passes[k].clipFromEye == r.passes[k].clipFromEye);
  }
  CHECK(std::find(args.begin(), args.end(), "egg:move=0,1,0") != args.end());
}

TEST_CASE("a closed shutter draws the frame as it stands, and a motion blur differs from it", "[blur][motion][render]") {
  const std::vector<std::string> base{kExamples + "table.sc", "--size", "160x120", "--samples", "8", "--colors", "material"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = base;
    a.insert(a.end(), extra.begin(), extra.end());
    return picture(stateFor(a));
  };
  const auto still = with({});
  CHECK(with({"--motion", "egg:move=0,1,0", "--shutter", "0"}) == still);  // time 0: the rest pose
  const auto blurred = with({"--motion", "egg:move=0,1,0"});
  CHECK(blurred != still);
  // Keys at a frame with no shutter: the same picture as moving the object there by hand.
  const auto keyed = with({"--motion", "egg:move=0,1,0", "--shutter", "0", "--frame", "1"});
  CHECK(keyed != still);
  CHECK(keyed != blurred);
}

TEST_CASE("depth of field with a closed lens is plain supersampling, bit for bit", "[blur][dof][render]") {
  const std::vector<std::string> base{kExamples + "table.sc", "--size", "160x120", "--samples", "8"};
  std::vector<std::string> closed = base, open = base;
  closed.insert(closed.end(), {"--dof", "0,7"});
  open.insert(open.end(), {"--dof", "0.5,7"});
  CHECK(picture(stateFor(closed)) == picture(stateFor(base)));
  CHECK(picture(stateFor(open)) != picture(stateFor(base)));
}

TEST_CASE("keyed sliders follow the frame and win over the sliders given", "[blur][animation][session]") {
  ViewingState state = stateFor({kExamples + "table.sc", "--keys", kExamples + "table-animation.json", "--frame", "47",
                                 "--ry", "5", "--rz", "3"});
  CHECK(state.view().ry == -35);  // keyed
  CHECK(state.view().rz == 3);    // not keyed: as given
  state.setFrame(0);
  CHECK(state.view().ry == 0);
  CHECK(state.view().d1 == 10);
}
