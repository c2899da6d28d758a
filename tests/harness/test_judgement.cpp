// The verdict of one conformance comparison (harness/judgement.h), judged from renders in
// memory: no suite, no files, no OpenGL. Each rule that can fail a comparison fails it with its
// reason, and a candidate is judged by its pictures alone.
#include <catch2/catch.hpp>

#include "harness/judgement.h"
#include "tests/support/window_scene.h"

using namespace zbuf;
using zbuf::test::WindowScene;

namespace {

struct Judged {
  WindowScene scene{32, 32};
  ConformanceCase c;
  RenderResult ours, ref;
  std::vector<RenderResult> none;

  Judged() {
    scene.add({2, 2}, {30, 3}, {15, 28}, 0.3f, 0.4f, 0.5f);
    c.name = "synthetic";
    c.soup = scene.soup;
    c.colorMode = ColorMode::Id;
    c.job = scene.job();
    ours = ref = scene.render(ColorMode::Id);
  }
  Comparison judge(bool candidate = false, const std::string& failure = "") const {
    JudgementInput in;
    in.c = &c, in.candidate = candidate, in.failure = failure;
    in.ours = &ours, in.oursPasses = &none, in.ref = &ref, in.refPasses = &none;
    in.refCounts = ref.counts;
    in.matrixDifference = 0;
    return zbuf::judge(in);
  }
};

}  // namespace

TEST_CASE("the same picture and counts pass, with no real error", "[harness][judgement]") {
  const Judged j;
  const Comparison v = j.judge();
  CHECK(v.passed);
  CHECK(v.realErrors() == 0);
  CHECK(v.matching == v.pixels);
}

TEST_CASE("counts the reference sees that differ fail the comparison, and say which", "[harness][judgement]") {
  Judged j;
  j.ours.counts.outside += 1;
  const Comparison v = j.judge();
  CHECK_FALSE(v.passed);
  CHECK(v.verdict.starts_with("counts differ: outside "));
  // A candidate reports no counts: its pictures alone are judged.
  CHECK(j.judge(true).passed);
}

TEST_CASE("fragments written must equal the occlusion query's against llvmpipe in z24", "[harness][judgement]") {
  Judged j;
  j.ours.counts.fragmentsWritten += 3;
  const Comparison v = j.judge();
  CHECK_FALSE(v.passed);
  CHECK(v.verdict.find("fragments written differ") != std::string::npos);
}

TEST_CASE("a matrix package off OpenGL's by more than its tolerance fails", "[harness][judgement]") {
  Judged j;
  JudgementInput in;
  in.c = &j.c, in.ours = &j.ours, in.oursPasses = &j.none, in.ref = &j.ref, in.refPasses = &j.none;
  in.refCounts = j.ref.counts;
  in.matrixDifference = 2 * matrixTolerance(j.c);
  const Comparison v = judge(in);
  CHECK_FALSE(v.passed);
  CHECK(v.verdict.starts_with("the matrix package differs"));
  in.matrixDifference = matrixTolerance(j.c) / 2;
  CHECK(judge(in).passed);
}

TEST_CASE("a renderer that gave nothing to compare fails with its reason, sized as the case", "[harness][judgement]") {
  const Judged j;
  const Comparison v = j.judge(true, "exited with status 1: no such scene");
  CHECK_FALSE(v.passed);
  CHECK(v.verdict == "exited with status 1: no such scene");
  CHECK(v.width == 32);
  CHECK(v.height == 32);
}

TEST_CASE("a missing triangle in the picture is a real error the verdict names", "[harness][judgement]") {
  Judged j;
  std::fill(j.ours.rgb.begin(), j.ours.rgb.end(), 0);
  std::fill(j.ours.depth.begin(), j.ours.depth.end(), 1.0f);
  std::fill(j.ours.depthZ24.begin(), j.ours.depthZ24.end(), kZ24Max);
  const Comparison v = j.judge(true);
  CHECK_FALSE(v.passed);
  CHECK(v.missing > 0);
}
