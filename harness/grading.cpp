// Grading: scores from a run's verdicts, and the files a course takes them in. See grading.h.
#include "harness/grading.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "renderer/math/decimal.h"
#include "renderer/scene/printable.h"

namespace zbuf {
namespace {

// A score as a person writes it: 2.5, 10, not 2.5000000000000001 or 1e+01.
std::string number(double v) { return roundTripDecimal(v); }

}  // namespace

std::vector<CandidateScore> scoreCandidates(const ConformResult& r) {
  std::vector<CandidateScore> out;
  for (const CaseOutcome& o : r.outcomes)
    if (o.candidate && std::none_of(out.begin(), out.end(), [&](const CandidateScore& c) { return c.label == o.renderer; }))
      out.push_back({o.renderer, {}, 0, 0, 0, 0});
  // An older results.json names no cases: those its outcomes name then, weight 1 each.
  std::vector<CaseInfo> cases = r.cases;
  for (const CaseOutcome& o : r.outcomes)
    if (std::none_of(cases.begin(), cases.end(), [&](const CaseInfo& c) { return c.name == o.caseName; }))
      cases.push_back({o.caseName, "", 1, "visible"});
  for (CandidateScore& cand : out) {
    for (const CaseInfo& info : cases) {
      CaseScore s;
      s.caseName = printable(info.name), s.visibility = info.visibility, s.maxScore = info.weight;
      std::size_t comparisons = 0, passed = 0;
      for (const CaseOutcome& o : r.outcomes) {
        if (!o.candidate || o.renderer != cand.label || o.caseName != info.name) continue;
        ++comparisons;
        passed += o.comparison.passed;
        if (o.seconds > 0) s.seconds = std::max(s.seconds, o.seconds);  // one run is judged against each driver
        if (!s.output.empty()) s.output += "\n";
        s.output += (o.comparison.passed ? "PASS against " : "FAIL against ") + printable(o.driver);
        if (!o.comparison.passed) s.output += ": " + printable(o.comparison.verdict);
      }
      s.passed = comparisons > 0 && passed == comparisons;
      s.score = s.passed ? info.weight : 0;
      if (comparisons == 0) {
        // The run could not draw the case (its reason is among the run's errors).
        std::string why = "the case could not be drawn";
        for (const std::string& e : r.errors)
          if (e.starts_with(info.name + ": ") || e.find(": " + info.name + ": ") != std::string::npos) why = e;
        s.output = "NOT JUDGED: " + printable(why);
      }
      cand.score += s.score, cand.maxScore += s.maxScore, cand.seconds += s.seconds;
      cand.passed += s.passed;
      cand.cases.push_back(std::move(s));
    }
  }
  return out;
}

std::string gradescopeJson(const CandidateScore& c) {
  nlohmann::ordered_json doc;
  doc["score"] = c.score;
  doc["execution_time"] = std::lround(c.seconds);
  doc["output"] = "zbuf conform: " + std::to_string(c.passed) + " of " + std::to_string(c.cases.size()) +
                  " cases passed; score " + number(c.score) + " of " + number(c.maxScore);
  doc["tests"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < c.cases.size(); ++i) {
    const CaseScore& s = c.cases[i];
    doc["tests"].push_back({{"name", s.caseName},
                            {"number", std::to_string(i + 1)},
                            {"score", s.score},
                            {"max_score", s.maxScore},
                            {"status", s.passed ? "passed" : "failed"},
                            {"output", s.output},
                            {"visibility", s.visibility}});
  }
  // Everything is printable already; `replace` is the last guard, so no byte stops the file.
  return doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string scoresCsv(const std::vector<CandidateScore>& candidates) {
  auto field = [](const std::string& text) {
    std::string s = printable(text);
    if (!s.empty() && std::string_view("=+-@\t\r").find(s[0]) != std::string_view::npos) s = "'" + s;
    std::string out = "\"";
    for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return out + "\"";
  };
  // Appended piece by piece: gcc 12 warns (-Wrestrict, wrongly) on "," + a temporary.
  std::string csv = field("label");
  auto cell = [&](const std::string& text) {
    csv += ',';
    csv += text;
  };
  if (!candidates.empty())
    for (const CaseScore& s : candidates.front().cases) cell(field(s.caseName));
  cell(field("total"));
  cell(field("max"));
  csv += "\r\n";  // RFC 4180's line ends
  for (const CandidateScore& c : candidates) {
    csv += field(c.label);
    for (const CaseScore& s : c.cases) cell(number(s.score));
    cell(number(c.score));
    cell(number(c.maxScore));
    csv += "\r\n";
  }
  return csv;
}

std::vector<std::string> gradescopePaths(const std::string& pattern, const std::vector<std::string>& labels) {
  const std::size_t at = pattern.find("{label}");
  if (at == std::string::npos) {
    if (labels.size() > 1)
      throw std::invalid_argument("--gradescope " + pattern + ": " + std::to_string(labels.size()) +
                                  " candidates need a file each: put {label} in the path, e.g. gradescope/{label}.json");
    return std::vector<std::string>(labels.size(), pattern);
  }
  std::vector<std::string> out;
  for (const std::string& name : labelFileNames(labels)) {
    std::string path = pattern;
    for (std::size_t p = path.find("{label}"); p != std::string::npos; p = path.find("{label}", p + name.size()))
      path.replace(p, 7, name);
    out.push_back(path);
  }
  return out;
}

}  // namespace zbuf
