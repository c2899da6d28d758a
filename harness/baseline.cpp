// A run against an earlier one. See baseline.h.
#include "harness/baseline.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "harness/conformance_report.h"
#include "harness/run_manifest.h"
#include "renderer/scene/printable.h"

namespace fs = std::filesystem;

namespace zbuf {
namespace {

using CaseKey = std::pair<std::string, std::string>;  // (case, renderer)

std::map<CaseKey, CaseVerdict> byKey(const ConformResult& r) {
  std::map<CaseKey, CaseVerdict> out;
  for (const CaseVerdict& v : caseVerdicts(r)) out[{v.caseName, v.renderer}] = v;
  return out;
}

int rank(Change c) { return int(c); }

}  // namespace

std::vector<CaseVerdict> caseVerdicts(const ConformResult& r) {
  std::vector<CaseVerdict> out;
  std::map<CaseKey, std::size_t> at;
  auto entry = [&](const std::string& caseName, const std::string& renderer) -> CaseVerdict& {
    const auto [it, fresh] = at.emplace(CaseKey{caseName, renderer}, out.size());
    if (fresh) out.push_back({caseName, renderer, true, "PASS", 0});
    return out[it->second];
  };
  for (const CaseOutcome& o : r.outcomes) {
    CaseVerdict& v = entry(o.caseName, o.renderer);
    ++v.comparisons;
    if (!o.comparison.passed && v.passed) v.passed = false, v.text = o.comparison.verdict;
  }
  std::set<std::string> names;
  for (const CaseInfo& c : r.cases) names.insert(c.name);
  for (const CaseOutcome& o : r.outcomes) names.insert(o.caseName);
  for (const std::string& e : r.errors) {
    // Errors read "CASE: why" (conformance_run.cpp), or "SHARD: CASE: why" in a merge; the
    // longest case name found so is the error's case.
    std::string caseName;
    for (const std::string& n : names)
      if ((e.rfind(n + ": ", 0) == 0 || e.find(": " + n + ": ") != std::string::npos) && n.size() > caseName.size())
        caseName = n;
    if (caseName.empty()) continue;
    bool any = false;
    for (CaseVerdict& v : out)
      if (v.caseName == caseName) {
        if (v.passed) v.passed = false, v.text = e;
        any = true;
      }
    if (!any) {
      CaseVerdict& v = entry(caseName, "zbuf");
      v.passed = false, v.text = e;
    }
  }
  return out;
}

const char* toString(Change c) {
  switch (c) {
    case Change::Regressed: return "regressed";
    case Change::Fixed: return "fixed";
    case Change::New: return "new";
    case Change::Gone: return "gone";
    case Change::StillFailing: return "still failing";
    case Change::StillPassing: return "still passing";
  }
  return "?";
}

std::size_t BaselineDiff::count(Change c) const {
  return std::size_t(std::count_if(changes.begin(), changes.end(), [&](const CaseChange& x) { return x.change == c; }));
}

std::string BaselineDiff::counts() const {
  std::string s;
  for (Change c : {Change::Regressed, Change::Fixed, Change::New, Change::Gone, Change::StillFailing,
                   Change::StillPassing})
    s += (s.empty() ? "" : ", ") + std::to_string(count(c)) + " " + toString(c);
  return s;
}

BaselineDiff compareRuns(const ConformResult& baseline, const ConformResult& now,
                         const std::function<bool(const std::string&)>& inScope) {
  BaselineDiff d;
  const std::map<CaseKey, CaseVerdict> before = byKey(baseline), after = byKey(now);
  // In this run's order (suite order), then the baseline's cases that are gone.
  std::vector<CaseKey> order;
  std::set<CaseKey> seen;
  for (const CaseOutcome& o : now.outcomes)
    if (seen.insert({o.caseName, o.renderer}).second) order.push_back({o.caseName, o.renderer});
  for (const auto& [key, v] : after)
    if (seen.insert(key).second) order.push_back(key);
  for (const auto& [key, v] : before)
    if (seen.insert(key).second) order.push_back(key);
  for (const CaseKey& key : order) {
    const auto was = before.find(key), is = after.find(key);
    CaseChange c{key.first, key.second, Change::StillPassing, "", ""};
    if (was != before.end()) c.was = was->second.text;
    if (is != after.end()) c.now = is->second.text;
    if (was == before.end()) {
      c.change = Change::New;
    } else if (is == after.end()) {
      if (!inScope(key.first)) continue;  // this run did not ask for it
      c.change = Change::Gone;
    } else if (was->second.passed) {
      c.change = is->second.passed ? Change::StillPassing : Change::Regressed;
    } else {
      c.change = is->second.passed ? Change::Fixed : Change::StillFailing;
    }
    d.changes.push_back(std::move(c));
  }
  std::stable_sort(d.changes.begin(), d.changes.end(),
                   [](const CaseChange& a, const CaseChange& b) { return rank(a.change) < rank(b.change); });
  return d;
}

ConformResult readBaseline(const std::string& path, std::string& description) {
  std::error_code ec;
  const bool folder = fs::is_directory(path, ec);
  ConformResult r = folder ? readResultsJson(path) : readResultsFile(path);
  const std::string dir = folder ? path : fs::path(path).parent_path().string();
  description = path;
  // What the baseline was, when its manifest is beside it and reads.
  try {
    const RunManifest m = readManifest(dir.empty() ? "." : dir);
    description += ": " + m.describe() + ", zbuf " + m.commit + ", " + m.started + " on " + m.host;
  } catch (const ManifestError&) {
  }
  return r;
}

std::string baselineSummary(const BaselineDiff& d) {
  std::string s = "since the baseline (" + printable(d.description) + "): " + d.counts() + "\n";
  for (const CaseChange& c : d.changes) {
    if (c.change == Change::StillPassing || c.change == Change::StillFailing) continue;
    std::string who = printable(c.caseName);
    if (c.renderer != "zbuf") who += " [" + printable(c.renderer) + "]";
    s += std::string("  ") + toString(c.change) + ": " + who;
    if (c.change == Change::Regressed || (c.change == Change::New && c.now != "PASS"))
      s += " (" + printable(c.now) + ")";
    if (c.change == Change::Fixed) s += " (was: " + printable(c.was) + ")";
    s += "\n";
  }
  return s;
}

}  // namespace zbuf
