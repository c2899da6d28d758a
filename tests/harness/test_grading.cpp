// Grading (harness/grading.h) and rosters (harness/roster.h), from results made in memory: a
// case is worth its weight when every comparison of it passed; Gradescope's file has the
// documented fields and its scores add up; the CSV and the file names are safe whatever bytes
// the labels hold; a roster's mistakes are placed at their line and column.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "harness/grading.h"
#include "harness/roster.h"

namespace fs = std::filesystem;
using namespace zbuf;

namespace {

CaseOutcome outcome(const std::string& label, const std::string& caseName, const std::string& driver, bool passed,
                    const std::string& verdict = "") {
  CaseOutcome o;
  o.caseName = caseName, o.renderer = label, o.candidate = true, o.driver = driver, o.seconds = 0.25;
  o.comparison.passed = passed;
  o.comparison.verdict = passed ? "PASS" : verdict;
  return o;
}

// Two candidates over three cases worth 2, 3 and 0.5: alice fails one of the two drivers of
// "b"; bob fails "a"; case "c" could not be drawn at all.
ConformResult classOfTwo() {
  ConformResult r;
  r.cases = {{"fam/a", "", 2, "visible"}, {"fam/b", "", 3, "after_due_date"}, {"fam/c", "", 0.5, "hidden"}};
  r.outcomes = {outcome("alice", "fam/a", "llvmpipe", true),
                outcome("alice", "fam/b", "llvmpipe", true),
                outcome("alice", "fam/b", "softpipe", false, "3 real errors (allowed 0)"),
                outcome("bob", "fam/a", "llvmpipe", false, "killed by signal 11 (Segmentation fault)"),
                outcome("bob", "fam/b", "llvmpipe", true),
                outcome("bob", "fam/b", "softpipe", true)};
  r.errors = {"fam/c: no llvmpipe pictures (cannot read)"};
  return r;
}

fs::path freshFile(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("zbuf-grading-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << text;
  return dir / name;
}

std::string rosterError(const std::string& text) {
  const fs::path file = freshFile("roster.txt", text);
  try {
    (void)readRoster(file.string());
  } catch (const RosterError& e) {
    return std::string(e.what()).substr(file.string().size());
  }
  return "";
}

}  // namespace

TEST_CASE("a case is worth its weight when every comparison of it passed, and nothing otherwise", "[grading]") {
  const std::vector<CandidateScore> s = scoreCandidates(classOfTwo());
  REQUIRE(s.size() == 2);
  CHECK(s[0].label == "alice");
  CHECK(s[0].score == 2);  // b failed against softpipe: all or nothing
  CHECK(s[1].score == 3);
  for (const CandidateScore& c : s) {
    CHECK(c.maxScore == 5.5);  // the case nobody could be judged on still counts, for everyone alike
    REQUIRE(c.cases.size() == 3);
    CHECK(c.cases[2].score == 0);
    CHECK(c.cases[2].output == "NOT JUDGED: fam/c: no llvmpipe pictures (cannot read)");
  }
  CHECK(s[0].cases[1].output == "PASS against llvmpipe\nFAIL against softpipe: 3 real errors (allowed 0)");
  CHECK(s[1].cases[0].output == "FAIL against llvmpipe: killed by signal 11 (Segmentation fault)");
  CHECK(s[0].passed == 1);
}

TEST_CASE("the Gradescope file has the documented fields, and its tests' scores add up to its score", "[grading]") {
  for (const CandidateScore& c : scoreCandidates(classOfTwo())) {
    const nlohmann::json doc = nlohmann::json::parse(gradescopeJson(c));
    CAPTURE(c.label);
    REQUIRE(doc.at("score").is_number());
    REQUIRE(doc.at("tests").is_array());
    CHECK(doc.at("execution_time").is_number_integer());
    CHECK(doc.at("output").get<std::string>().find("score") != std::string::npos);
    double sum = 0, max = 0;
    for (const nlohmann::json& t : doc["tests"]) {
      for (const char* field : {"name", "number", "output", "status", "visibility"}) CHECK(t.at(field).is_string());
      CHECK(t.at("score").is_number());
      CHECK(t.at("max_score").is_number());
      CHECK(t["score"].get<double>() <= t["max_score"].get<double>());
      CHECK((t["status"] == "passed") == (t["score"] == t["max_score"] && t["max_score"].get<double>() > 0));
      const std::string v = t["visibility"];
      CHECK((v == "visible" || v == "hidden" || v == "after_due_date" || v == "after_published"));
      sum += t["score"].get<double>(), max += t["max_score"].get<double>();
    }
    CHECK(sum == doc["score"].get<double>());
    CHECK(max == 5.5);
    CHECK(doc["tests"][1]["visibility"] == "after_due_date");
  }
}

TEST_CASE("a candidate's bytes reach the Gradescope file as valid JSON, escaped", "[grading][hostile]") {
  ConformResult r = classOfTwo();
  r.outcomes[3].comparison.verdict = "exited with status 1: \xff\xfe \x1b[2J";
  const std::vector<CandidateScore> s = scoreCandidates(r);
  const nlohmann::json doc = nlohmann::json::parse(gradescopeJson(s[1]));
  const std::string out = doc["tests"][0]["output"];
  CHECK(out.find('\x1b') == std::string::npos);
  CHECK(out.find("\\xff") != std::string::npos);
}

TEST_CASE("the scores CSV has a row per candidate and a column per case, and no field a spreadsheet runs",
          "[grading][hostile]") {
  ConformResult r = classOfTwo();
  for (CaseOutcome& o : r.outcomes)
    if (o.renderer == "bob") o.renderer = "=HYPERLINK(\"x\")";
  r.cases[0].name = "fam/a,\"quoted\"";
  for (CaseOutcome& o : r.outcomes)
    if (o.caseName == "fam/a") o.caseName = r.cases[0].name;
  const std::string csv = scoresCsv(scoreCandidates(r));
  CHECK(csv == "\"label\",\"fam/a,\"\"quoted\"\"\",\"fam/b\",\"fam/c\",\"total\",\"max\"\r\n"
               "\"alice\",2,0,0,2,5.5\r\n"
               "\"'=HYPERLINK(\"\"x\"\")\",0,3,0,3,5.5\r\n");
}

TEST_CASE("a Gradescope file per candidate is named only through {label}, made safe for a file name", "[grading]") {
  CHECK(gradescopePaths("gs/results.json", {"alice"}) == std::vector<std::string>{"gs/results.json"});
  CHECK_THROWS_WITH(gradescopePaths("gs/results.json", {"alice", "bob"}), Catch::Contains("put {label} in the path"));
  CHECK(gradescopePaths("gs/{label}/results.json", {"alice", "../etc", "a/b", "a_b", ""}) ==
        std::vector<std::string>{"gs/alice/results.json", "gs/_._etc/results.json", "gs/a_b/results.json",
                                 "gs/a_b-2/results.json", "gs/candidate/results.json"});
}

TEST_CASE("a roster gives a candidate a line, skipping comments and blank lines, CR LF or not", "[grading][roster]") {
  const fs::path file = freshFile("roster.txt", "# the class of 2026\r\n\r\nalice ./alice/run\r\n  bob\t"
                                                "/opt/bob/render --fast  \n# carol dropped\n");
  const std::vector<Candidate> c = readRoster(file.string());
  REQUIRE(c.size() == 2);
  CHECK(c[0].label == "alice");
  CHECK(c[0].command == "./alice/run");
  CHECK(c[1].label == "bob");
  CHECK(c[1].command == "/opt/bob/render --fast");
  const std::vector<Candidate> second = shardCandidates(c, 2, 2);
  REQUIRE(second.size() == 1);
  CHECK(second[0].label == "bob");
  CHECK(shardCandidates(c, 3, 3).empty());
}

TEST_CASE("a roster's mistakes are placed at their line and column", "[grading][roster][errors]") {
  CHECK(rosterError("alice ./a\n  bob\n") == ":2:3: expected a label and a command, found only 'bob'");
  CHECK(rosterError("alice ./a\nbob ./b\nalice ./c\n") == ":3:1: the label 'alice' is taken by line 1");
  CHECK(rosterError(std::string("alice ./a\nbob ./b\0x\n", 18)) == ":2:8: a NUL byte: a roster is text");
  CHECK(rosterError("# nobody\n\n") == ": names no candidate (LABEL COMMAND, a line each)");
  CHECK(rosterError("\xff\x1b[2J ./x\n\xff\x1b[2J ./y\n") == ":2:1: the label '\\xff\\x1b[2J' is taken by line 1");
}
