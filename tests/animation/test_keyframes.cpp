// Keyframed channels (animation/keyframes.h): interpolation, the file reader and its errors,
// and --motion options.
#include <cmath>
#include <string>

#include <catch2/catch.hpp>

#include "renderer/animation/keyframes.h"

using namespace zbuf;

namespace {

Channel channel(std::initializer_list<Key> keys) { return Channel{keys}; }

std::string errorOf(const std::string& text) {
  try {
    parseKeyframes(text, "keys.json");
  } catch (const AnimationError& e) {
    return e.what();
  }
  return "";
}

std::string motionError(const std::string& spec) {
  try {
    parseMotionOptions({spec});
  } catch (const AnimationError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a channel takes each key's value exactly at the key's frame", "[animation][interpolation]") {
  // Values whose linear blend would round: (1 - s) 0.1 + s 0.7 at s = 1 must still be 0.7.
  const Channel c = channel({{0, 0.1}, {3, 0.7, Interpolation::Ease}, {7, -1e-300}, {7.5, 1e300}});
  for (const Key& k : c.keys) CHECK(c.at(k.frame) == k.value);
}

TEST_CASE("a channel holds its first value before the first key and its last after the last", "[animation][interpolation]") {
  const Channel c = channel({{2, 5}, {4, 9}});
  CHECK(c.at(-1e9) == 5);
  CHECK(c.at(1.999) == 5);
  CHECK(c.at(4.0001) == 9);
  CHECK(c.at(1e9) == 9);
  CHECK(channel({{3, 42}}).at(-7) == 42);
}

TEST_CASE("linear keys interpolate linearly and the ease curve is smoothstep", "[animation][interpolation]") {
  const Channel linear = channel({{0, 0}, {10, 100}});
  CHECK(linear.at(2.5) == Approx(25));
  CHECK(linear.at(7) == Approx(70));
  const Channel ease = channel({{0, 0, Interpolation::Ease}, {10, 100}});
  for (double s : {0.1, 0.25, 0.5, 0.8}) CHECK(ease.at(10 * s) == Approx(100 * s * s * (3 - 2 * s)));
  // The key's own interpolation governs the segment that leaves it.
  const Channel mixed = channel({{0, 0, Interpolation::Ease}, {10, 100, Interpolation::Linear}, {20, 0}});
  CHECK(mixed.at(15) == Approx(50));
  CHECK(mixed.at(2.5) == Approx(100 * 0.15625));
}

TEST_CASE("the ease curve's slope is zero at both ends of a segment", "[animation][interpolation]") {
  const Channel ease = channel({{0, 0, Interpolation::Ease}, {1, 1, Interpolation::Ease}, {2, 0}});
  const double h = 1e-6;
  for (double frame : {0.0, 1.0, 2.0}) {
    const double left = (ease.at(frame) - ease.at(frame - h)) / h, right = (ease.at(frame + h) - ease.at(frame)) / h;
    CAPTURE(frame);
    CHECK(std::abs(left) < 1e-5);
    CHECK(std::abs(right) < 1e-5);
  }
  // A linear segment's slope is its rise over its run, for comparison.
  CHECK((channel({{0, 0}, {1, 1}}).at(0.5 + h) - channel({{0, 0}, {1, 1}}).at(0.5)) / h == Approx(1).epsilon(1e-6));
}

TEST_CASE("between two keys a channel is monotone and never leaves their values", "[animation][interpolation]") {
  for (Interpolation how : {Interpolation::Linear, Interpolation::Ease}) {
    const Channel up = channel({{0, -3.7, how}, {9, 12.25, how}, {13, 12.25, how}, {20, -1e6}});
    double previous = up.at(0);
    for (int i = 1; i <= 900; ++i) {
      const double v = up.at(i * 0.01);
      CHECK(v >= previous);
      CHECK(v <= 12.25);
      previous = v;
    }
    for (int i = 0; i <= 400; ++i) CHECK(up.at(9 + i * 0.01) == 12.25);  // a flat segment stays flat
    previous = up.at(13);
    for (int i = 1; i <= 700; ++i) {
      const double v = up.at(13 + i * 0.01);
      CHECK(v <= previous);
      CHECK(v >= -1e6);
      previous = v;
    }
  }
}

TEST_CASE("a keyframe file keys the sliders, objects, triangles and vertices", "[animation][keyframe-file]") {
  const Animation a = parseKeyframes(R"({
    "zbuf-keys": 1, "frames": [1, 48], "fps": 12, "note": "n",
    "view": {"ry": [{"frame": 1, "value": 0}, {"frame": 48, "value": 90, "interpolation": "ease"}]},
    "objects": [{"object": "ball", "pivot": [1, 2, 3], "axis": [0, 1, 0],
                 "translate": [{"frame": 1, "value": [0, 0, 0]}, {"frame": 10, "value": [1, 2, 3]}],
                 "spin": [{"frame": 1, "value": 0}, {"frame": 10, "value": 45}]},
                {"object": 2, "scale": [{"frame": 5, "value": [2, 2, 2]}]},
                {"object": "*", "rotate": [{"frame": 0, "value": [0, 0, 10]}]}],
    "triangles": [{"triangle": 7, "translate": [{"frame": 3, "value": [0, 1, 0]}]}],
    "vertices": [{"object": "floor", "polygon": 2, "vertex": 1, "translate": [{"frame": 4, "value": [0, 0, 1]}]}]
  })", "keys.json");
  CHECK(a.frames == std::pair{1, 48});
  CHECK(a.fps == 12);
  REQUIRE(a.view.count("ry"));
  CHECK(a.viewAt(ViewParams{}, 48).ry == 90);
  CHECK(a.viewAt(ViewParams{}, 48).rx == 0);
  REQUIRE(a.objects.size() == 3);
  CHECK(a.objects[0].object.name == "ball");
  CHECK(a.objects[0].motion.pivot == glm::dvec3(1, 2, 3));
  CHECK(a.objects[0].motion.axis == glm::dvec3(0, 1, 0));
  CHECK(a.objects[0].motion.translate.at(10, {}) == glm::dvec3(1, 2, 3));
  CHECK(a.objects[1].object.index == 2u);
  CHECK(a.objects[2].object.all);
  CHECK(a.objects[0].place == "keys.json:4:28");
  REQUIRE(a.triangles.size() == 1);
  CHECK(a.triangles[0].triangle == 7);
  REQUIRE(a.vertices.size() == 1);
  CHECK(a.vertices[0].polygon == 2);
  CHECK(a.vertices[0].vertex == 1);
  CHECK(a.keyedRange() == std::pair{0.0, 48.0});
  CHECK(a.movesGeometry());
  CHECK(a.movesView());
}

TEST_CASE("a transform track moves about its pivot: translate, spin about the axis, rotate and scale",
          "[animation][interpolation]") {
  TransformTrack t;
  t.axis = {0, 0, 1};
  t.spin = channel({{0, 0}, {1, 90}});
  t.translate = {channel({{0, 0}, {1, 10}}), channel({{0, 0}, {1, 0}}), channel({{0, 0}, {1, 0}})};
  const glm::dvec3 pivot(1, 0, 0);
  const glm::dvec4 p = t.at(1, pivot) * glm::dvec4(2, 0, 0, 1);  // one unit right of the pivot, turned to +y
  CHECK(p.x == Approx(11));
  CHECK(p.y == Approx(1));
  CHECK(p.z == Approx(0).margin(1e-12));
  CHECK(t.at(0, pivot) == glm::dmat4(1.0));  // nothing has moved yet: exactly the identity
  TransformTrack s;
  s.scale = {channel({{0, 2}}), channel({{0, 3}}), channel({{0, 4}})};
  const glm::dvec4 q = s.at(0, {1, 1, 1}) * glm::dvec4(2, 2, 2, 1);
  CHECK(q == glm::dvec4(3, 4, 5, 1));
}

TEST_CASE("a bad keyframe file is one line naming the file, line and column", "[animation][keyframe-file][errors]") {
  CHECK(errorOf("{\"zbuf-keys\": 1,\n \"view\": {\"d1\": [{\"frame\": 0, \"value\": 1}\n}") ==
        "keys.json:3:1: not valid JSON: syntax error while parsing array - unexpected '}'; expected ']'");
  CHECK(errorOf("[1]") == "keys.json:1:1: expected a keyframe file: {\"zbuf-keys\": 1, ...}");
  CHECK(errorOf("{}") == "keys.json:1:1: not a keyframe file: it has no \"zbuf-keys\": 1");
  CHECK(errorOf("{\"zbuf-keys\": 2}") == "keys.json:1:15: zbuf-keys 2 is not a version this zbuf reads (1)");
  CHECK(errorOf("{\"zbuf-keys\": 1, \"fram\": 3}") ==
        "keys.json:1:26: the file: unknown field 'fram' (known: fps, frames, note, objects, triangles, vertices, view, "
        "zbuf-keys)");
  CHECK(errorOf("{\"zbuf-keys\": 1,\n \"view\": {\"zoom\": []}}") ==
        "keys.json:2:19: view: unknown field 'zoom' (known: d1, d2, fov, rx, ry, rz, tx, ty, tz)");
  CHECK(errorOf("{\"zbuf-keys\": 1, \"view\": {\"d1\": []}}") ==
        "keys.json:1:33: view: d1: expected a list of keys [{\"frame\": F, \"value\": V}, ...], found []");
  CHECK(errorOf("{\"zbuf-keys\": 1, \"view\": {\"d1\": [{\"frame\": 2, \"value\": 1},\n"
                "                               {\"frame\": 2, \"value\": 3}]}}") ==
        "keys.json:2:42: view: d1 key 2: frames must increase, but 2 follows 2");
  CHECK(errorOf("{\"zbuf-keys\": 1, \"view\": {\"d1\": [{\"frame\": \"1\", \"value\": 1}]}}") ==
        "keys.json:1:44: view: d1 key 1: frame: expected a number, found \"1\"");
  CHECK(errorOf("{\"zbuf-keys\": 1, \"view\": {\"d1\": [{\"frame\": 1}]}}") == "keys.json:1:34: view: d1 key 1: has no \"value\"");
  CHECK(errorOf("{\"zbuf-keys\": 1, \"view\": {\"d1\": [{\"frame\": 1, \"value\": 1, \"interpolation\": \"cubic\"}]}}") ==
        "keys.json:1:76: view: d1 key 1: interpolation must be \"linear\" or \"ease\", found \"cubic\"");
  CHECK(errorOf("{\"zbuf-keys\": 1, \"objects\": [{\"object\": \"a\",\n \"translate\": [{\"frame\": 0, \"value\": [1, 2]}]}]}") ==
        "keys.json:2:38: objects 1: translate key 1: value: expected three numbers [x, y, z], found [1,2]");
  CHECK(errorOf("{\"zbuf-keys\": 1, \"objects\": [{\"object\": -1, \"spin\": [{\"frame\": 0, \"value\": 1}]}]}") ==
        "keys.json:1:41: objects 1: expected an object's name, its index from 0, or \"*\", found -1");
  CHECK(errorOf("{\"zbuf-keys\": 1, \"objects\": [{\"object\": \"a\"}]}") ==
        "keys.json:1:30: objects 1: keys nothing (give translate, rotate, spin or scale)");
  CHECK(errorOf("{\"zbuf-keys\": 1, \"objects\": [{\"object\": \"a\", \"axis\": [0, 0, 0], \"spin\": []}]}") ==
        "keys.json:1:54: objects 1: the axis must not be zero");
  CHECK(errorOf("{\"zbuf-keys\": 1, \"triangles\": [{\"spin\": [{\"frame\": 0, \"value\": 1}]}]}") ==
        "keys.json:1:32: triangles 1: has no \"triangle\" (its index, contract section 5)");
  CHECK(errorOf("{\"zbuf-keys\": 1, \"vertices\": [{\"object\": \"*\", \"polygon\": 0, \"vertex\": 0, \"translate\": []}]}") ==
        "keys.json:1:42: vertices 1: a vertex belongs to one object, not \"*\"");
  CHECK(errorOf("{\"zbuf-keys\": 1, \"frames\": [5, 1]}") ==
        "keys.json:1:28: frames: expected [FIRST, LAST], whole numbers with FIRST <= LAST, found [5,1]");
  CHECK(errorOf("{\"zbuf-keys\": 1, \"fps\": 0}") == "keys.json:1:25: fps: expected a number of frames per second in (0, 1000]");
}

TEST_CASE("a keyframe file that cannot be read names itself", "[animation][keyframe-file][errors]") {
  try {
    readKeyframeFile("/nonexistent/keys.json");
    FAIL("no error");
  } catch (const AnimationError& e) {
    CHECK(std::string(e.what()) == "/nonexistent/keys.json: cannot be read");
  }
}

TEST_CASE("the --motion option moves an object over the shutter interval, from time 0 to 1", "[animation][motion]") {
  const Animation a = parseMotionOptions({"ball:move=1,2,3:spin=90,1,0,0:about=0,1,0", "#3:spin=-45", "*:move=0,0,1"});
  REQUIRE(a.objects.size() == 3);
  const ObjectTrack& ball = a.objects[0];
  CHECK(ball.object.name == "ball");
  CHECK(ball.motion.translate.at(0, {}) == glm::dvec3(0));
  CHECK(ball.motion.translate.at(1, {}) == glm::dvec3(1, 2, 3));
  CHECK(ball.motion.translate.at(0.5, {}) == glm::dvec3(0.5, 1, 1.5));
  CHECK(ball.motion.spin.at(1) == 90);
  CHECK(ball.motion.axis == glm::dvec3(1, 0, 0));
  CHECK(ball.motion.pivot == glm::dvec3(0, 1, 0));
  CHECK(a.objects[1].object.index == 3u);
  CHECK(a.objects[1].motion.axis == glm::dvec3(0, 0, 1));
  CHECK_FALSE(a.objects[1].motion.pivot);
  CHECK(a.objects[2].object.all);
}

TEST_CASE("a bad --motion option says what is wrong with it", "[animation][motion][errors]") {
  CHECK(motionError("ball:move=1,2") == "--motion 'ball:move=1,2': move needs three numbers X,Y,Z, found 2");
  CHECK(motionError("ball:move=1,x,2") == "--motion 'ball:move=1,x,2': move: 'x' is not a number");
  CHECK(motionError("ball") == "--motion 'ball': moves nothing (give move=X,Y,Z or spin=DEG)");
  CHECK(motionError(":spin=3") == "--motion ':spin=3': name the object first (NAME, #N or *)");
  CHECK(motionError("#x:spin=3") == "--motion '#x:spin=3': '#x' is not #N with N a whole number from 0");
  CHECK(motionError("ball:turn=3") ==
        "--motion 'ball:turn=3': 'turn=3' is not move=X,Y,Z, spin=DEG[,AX,AY,AZ] or about=X,Y,Z");
  CHECK(motionError("ball:spin=3,0,0") == "--motion 'ball:spin=3,0,0': spin needs DEG or DEG,AX,AY,AZ, found 3 numbers");
  CHECK(motionError("ball:spin=3,0,0,0") == "--motion 'ball:spin=3,0,0,0': the spin axis must not be zero");
  CHECK(motionError("ball:spin=inf") == "--motion 'ball:spin=inf': spin: 'inf' is not a number");
}
