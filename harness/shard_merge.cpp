// Joining shards. See shard_merge.h.
#include "harness/shard_merge.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>

#include "harness/conformance_report.h"
#include "harness/roster.h"
#include "harness/untrusted_files.h"

namespace fs = std::filesystem;

namespace zbuf {
namespace {

constexpr std::size_t kPictureMaxBytes = std::size_t(256) << 20;

struct Shard {
  std::string dir;
  RunManifest manifest;
  ConformResult result;
};

std::string shardText(int k, int n) { return std::to_string(k) + "/" + std::to_string(n); }

std::string joined(const std::vector<std::string>& items, const char* sep = ", ") {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? sep : "") + items[i];
  return s;
}

std::string suitesText(const RunManifest& m) {
  std::vector<std::string> s;
  for (const SuiteFingerprint& f : m.suites) s.push_back((f.name.empty() ? f.path : f.name) + " " + f.hash);
  return s.empty() ? "none" : joined(s);
}

// What `m` asks differently from `first`, each difference a phrase ("" when they agree).
std::vector<std::string> differences(const RunManifest& m, const RunManifest& first) {
  std::vector<std::string> d;
  if (suitesText(m) != suitesText(first))
    d.push_back("its suites are " + suitesText(m) + " (by content), not " + suitesText(first));
  if (m.filter != first.filter) d.push_back("its filter is '" + m.filter + "', not '" + first.filter + "'");
  if (m.shardCount != first.shardCount)
    d.push_back("it is one of " + std::to_string(m.shardCount) + " shards, not of " + std::to_string(first.shardCount));
  if (m.shardBy != first.shardBy) d.push_back("it slices " + m.shardBy + ", not " + first.shardBy);
  if (m.drivers != first.drivers)
    d.push_back("its drivers are " + joined(m.drivers) + ", not " + joined(first.drivers));
  if (m.candidates != first.candidates || m.candidatesHash != first.candidatesHash)
    d.push_back("its candidates (" + std::to_string(m.candidates.size()) + ") are not the same roster");
  if (m.matching != first.matching && suitesText(m) == suitesText(first) && m.filter == first.filter)
    d.push_back("its filter matched " + std::to_string(m.matching) + " cases, not " + std::to_string(first.matching));
  if (m.commit != first.commit) d.push_back("it was run by zbuf " + m.commit + ", not " + first.commit);
  return d;
}

}  // namespace

MergedShards readShards(const std::vector<std::string>& dirs, const std::string& outDir) {
  std::vector<std::string> problems;
  std::vector<Shard> shards;
  std::error_code ec;
  const fs::path outCanonical = fs::weakly_canonical(fs::absolute(outDir), ec);
  for (const std::string& dir : dirs) {
    if (fs::weakly_canonical(fs::absolute(dir), ec) == outCanonical) {
      problems.push_back(dir + ": is the merge's --out too; give the merge a folder of its own");
      continue;
    }
    Shard s{dir, {}, {}};
    try {
      s.manifest = readManifest(dir);
    } catch (const ManifestError& e) {
      problems.push_back(e.what());
      continue;
    }
    const RunManifest& m = s.manifest;
    if (m.kind == "merge") {
      problems.push_back(dir + ": is a merge of " + std::to_string(m.mergedFrom.size()) +
                         " shards already, not a shard: merge its shards (" + joined(m.mergedFrom) + ")");
      continue;
    }
    if (!m.finished) {
      problems.push_back(dir + ": " + m.describe() + " did not finish: it was stopped, or is still running (pid " +
                         std::to_string(m.pid) + " on " + m.host + ", started " + m.started + "); run shard " +
                         shardText(m.shardIndex, m.shardCount) + " again");
      continue;
    }
    try {
      // Read once: the bytes whose fingerprint is checked are the bytes parsed.
      const std::string path = (fs::path(dir) / "results.json").string();
      const std::string bytes = readResultsText(path);
      if (fingerprintBytes(bytes) != m.resultsHash) {
        problems.push_back(dir + ": its results.json is not the one its run wrote (it changed after shard " +
                           shardText(m.shardIndex, m.shardCount) + " finished)");
        continue;
      }
      s.result = parseResults(bytes, path);
    } catch (const std::exception& e) {
      problems.push_back(e.what());  // names the file
      continue;
    }
    shards.push_back(std::move(s));
  }
  if (!shards.empty()) {
    const Shard& first = shards.front();
    for (const Shard& s : shards)
      for (const std::string& d : differences(s.manifest, first.manifest))
        problems.push_back(s.dir + ": not a shard of the same run as " + first.dir + ": " + d);
  }
  if (problems.empty() && !shards.empty()) {
    const RunManifest& run = shards.front().manifest;
    const int n = run.shardCount;
    std::map<int, std::string> byIndex;
    for (const Shard& s : shards) {
      const int k = s.manifest.shardIndex;
      if (const auto [it, fresh] = byIndex.emplace(k, s.dir); !fresh)
        problems.push_back(s.dir + ": shard " + shardText(k, n) + " again (" + it->second + " holds it too)");
    }
    std::vector<std::string> missing;
    for (int k = 1; k <= n; ++k)
      if (!byIndex.count(k)) missing.push_back(shardText(k, n));
    if (!missing.empty())
      problems.push_back(std::string(missing.size() == 1 ? "shard " : "shards ") + joined(missing) + " of " +
                         run.request() + (missing.size() == 1 ? " is" : " are") + " missing: the merge was given " +
                         std::to_string(byIndex.size()) + " of the " + std::to_string(n) + " shards");
    // Each shard's results hold what its manifest says it ran, and nothing else.
    for (const Shard& s : shards) {
      const int k = s.manifest.shardIndex;
      std::set<std::size_t> expected, held;
      for (std::size_t i = 0; i < run.matching; ++i)
        // A slice of the roster with no candidate runs no case.
        if (run.shardBy == "candidates" ? !s.manifest.shardCandidates.empty() : int(i % std::size_t(n)) == k - 1)
          expected.insert(i);
      std::set<std::string> names;
      for (const CaseInfo& c : s.result.cases) {
        held.insert(c.index);
        names.insert(c.name);
      }
      bool fits = held == expected && names.size() == s.result.cases.size();
      for (const CaseOutcome& o : s.result.outcomes) fits = fits && names.count(o.caseName);
      if (run.shardBy == "candidates") {
        std::vector<Candidate> roster;
        for (const std::string& label : run.candidates) roster.push_back({label, "", ""});
        std::vector<std::string> slice;
        for (const Candidate& c : shardCandidates(roster, k, n)) slice.push_back(c.label);
        fits = fits && slice == s.manifest.shardCandidates;
        for (const CaseOutcome& o : s.result.outcomes)
          fits = fits && std::find(slice.begin(), slice.end(), o.renderer) != slice.end();
      }
      if (!fits)
        problems.push_back(s.dir + ": its results (" + std::to_string(s.result.cases.size()) + " cases, " +
                           std::to_string(s.result.outcomes.size()) + " outcomes) are not what shard " +
                           shardText(k, n) + " of " + std::to_string(run.matching) + " cases holds");
    }
  }
  if (shards.empty() && problems.empty()) problems.push_back("--merge: no shard folders given");
  if (!problems.empty()) throw ManifestError(joined(problems, "\n"));

  std::sort(shards.begin(), shards.end(),
            [](const Shard& a, const Shard& b) { return a.manifest.shardIndex < b.manifest.shardIndex; });
  MergedShards out;
  out.manifest = shards.front().manifest;
  out.manifest.kind = "merge";
  out.manifest.shardIndex = 1;
  out.manifest.shardCandidates.clear();
  out.manifest.finished = false;
  out.manifest.resultsHash.clear();
  out.manifest.started = utcNow();
  out.manifest.host = hostName();
  for (const Shard& s : shards) out.manifest.mergedFrom.push_back(s.dir);

  // Back in the order of the unsharded run: by driver, then case, then candidate; within one
  // shard the run's own order stands (a stable sort).
  ConformResult& r = out.result;
  std::map<std::string, std::size_t> caseIndex;
  for (const Shard& s : shards)
    for (const CaseInfo& c : s.result.cases)
      if (caseIndex.emplace(c.name, c.index).second) r.cases.push_back(c);
  std::stable_sort(r.cases.begin(), r.cases.end(), [](const CaseInfo& a, const CaseInfo& b) { return a.index < b.index; });
  struct Placed {
    std::size_t driver, caseAt, candidate;
    std::string shardDir;
    CaseOutcome outcome;
  };
  std::vector<Placed> placed;
  const std::vector<std::string>& drivers = out.manifest.drivers;
  const std::vector<std::string>& roster = out.manifest.candidates;
  for (const Shard& s : shards) {
    for (const CaseOutcome& o : s.result.outcomes) {
      const std::size_t d = std::size_t(std::find(drivers.begin(), drivers.end(), o.driver) - drivers.begin());
      const std::size_t c = o.candidate ? std::size_t(std::find(roster.begin(), roster.end(), o.renderer) - roster.begin()) : 0;
      placed.push_back({d, caseIndex[o.caseName], c, s.dir, o});
    }
    for (const std::string& e : s.result.errors) r.errors.push_back(s.dir + ": " + e);
    for (const std::string& n : s.result.notes)
      if (std::find(r.notes.begin(), r.notes.end(), n) == r.notes.end()) r.notes.push_back(n);
  }
  std::stable_sort(placed.begin(), placed.end(), [](const Placed& a, const Placed& b) {
    return std::tie(a.driver, a.caseAt, a.candidate) < std::tie(b.driver, b.caseAt, b.candidate);
  });
  std::set<std::pair<std::string, std::string>> folders;
  for (Placed& p : placed) {
    if (folders.insert({p.shardDir, p.outcome.folder}).second) out.pictureFolders.emplace_back(p.shardDir, p.outcome.folder);
    r.outcomes.push_back(std::move(p.outcome));
  }
  // Notes that were a shard's own ("shard 4/4 holds none of ...") say nothing of the merge.
  r.notes.erase(std::remove_if(r.notes.begin(), r.notes.end(),
                               [](const std::string& n) { return n.rfind("shard ", 0) == 0; }),
                r.notes.end());
  return out;
}

std::size_t copyShardPictures(const MergedShards& shards, const std::string& outDir) {
  std::size_t copied = 0;
  for (const auto& [shardDir, folder] : shards.pictureFolders)
    copied += copyRegularFiles(shardDir, folder, (fs::path(outDir) / folder).string(), kPictureMaxBytes);
  return copied;
}

}  // namespace zbuf
