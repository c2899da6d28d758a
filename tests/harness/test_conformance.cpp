// The conformance suites: every case of the bundled suite (suites/bundled, harness/suite.h),
// rendered by zbuf in z24 and f32 and by OSMesa, compared under the bar of each (driver,
// format) pair (suites/bundled/suite.json). Against llvmpipe the bar is exact agreement in z24;
// against softpipe, no missing, extra or wrong triangle. Supersampled cases are held to it in
// every pass, and against llvmpipe their averages must be equal too. Each test prints its counts.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <thread>

#include "harness/conformance_report.h"
#include "harness/conformance_run.h"

using namespace zbuf;

namespace {

void runFamily(const std::string& family, ReferenceDriver driver) {
  ConformOptions o;
  o.filter = family + "/*";
  o.drivers = {driver};
  o.context.sourceDir = ZBUF_SOURCE_DIR;
  o.workerProgram = ZBUF_EXE;
  o.outDir = (std::filesystem::temp_directory_path() / ("zbuf-conformance-test-" + family + "-" + driverName(driver))).string();
  const ConformResult r = runConformance(o);
  INFO(summaryTable(r));
  CHECK(r.errors.empty());
  CHECK(r.outcomes.size() >= 2);
  for (const CaseOutcome& out : r.outcomes) {
    CAPTURE(out.caseName, out.driver, out.depthFormat, out.comparison.verdict);
    CHECK(out.comparison.passed);
    CHECK(out.comparison.realErrors() == 0);
    if (driver == ReferenceDriver::Llvmpipe) CHECK(out.comparison.edge == 0);
    if (driver == ReferenceDriver::Llvmpipe && out.depthFormat == "z24") CHECK(out.comparison.matching == out.comparison.pixels);
  }
}

}  // namespace

TEST_CASE("fill-rule cases agree with llvmpipe exactly", "[conformance][fill][llvmpipe]") { runFamily("fill", ReferenceDriver::Llvmpipe); }
TEST_CASE("fill-rule cases have no real error against softpipe", "[conformance][fill][softpipe]") { runFamily("fill", ReferenceDriver::Softpipe); }
TEST_CASE("degenerate cases agree with llvmpipe exactly", "[conformance][degenerate][llvmpipe]") { runFamily("degenerate", ReferenceDriver::Llvmpipe); }
TEST_CASE("degenerate cases have no real error against softpipe", "[conformance][degenerate][softpipe]") { runFamily("degenerate", ReferenceDriver::Softpipe); }
TEST_CASE("frustum-boundary cases agree with llvmpipe exactly", "[conformance][frustum][llvmpipe]") { runFamily("frustum", ReferenceDriver::Llvmpipe); }
TEST_CASE("frustum-boundary cases have no real error against softpipe", "[conformance][frustum][softpipe]") { runFamily("frustum", ReferenceDriver::Softpipe); }
TEST_CASE("depth cases agree with llvmpipe exactly", "[conformance][depth][llvmpipe]") { runFamily("depth", ReferenceDriver::Llvmpipe); }
TEST_CASE("depth cases have no real error against softpipe", "[conformance][depth][softpipe]") { runFamily("depth", ReferenceDriver::Softpipe); }
TEST_CASE("scale cases agree with llvmpipe exactly", "[conformance][scale][llvmpipe]") { runFamily("scale", ReferenceDriver::Llvmpipe); }
TEST_CASE("scale cases have no real error against softpipe", "[conformance][scale][softpipe]") { runFamily("scale", ReferenceDriver::Softpipe); }

TEST_CASE("supersampled cases agree with llvmpipe in every pass and in the average", "[conformance][supersampling][llvmpipe]") { runFamily("supersampling", ReferenceDriver::Llvmpipe); }
TEST_CASE("supersampled cases have no real error against softpipe in any pass", "[conformance][supersampling][softpipe]") { runFamily("supersampling", ReferenceDriver::Softpipe); }

TEST_CASE("parallel projections agree with llvmpipe exactly", "[conformance][projection][llvmpipe]") { runFamily("projection", ReferenceDriver::Llvmpipe); }
TEST_CASE("parallel projections have no real error against softpipe", "[conformance][projection][softpipe]") { runFamily("projection", ReferenceDriver::Softpipe); }

TEST_CASE("clipped cases agree with llvmpipe exactly", "[conformance][clip][llvmpipe]") { runFamily("clip", ReferenceDriver::Llvmpipe); }
TEST_CASE("clipped cases have no real error against softpipe", "[conformance][clip][softpipe]") { runFamily("clip", ReferenceDriver::Softpipe); }

TEST_CASE("smooth-shaded cases agree with llvmpipe, colours within 1 inside triangles", "[conformance][shading][llvmpipe]") { runFamily("shading", ReferenceDriver::Llvmpipe); }
TEST_CASE("smooth-shaded cases have no real error against softpipe", "[conformance][shading][softpipe]") { runFamily("shading", ReferenceDriver::Softpipe); }

TEST_CASE("a filter and shards select disjoint slices that cover the cases", "[conformance]") {
  ConformOptions o;
  o.context.sourceDir = ZBUF_SOURCE_DIR;
  o.workerProgram = ZBUF_EXE;
  const std::vector<Suite> suites = loadSuites(o);
  const auto all = selectCases(suites, "*", 1, 1);
  std::size_t total = 0;
  for (int k = 1; k <= 3; ++k) total += selectCases(suites, "*", k, 3).size();
  CHECK(total == all.size());
  CHECK(selectCases(suites, "fill/*", 1, 1).size() >= 5);
  CHECK(selectCases(suites, "nothing*", 1, 1).empty());
  CHECK(globMatch("de*/e?ge-on", "degenerate/edge-on"));
  CHECK_FALSE(globMatch("fill/*", "depth/near-far"));
}

// A reference child is a new program, not a fork of this one: after a first run this process
// holds OpenEXR's and OpenImageIO's worker threads (it read the children's EXR files), and a
// forked child that wrote EXR waited for ever on a pool whose threads it did not have.
TEST_CASE("a second conformance run in one process finishes: its reference children start clean",
          "[conformance][process]") {
  ConformOptions o;
  o.filter = "depth/*";
  o.drivers = {ReferenceDriver::Llvmpipe};
  o.context.sourceDir = ZBUF_SOURCE_DIR;
  o.workerProgram = ZBUF_EXE;
  o.outDir = (std::filesystem::temp_directory_path() / "zbuf-conformance-test-twice").string();
  auto done = std::make_shared<std::atomic<int>>(0);
  // A hang fails the test in minutes, named, instead of at CTest's time limit.
  std::thread([done] {
    for (int s = 0; s < 240 && *done < 2; ++s) std::this_thread::sleep_for(std::chrono::seconds(1));
    if (*done < 2) {
      std::fprintf(stderr, "FAILED: conformance run %d of 2 did not finish in 240 s\n", done->load() + 1);
      std::_Exit(1);
    }
  }).detach();
  for (int run = 0; run < 2; ++run) {
    const ConformResult r = runConformance(o);
    CHECK(r.errors.empty());
    CHECK(r.passed());
    ++*done;
  }
}
