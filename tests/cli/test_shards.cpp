// Sharded conformance runs as a CI job runs them (GNU parallel or a Slurm array of
// `zbuf conform --shard K/N`, then `zbuf conform --merge`): the merge gives the unsharded
// run's verdicts, JUnit and report in suite order, opens after the shards are gone, and
// refuses, naming the folder, every set of shards that is not one complete run.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <sys/stat.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "tests/support/run_zbuf.h"

namespace fs = std::filesystem;
using zbuf::test::outDir;
using zbuf::test::quoted;
using zbuf::test::readText;
using zbuf::test::Run;
using zbuf::test::runZbuf;

namespace {

void writeText(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::trunc) << text; }

// A folder of this test's own, emptied.
fs::path freshDir(const std::string& name) {
  const fs::path dir = outDir() / (name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string shardName(int k) {
  std::string s(1, 's');  // appended: gcc 12's -Wrestrict misreads "s" + std::to_string(k)
  s += std::to_string(k);
  return s;
}

// The case names `zbuf conform --list` prints, in order.
std::vector<std::string> listed(const std::string& args) {
  const fs::path out = outDir() / ("list-" + std::to_string(::getpid()) + ".txt");
  REQUIRE(runZbuf("conform --list " + args, out.string()).status == 0);
  std::vector<std::string> names;
  std::istringstream in(readText(out));
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) names.push_back(line.substr(0, line.find(' ')));
  return names;
}

// Timings and the folders a run was given are what differ between two runs of the same cases.
std::string withoutTimes(std::string text) {
  text = std::regex_replace(text, std::regex(R"( time="[0-9.e+-]*")"), "");
  text = std::regex_replace(text, std::regex(R"(timestamp="[^"]*")"), "");
  return text;
}

// A three-case suite that renders in a moment: two perspective views and a window-space case.
fs::path smallSuite(const fs::path& dir, const std::string& note = "the first view") {
  const fs::path suite = dir / "suite";
  REQUIRE(runZbuf("suite add " + quoted(suite / "view" / "a") + " random:300:seed=1:size=0.2 --size 64x48 --note " +
                  quoted(fs::path(note))).status == 0);
  REQUIRE(runZbuf("suite add " + quoted(suite / "view" / "b") + " random:300:seed=2:size=0.2 --size 64x48 --rx 20")
              .status == 0);
  REQUIRE(runZbuf("suite add " + quoted(suite / "window" / "strips") +
                  " pattern:strips --projection clip-space --size 64x48").status == 0);
  return suite;
}

// Writes `text` as the run's results.json and forges its manifest's fingerprint to match, as a
// hostile shard would (FNV-1a, harness/run_manifest.h), so that what is checked is the text.
void forgeResults(const fs::path& runDir, const std::string& text) {
  writeText(runDir / "results.json", text);
  auto manifest = nlohmann::json::parse(readText(runDir / "run.json"));
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  manifest["results_hash"] = hex;
  writeText(runDir / "run.json", manifest.dump());
}

}  // namespace

TEST_CASE("K of N shards list every case of the bundled suite exactly once, for N from 1 to 8", "[cli][shards]") {
  const std::vector<std::string> all = listed("");
  REQUIRE(all.size() > 8);
  for (int n = 1; n <= 8; ++n) {
    std::multiset<std::string> seen;
    for (int k = 1; k <= n; ++k)
      for (const std::string& name : listed("--shard " + std::to_string(k) + "/" + std::to_string(n))) seen.insert(name);
    INFO("N = " << n);
    CHECK(seen.size() == all.size());
    for (const std::string& name : all) CHECK(seen.count(name) == 1);
  }
}

#ifdef ZBUF_HAVE_REFERENCE
TEST_CASE("three shards merged give the unsharded run's verdicts, JUnit and report, and open without the shards",
          "[cli][shards][merge]") {
  const fs::path dir = freshDir("shards-equal");
  const std::string args = "conform --filter 'de*/*' --driver llvmpipe";
  REQUIRE(listed("--filter 'de*/*'").size() >= 5);
  REQUIRE(runZbuf(args + " --out " + quoted(dir / "whole") + " --junit " + quoted(dir / "whole.xml")).status == 0);
  std::string parts;
  for (int k = 1; k <= 3; ++k) {
    // Into scratch folders that are deleted after the merge, as a node's scratch disk is.
    const fs::path part = dir / "scratch" / shardName(k);
    REQUIRE(runZbuf(args + " --shard " + std::to_string(k) + "/3 --out " + quoted(part)).status == 0);
    parts += " " + quoted(part);
  }
  // Given out of order: the merge puts them back.
  const fs::path mergedLog = dir / "merged.txt";
  REQUIRE(runZbuf("conform --merge " + quoted(dir / "scratch" / "s3") + " " + quoted(dir / "scratch" / "s1") + " " +
                      quoted(dir / "scratch" / "s2") + " --out " + quoted(dir / "merged") + " --junit " +
                      quoted(dir / "merged.xml"), mergedLog.string()).status == 0);
  fs::remove_all(dir / "scratch");
  CHECK(withoutTimes(readText(dir / "merged.xml")) == withoutTimes(readText(dir / "whole.xml")));
  const std::string whole = readText(dir / "whole" / "index.html"), merged = readText(dir / "merged" / "index.html");
  CHECK(merged == whole);
  const auto wholeJson = nlohmann::json::parse(readText(dir / "whole" / "results.json"));
  const auto mergedJson = nlohmann::json::parse(readText(dir / "merged" / "results.json"));
  CHECK(mergedJson["cases"] == wholeJson["cases"]);
  REQUIRE(mergedJson["outcomes"].size() == wholeJson["outcomes"].size());
  for (std::size_t i = 0; i < wholeJson["outcomes"].size(); ++i) {
    CHECK(mergedJson["outcomes"][i]["case"] == wholeJson["outcomes"][i]["case"]);
    CHECK(mergedJson["outcomes"][i]["variant"] == wholeJson["outcomes"][i]["variant"]);
  }
  // Every picture the merged report shows is in its own folder.
  std::size_t pictures = 0;
  const std::regex src(R"re(src="([^"]+)")re");
  for (auto it = std::sregex_iterator(merged.begin(), merged.end(), src); it != std::sregex_iterator(); ++it) {
    const std::string file = (*it)[1];
    INFO(file);
    CHECK(file.find("..") == std::string::npos);
    CHECK(fs::is_regular_file(dir / "merged" / file));
    ++pictures;
  }
  CHECK(pictures > 10);
  const auto manifest = nlohmann::json::parse(readText(dir / "merged" / "run.json"));
  CHECK(manifest["kind"] == "merge");
  CHECK(manifest["finished"] == true);
  CHECK(manifest["merged_from"].size() == 3);
}

TEST_CASE("a merge refuses missing, repeated, unfinished, changed, mixed-suite and mixed-N shards, naming the folder",
          "[cli][shards][merge]") {
  const fs::path dir = freshDir("shards-refused");
  const fs::path suite = smallSuite(dir);
  const std::string run = "conform --suite " + quoted(suite) + " --driver llvmpipe";
  for (int k = 1; k <= 3; ++k)
    REQUIRE(runZbuf(run + " --shard " + std::to_string(k) + "/3 --out " + quoted(dir / shardName(k))).status == 0);
  const fs::path s1 = dir / "s1", s2 = dir / "s2", s3 = dir / "s3";
  auto merge = [&](const std::vector<fs::path>& shards) {
    std::string args = "conform --merge";
    for (const fs::path& s : shards) {
      args += ' ';
      args += quoted(s);
    }
    return runZbuf(args + " --out " + quoted(dir / "merged"));
  };
  REQUIRE(merge({s1, s2, s3}).status == 0);

  SECTION("a missing shard") {
    const Run r = merge({s1, s3});
    CHECK(r.status == 2);
    CHECK(r.err.find("shard 2/3 of suite (filter '*', llvmpipe) is missing: the merge was given 2 of the 3 shards") !=
          std::string::npos);
  }
  SECTION("a shard given twice, or a copy of one") {
    fs::copy(s2, dir / "s2-copy", fs::copy_options::recursive);
    const Run r = merge({s1, s2, dir / "s2-copy", s3});
    CHECK(r.status == 2);
    CHECK(r.err.find((dir / "s2-copy").string() + ": shard 2/3 again (" + s2.string() + " holds it too)") !=
          std::string::npos);
    CHECK(merge({s1, s2, s2, s3}).status == 2);
  }
  SECTION("a shard whose run did not finish, as a killed run leaves it") {
    const fs::path manifest = s3 / "run.json";
    std::string text = readText(manifest);
    text.replace(text.find("\"finished\": true"), 16, "\"finished\": false");
    writeText(manifest, text);
    const Run r = merge({s1, s2, s3});
    CHECK(r.status == 2);
    CHECK(r.err.find(s3.string() + ": shard 3/3 of suite (filter '*', llvmpipe) did not finish") != std::string::npos);
    CHECK(r.err.find("run shard 3/3 again") != std::string::npos);
  }
  SECTION("a shard whose results changed after it finished, or that has no manifest") {
    std::string text = readText(s1 / "results.json");
    text.replace(text.find("\"passed\": true"), 14, "\"passed\": false");
    writeText(s1 / "results.json", text);
    fs::remove(s2 / "run.json");
    const Run r = merge({s1, s2, s3});
    CHECK(r.status == 2);
    CHECK(r.err.find(s1.string() + ": its results.json is not the one its run wrote") != std::string::npos);
    CHECK(r.err.find((s2 / "run.json").string() + ": not there") != std::string::npos);
  }
  SECTION("a stale shard of an earlier version of the suite") {
    const fs::path other = smallSuite(dir / "edited", "the first view, edited");
    REQUIRE(runZbuf("conform --suite " + quoted(other) + " --driver llvmpipe --shard 3/3 --out " +
                    quoted(dir / "stale")).status == 0);
    const Run r = merge({s1, s2, dir / "stale"});
    CHECK(r.status == 2);
    CHECK(r.err.find((dir / "stale").string() + ": not a shard of the same run as " + s1.string() +
                     ": its suites are suite ") != std::string::npos);
  }
  SECTION("shards of different counts, filters or drivers") {
    REQUIRE(runZbuf(run + " --shard 2/2 --out " + quoted(dir / "half")).status == 0);
    REQUIRE(runZbuf(run + " --filter 'view/*' --shard 3/3 --out " + quoted(dir / "filtered")).status == 0);
    const Run r = merge({s1, dir / "half", dir / "filtered"});
    CHECK(r.status == 2);
    CHECK(r.err.find((dir / "half").string() + ": not a shard of the same run as " + s1.string() +
                     ": it is one of 2 shards, not of 3") != std::string::npos);
    CHECK(r.err.find((dir / "filtered").string() + ": not a shard of the same run as " + s1.string() +
                     ": its filter is 'view/*', not '*'") != std::string::npos);
  }
  SECTION("a merge given as a shard, and a merge into one of its shards") {
    const Run r = runZbuf("conform --merge " + quoted(dir / "merged") + " --out " + quoted(dir / "merged-again"));
    CHECK(r.status == 2);
    CHECK(r.err.find((dir / "merged").string() + ": is a merge of 3 shards already") != std::string::npos);
    const Run into = runZbuf("conform --merge " + quoted(s1) + " " + quoted(s2) + " " + quoted(s3) + " --out " + quoted(s1));
    CHECK(into.status == 2);
    CHECK(into.err.find(s1.string() + ": is the merge's --out too") != std::string::npos);
  }
  SECTION("two shards into one folder") {
    const Run r = runZbuf(run + " --shard 2/3 --out " + quoted(s1));
    CHECK(r.status == 2);
    CHECK(r.err.find(s1.string() + ": holds the results of another run (shard 1/3 of suite (filter '*', llvmpipe)); "
                                   "this is shard 2/3 of suite (filter '*', llvmpipe). Give another --out, or --force "
                                   "to replace them") != std::string::npos);
    // The first shard's results are still there, and still merge.
    CHECK(merge({s1, s2, s3}).status == 0);
    // --force replaces them; rerunning the same shard needs no --force.
    CHECK(runZbuf(run + " --shard 1/3 --out " + quoted(s1)).status == 0);
    CHECK(runZbuf(run + " --shard 2/3 --out " + quoted(s1) + " --force").status == 0);
    CHECK(merge({s1, s2, s3}).status == 2);
  }
}

TEST_CASE("a shard folder is data: links, FIFOs and hostile results are refused without reading or hanging",
          "[cli][shards][merge][untrusted]") {
  const fs::path dir = freshDir("shards-hostile");
  const fs::path suite = smallSuite(dir);
  const std::string run = "conform --suite " + quoted(suite) + " --driver llvmpipe";
  REQUIRE(runZbuf(run + " --out " + quoted(dir / "whole")).status == 0);
  const fs::path results = dir / "whole" / "results.json";
  const std::string good = readText(results);
  auto merged = [&] { return runZbuf("conform --merge " + quoted(dir / "whole") + " --out " + quoted(dir / "merged")); };

  SECTION("results.json as a link to a secret") {
    writeText(dir / "secret.txt", "root:the secret\n");
    fs::remove(results);
    fs::create_symlink(dir / "secret.txt", results);
    const Run r = merged();
    CHECK(r.status == 2);
    CHECK(r.err.find("is a symbolic link, which is not followed") != std::string::npos);
    CHECK(r.err.find("the secret") == std::string::npos);
  }
  SECTION("results.json as a FIFO") {
    fs::remove(results);
    REQUIRE(::mkfifo(results.c_str(), 0600) == 0);
    const Run r = merged();  // would block for ever if it were opened for reading as a file
    CHECK(r.status == 2);
    CHECK(r.err.find("not a regular file") != std::string::npos);
  }
  SECTION("an outcome whose folder leaves the shard") {
    // Its manifest is made to agree, as a hostile shard would make it.
    std::string text = good;
    const std::string from = "\"folder\": \"cases/view/a\"";
    REQUIRE(text.find(from) != std::string::npos);
    text.replace(text.find(from), from.size(), "\"folder\": \"../../../etc\"");
    writeText(results, text);
    const Run fingerprint = runZbuf("conform --merge " + quoted(dir / "whole") + " --out " + quoted(dir / "m2"));
    CHECK(fingerprint.err.find("is not the one its run wrote") != std::string::npos);
    // With the fingerprint forged too, the folder itself is refused.
    forgeResults(dir / "whole", text);
    const Run r = merged();
    CHECK(r.status == 2);
    CHECK(r.err.find("names a folder or file outside its case's folder") != std::string::npos);
  }
  SECTION("fields of the wrong type") {
    std::string text = good;
    const std::size_t at = text.find("\"width\": ");
    REQUIRE(at != std::string::npos);
    text.replace(at, 9, "\"width\": \"wide\", \"x\": ");
    forgeResults(dir / "whole", text);
    const Run r = merged();
    CHECK(r.status == 2);
    CHECK(r.err.find((dir / "whole" / "results.json").string() + ": ") != std::string::npos);
    CHECK(r.err.find("type must be number") != std::string::npos);
  }
  SECTION("a picture in the shard that is a link") {
    const fs::path picture = dir / "whole" / "cases" / "view" / "a" / "llvmpipe.png";
    REQUIRE(fs::is_regular_file(picture));
    fs::remove(picture);
    writeText(dir / "secret.txt", "the secret");
    fs::create_symlink(dir / "secret.txt", picture);
    CHECK(merged().status == 0);
    CHECK_FALSE(fs::exists(dir / "merged" / "cases" / "view" / "a" / "llvmpipe.png"));
    CHECK(fs::is_regular_file(dir / "merged" / "cases" / "view" / "b" / "llvmpipe.png"));
  }
}
#endif

#ifdef ZBUF_HAVE_REFERENCE
TEST_CASE("the GNU parallel recipe runs every shard at once and its merge gives the unsharded verdict",
          "[cli][shards][cluster]") {
  if (std::system("command -v parallel > /dev/null 2>&1") != 0) {
    WARN("skipped: GNU parallel is not installed (scripts/setup-deps installs it)");
    return;
  }
  const fs::path dir = freshDir("shards-parallel");
  const fs::path recipe = fs::path(ZBUF_SOURCE_DIR) / "examples" / "cluster" / "parallel-conform.sh";
  const std::string zbuf = std::string("ZBUF=") + quoted(ZBUF_EXE) + " ";
  const fs::path log = dir / "parallel.txt";
  const std::string run = zbuf + quoted(recipe) + " 4 " + quoted(dir / "run") + " --filter 'de*/*' --driver llvmpipe";
  REQUIRE(std::system((run + " > " + quoted(log) + " 2>&1").c_str()) == 0);
  INFO(readText(log));
  REQUIRE(runZbuf("conform --filter 'de*/*' --driver llvmpipe --out " + quoted(dir / "whole") + " --junit " +
                  quoted(dir / "whole.xml")).status == 0);
  CHECK(withoutTimes(readText(dir / "run" / "merged" / "junit.xml")) == withoutTimes(readText(dir / "whole.xml")));
  CHECK(readText(log).find("16 passed, 0 failed") != std::string::npos);
  // A shard lost on the way (its node died): the recipe's merge refuses, naming it, with exit 2.
  fs::remove_all(dir / "run" / "shard-3");
  const std::string merge = "conform --merge " + quoted(dir / "run" / "shard-1") + " " + quoted(dir / "run" / "shard-2") +
                            " " + quoted(dir / "run" / "shard-3") + " " + quoted(dir / "run" / "shard-4") + " --out " +
                            quoted(dir / "run" / "merged");
  const Run lost = runZbuf(merge);
  CHECK(lost.status == 2);
  CHECK(lost.err.find((dir / "run" / "shard-3" / "run.json").string() + ": not there") != std::string::npos);
}
#endif
