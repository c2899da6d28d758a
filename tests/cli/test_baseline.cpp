// `zbuf conform --baseline` as a CI job uses it: this run against the last good one, each case
// still passing, still failing, regressed, fixed, new or gone, the job failing only on what got
// worse (or on any failure with --strict), and the report opening with the regressions; and
// --history, which keeps every run in an SQLite file for the trend page.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <sqlite3.h>

#include "tests/support/run_zbuf.h"

namespace fs = std::filesystem;
using zbuf::test::outDir;
using zbuf::test::quoted;
using zbuf::test::readText;
using zbuf::test::Run;
using zbuf::test::runZbuf;

#ifdef ZBUF_HAVE_REFERENCE
namespace {

// A candidate that draws with `zbuf render`, except that it fails (exits 3 without a picture)
// for the case whose width is `broken` (each case has a width of its own; a candidate sees its
// arguments, not the case's name).
fs::path candidate(const fs::path& dir, const std::string& name, int broken) {
  const fs::path file = dir / (name + ".sh");
  std::ofstream(file) << "#!/bin/sh\ncase \"$*\" in *\"--size " << broken << "x36\"*) exit 3;; esac\nexec '" << ZBUF_EXE
                      << "' render \"$@\"\n";
  fs::permissions(file, fs::perms::owner_all);
  return file;
}

void addCase(const fs::path& suite, const std::string& name, int seed) {
  REQUIRE(runZbuf("suite add " + quoted(suite / name) + " random:200:seed=" + std::to_string(seed) +
                  ":size=0.2 --size " + std::to_string(40 + seed) + "x36").status == 0);
}

}  // namespace

TEST_CASE("a run against its baseline names each regressed, fixed, new and gone case and fails only on regressions",
          "[cli][baseline]") {
  const fs::path dir = outDir() / ("baseline-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path suite = dir / "suite";
  addCase(suite, "view/a", 1);
  addCase(suite, "view/b", 2);
  addCase(suite, "view/c", 3);
  // The last good run: view/a fails, the others pass.
  const std::string before = "conform --suite " + quoted(suite) + " --label mine --candidate " +
                             quoted(candidate(dir, "before", 41));  // view/a
  REQUIRE(runZbuf(before + " --out " + quoted(dir / "main")).status == 1);

  // Since then: view/a is fixed, view/b regressed, view/d is new, view/c is gone.
  fs::remove(suite / "view" / "c.json");
  addCase(suite, "view/d", 4);
  const std::string after = "conform --suite " + quoted(suite) + " --label mine --candidate " +
                            quoted(candidate(dir, "after", 42));  // view/b
  const fs::path log = dir / "after.txt";
  const Run r = runZbuf(after + " --out " + quoted(dir / "branch") + " --baseline " + quoted(dir / "main"), log.string());
  CHECK(r.status == 1);
  const std::string out = readText(log);
  INFO(out);
  // The summary comes first, before the table.
  CHECK(out.rfind("since the baseline (" + (dir / "main").string() + ": a run of suite (filter '*', llvmpipe, 1 "
                  "candidate), zbuf ", 0) == 0);
  CHECK(out.find("): 1 regressed, 1 fixed, 1 new, 1 gone, 0 still failing, 0 still passing\n") != std::string::npos);
  CHECK(out.find("  regressed: view/b [mine] (") != std::string::npos);
  CHECK(out.find("  fixed: view/a [mine] (was: ") != std::string::npos);
  CHECK(out.find("  new: view/d [mine]\n") != std::string::npos);
  CHECK(out.find("  gone: view/c [mine]\n") != std::string::npos);
  // The report opens with the regressions.
  const std::string html = readText(dir / "branch" / "index.html");
  const std::size_t since = html.find("<h2>Since the baseline</h2>");
  REQUIRE(since != std::string::npos);
  CHECK(since < html.find("<h2>Candidates</h2>"));
  CHECK(html.find("<td class=\"l fail\">regressed</td><td class=\"l\"><a href=\"#case-view/b\">view/b [mine]</a>") >
        since);

  // Against that run (given as its results.json, under another name, as a CI artifact is):
  // nothing got worse, so the job passes though view/b still fails, unless --strict.
  fs::copy_file(dir / "branch" / "results.json", dir / "last-good.json");
  const fs::path again = dir / "again.txt";
  CHECK(runZbuf(after + " --out " + quoted(dir / "again") + " --baseline " + quoted(dir / "last-good.json"),
                again.string()).status == 0);
  CHECK(readText(again).find("0 regressed, 0 fixed, 0 new, 0 gone, 1 still failing, 2 still passing") !=
        std::string::npos);
  CHECK(runZbuf(after + " --out " + quoted(dir / "again") + " --baseline " + quoted(dir / "last-good.json") +
                " --strict").status == 1);
  // Only the cases this run asked for are compared: a filter's other cases are not gone.
  const fs::path filtered = dir / "filtered.txt";
  CHECK(runZbuf(after + " --filter 'view/d' --out " + quoted(dir / "filtered") + " --baseline " +
                quoted(dir / "branch"), filtered.string()).status == 0);
  CHECK(readText(filtered).find("0 regressed, 0 fixed, 0 new, 0 gone, 0 still failing, 1 still passing") !=
        std::string::npos);
}

TEST_CASE("a baseline that is not there or not results is refused before the run starts", "[cli][baseline]") {
  const fs::path dir = outDir() / ("baseline-bad-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Run missing = runZbuf("conform --filter 'degenerate/*' --out " + quoted(dir / "out") + " --baseline " +
                              quoted(dir / "nothing"));
  CHECK(missing.status == 2);
  CHECK(missing.err.find("zbuf: --baseline: " + (dir / "nothing").string() + ": not there") == 0);
  CHECK_FALSE(fs::exists(dir / "out" / "results.json"));
  std::ofstream(dir / "notes.json") << "{\"errors\": [], \"outcomes\": [{\"case\": 7}]}";
  const Run wrong = runZbuf("conform --filter 'degenerate/*' --out " + quoted(dir / "out") + " --baseline " +
                            quoted(dir / "notes.json"));
  CHECK(wrong.status == 2);
  CHECK(wrong.err.find("zbuf: --baseline: " + (dir / "notes.json").string() + ": [json.exception.type_error") == 0);
  CHECK(runZbuf("conform --filter 'degenerate/*' --strict").status == 2);
}
#endif

#ifdef ZBUF_HAVE_REFERENCE
TEST_CASE("two conform runs and a bench run kept with --history give a row per case per run and a trend page",
          "[cli][history]") {
  const fs::path dir = outDir() / ("history-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "history.sqlite";
  for (int k = 0; k < 2; ++k)
    REQUIRE(runZbuf("conform --filter 'degenerate/*' --driver llvmpipe --out " + quoted(dir / "out") + " --history " +
                    quoted(file)).status == 0);
  REQUIRE(runZbuf("bench --workload W1 --frames 2 --warmup 0 --reference --history " + quoted(file)).status == 0);
  // Read with SQLite itself, not with zbuf's reader.
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK);
  auto count = [&](const std::string& sql) {
    sqlite3_stmt* s = nullptr;
    REQUIRE(sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) == SQLITE_OK);
    REQUIRE(sqlite3_step(s) == SQLITE_ROW);
    const long long n = sqlite3_column_int64(s, 0);
    sqlite3_finalize(s);
    return n;
  };
  CHECK(count("SELECT COUNT(*) FROM runs") == 3);
  for (const char* name : {"degenerate/edge-on", "degenerate/subpixel", "degenerate/zero-area-3d"}) {
    INFO(name);
    CHECK(count(std::string("SELECT COUNT(*) FROM cases WHERE name = '") + name + "'") == 2);
    CHECK(count(std::string("SELECT COUNT(*) FROM cases WHERE passed = 1 AND name = '") + name + "'") == 2);
  }
  CHECK(count("SELECT COUNT(*) FROM comparisons") == 2 * 3 * 2);  // two runs, three cases, two depth formats
  CHECK(count("SELECT COUNT(*) FROM timings WHERE workload = 'W1' AND reference_median_ms > 0") == 1);
  CHECK(count("SELECT COUNT(*) FROM runs WHERE commit_id = '' OR kernel = '' OR cpu = ''") == 0);
  sqlite3_close(db);
  const fs::path log = dir / "history.txt";
  REQUIRE(runZbuf("history " + quoted(file) + " --html " + quoted(dir / "trend"), log.string()).status == 0);
  CHECK(readText(log).find("3 runs (2 conformance, 1 bench)") == 0);
  const std::string page = readText(dir / "trend" / "index.html");
  CHECK(page.find("<td class=\"l\">degenerate</td><td class=\"all\">3/3</td><td class=\"all\">3/3</td>") !=
        std::string::npos);
  CHECK(page.find("<h3>W1</h3>") != std::string::npos);
  // Not a history: refused with the file's name, and left alone.
  std::ofstream(dir / "notes.txt") << "notes\n";
  const Run bad = runZbuf("history " + quoted(dir / "notes.txt"));
  CHECK(bad.status == 2);
  CHECK(bad.err.find("zbuf: " + (dir / "notes.txt").string() + ": ") == 0);
  CHECK(readText(dir / "notes.txt") == "notes\n");
}
#endif
