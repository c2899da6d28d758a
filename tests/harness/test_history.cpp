// The history of runs (harness/history.h): runs appended to an SQLite file, read back as a
// trend, and the changes beyond the noise found at the commit that made them.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <unistd.h>

#include "harness/history.h"

namespace fs = std::filesystem;
using namespace zbuf;

namespace {

fs::path freshFile(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("zbuf-history-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::remove(dir / name);
  return dir / name;
}

RunStamp stamp(const std::string& commit) {
  RunStamp s;
  s.commit = commit, s.version = "0.1.0", s.time = "2026-12-23T12:00:00Z";
  s.machine.cpu = "Test CPU", s.machine.cpus = 2, s.machine.kernel = "Linux 6.1", s.machine.host = "testhost";
  return s;
}

// A run of two fill cases, the second failing when `broken`.
ConformResult fillRun(bool broken) {
  ConformResult r;
  for (const char* name : {"fill/a", "fill/b"}) {
    r.cases.push_back({name, "", 1, "visible", r.cases.size()});
    CaseOutcome o;
    o.caseName = name, o.family = "fill", o.driver = "llvmpipe", o.variant = "z24";
    o.comparison.passed = !(broken && std::string(name) == "fill/b");
    o.comparison.verdict = o.comparison.passed ? "pass" : "3 real errors";
    r.outcomes.push_back(o);
  }
  return r;
}

}  // namespace

TEST_CASE("a planted slowdown is named at its commit, and the noise before it is not", "[history][trend]") {
  const unsigned seed = 20261223;
  INFO("seed " << seed);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> noise(0.97, 1.03);  // the shared machine: +-3% per run
  const fs::path file = freshFile("bench.sqlite");
  for (int i = 1; i <= 10; ++i) {
    const double slow = i >= 7 ? 1.30 : 1.0;  // commit c7 made W1 30% slower; W2 never changed
    const double machine = noise(random) * (i % 2 ? 1.0 : 1.15);  // a busier machine moves both renderers
    std::string commit(1, 'c');  // appended: gcc 12's -Wrestrict misreads "c" + std::to_string(i)
    commit += std::to_string(i);
    recordBench(file.string(), stamp(commit),
                {{"W1", 10.0 * slow * machine * noise(random), 9.0, 40.0 * machine},
                 {"W2", 5.0 * machine * noise(random), 4.5, 20.0 * machine}});
  }
  const HistoryTrend t = readTrend(file.string());
  CHECK(t.runs.size() == 10);
  CHECK(t.workloads.size() == 20);
  REQUIRE(t.changes.size() == 1);
  CHECK(t.changes[0].commit == "c7");
  CHECK(t.changes[0].worse);
  CHECK(t.changes[0].what.rfind("W1: ", 0) == 0);
  CHECK(t.changes[0].what.find("% slower (llvmpipe / zbuf ") != std::string::npos);
  // The page names it too, in its table of changes and on its chart.
  const fs::path page = file.parent_path() / "page";
  writeTrendPage(t, page.string());
  std::ifstream in(page / "index.html");
  std::stringstream html;
  html << in.rdbuf();
  CHECK(html.str().find("<td class=\"l\">c7</td>") != std::string::npos);
  CHECK(html.str().find("<h3>W1</h3>\n<svg") != std::string::npos);
  CHECK(html.str().find("fill=\"#d00\"><title>c7: ") != std::string::npos);
}

TEST_CASE("a family that loses a case is a change at the commit that lost it", "[history][trend]") {
  const fs::path file = freshFile("conform.sqlite");
  RunManifest m;
  m.filter = "fill/*", m.drivers = {"llvmpipe"};
  recordConformance(file.string(), stamp("good"), m, fillRun(false));
  recordConformance(file.string(), stamp("good2"), m, fillRun(false));
  recordConformance(file.string(), stamp("bad"), m, fillRun(true));
  CHECK(historyCaseRows(file.string(), "fill/b") == 3);
  const HistoryTrend t = readTrend(file.string());
  REQUIRE(t.changes.size() == 1);
  CHECK(t.changes[0].commit == "bad");
  CHECK(t.changes[0].what == "fill: 2/2 -> 1/2 passing");
  CHECK(t.changes[0].worse);
  CHECK(trendSummary(t).find("worse  bad  fill: 2/2 -> 1/2 passing\n") != std::string::npos);
}

TEST_CASE("a file that is not a history is refused with its name", "[history]") {
  const fs::path file = freshFile("notes.sqlite");
  std::ofstream(file) << "these are my notes, not a database\n";
  CHECK_THROWS_WITH(readTrend(file.string()), Catch::StartsWith(file.string() + ": "));
  CHECK_THROWS_WITH(recordBench(file.string(), stamp("x"), {}), Catch::StartsWith(file.string() + ": "));
  // and it is left as it was
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  CHECK(line == "these are my notes, not a database");
  CHECK_THROWS_WITH(readTrend((file.parent_path() / "none.sqlite").string()), Catch::EndsWith("none.sqlite: not there"));
}
