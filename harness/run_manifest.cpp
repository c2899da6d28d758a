// A run's manifest and its --out folder. See run_manifest.h.
#include "harness/run_manifest.h"

#include <cerrno>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "harness/untrusted_files.h"
#include "renderer/scene/printable.h"

namespace fs = std::filesystem;

namespace zbuf {
namespace {

// A manifest is a few kilobytes; a larger file is not one.
constexpr std::size_t kManifestMaxBytes = std::size_t(16) << 20;

struct Fnv1a {
  std::uint64_t h = 14695981039346656037ull;
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  }
  // A length before each piece, so that ("ab", "c") and ("a", "bc") differ.
  void addPiece(const std::string& s) {
    const std::uint64_t n = s.size();
    add(&n, sizeof n);
    add(s.data(), s.size());
  }
  std::string hex() const {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
    return text;
  }
};

std::string fileBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error(p.string() + ": cannot be read");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

nlohmann::json toJson(const RunManifest& m) {
  nlohmann::json suites = nlohmann::json::array();
  for (const SuiteFingerprint& s : m.suites)
    suites.push_back({{"path", s.path}, {"name", s.name}, {"hash", s.hash}, {"files", s.files}});
  return {{"zbuf-run", kManifestFormatVersion},
          {"kind", m.kind},
          {"finished", m.finished},
          {"suites", suites},
          {"filter", m.filter},
          {"shard", {{"index", m.shardIndex}, {"count", m.shardCount}, {"by", m.shardBy}}},
          {"drivers", m.drivers},
          {"candidates", m.candidates},
          {"candidates_hash", m.candidatesHash},
          {"shard_candidates", m.shardCandidates},
          {"matching", m.matching},
          {"version", m.version},
          {"commit", m.commit},
          {"host", m.host},
          {"pid", m.pid},
          {"started", m.started},
          {"results_hash", m.resultsHash},
          {"merged_from", m.mergedFrom}};
}

std::vector<std::string> strings(const nlohmann::json& j, const char* key) {
  std::vector<std::string> out;
  for (const nlohmann::json& s : j.at(key)) out.push_back(s.get<std::string>());
  return out;
}

std::string listed(const std::vector<std::string>& items) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i)
    s += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
  return s;
}

}  // namespace

std::string fingerprintBytes(const std::string& bytes) {
  Fnv1a h;
  h.add(bytes.data(), bytes.size());
  return h.hex();
}

std::string fingerprintFile(const std::string& path) { return fingerprintBytes(fileBytes(path)); }

SuiteFingerprint fingerprintSuite(const Suite& suite) {
  SuiteFingerprint f;
  f.path = suite.path;
  f.name = suite.name;
  Fnv1a h;
  auto addFile = [&](const fs::path& p) {
    h.addPiece(fileBytes(p));
    ++f.files;
  };
  const fs::path manifest = fs::is_directory(suite.path) ? fs::path(suite.path) / "suite.json" : fs::path(suite.path);
  if (fs::is_regular_file(manifest)) addFile(manifest);
  for (const SuiteCase& c : suite.cases) {
    h.addPiece(c.name);
    addFile(c.file);
    // What the case draws: a scene or camera file by its bytes, a generator by its spec.
    for (const std::string& input : {c.scene, c.camera}) {
      if (input.empty()) continue;
      std::error_code ec;
      if (fs::is_regular_file(input, ec)) addFile(input);
      else h.addPiece(input);
    }
  }
  f.hash = h.hex();
  return f;
}

std::string RunManifest::request() const {
  std::vector<std::string> suiteNames;
  for (const SuiteFingerprint& s : suites) suiteNames.push_back(s.name.empty() ? s.path : s.name);
  std::string what = listed(suiteNames) + " (filter '" + filter + "', " + listed(drivers);
  if (!candidates.empty())
    what += ", " + std::to_string(candidates.size()) + " candidate" + (candidates.size() == 1 ? "" : "s");
  return what + ")";
}

std::string RunManifest::describe() const {
  const std::string what = kind == "merge" ? "a merge of " + std::to_string(shardCount) + " shards of "
                           : shardCount > 1 ? "shard " + std::to_string(shardIndex) + "/" + std::to_string(shardCount) +
                                                  (shardBy == "candidates" ? " (by candidate) of " : " of ")
                                            : std::string("a run of ");
  return what + request();
}

void writeManifest(const RunManifest& m, const std::string& outDir) {
  // Written beside and renamed over, so a reader never sees half a manifest.
  const fs::path final = fs::path(outDir) / kManifestFile, part = fs::path(outDir) / ".run.json.part";
  {
    std::ofstream out(part, std::ios::binary | std::ios::trunc);
    out << toJson(m).dump(1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    if (!out) throw ManifestError(part.string() + ": cannot be written");
  }
  std::error_code ec;
  fs::rename(part, final, ec);
  if (ec) throw ManifestError(final.string() + ": cannot be written (" + ec.message() + ")");
}

RunManifest readManifest(const std::string& dir) {
  const std::string path = (fs::path(dir) / kManifestFile).string();
  std::string text;
  try {
    text = readUntrustedFile(path, kManifestMaxBytes);
  } catch (const std::runtime_error& e) {
    throw ManifestError(printable(e.what()) + " (a zbuf conform --out folder holds one)");
  }
  RunManifest m;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (!j.is_object() || !j.contains("zbuf-run")) throw ManifestError(path + ": not a zbuf run manifest");
    if (j.at("zbuf-run").get<int>() != kManifestFormatVersion)
      throw ManifestError(path + ": manifest format " + j.at("zbuf-run").dump() + ", this zbuf reads " +
                          std::to_string(kManifestFormatVersion));
    m.kind = j.at("kind").get<std::string>();
    m.finished = j.at("finished").get<bool>();
    for (const nlohmann::json& s : j.at("suites"))
      m.suites.push_back({s.at("path").get<std::string>(), s.at("name").get<std::string>(),
                          s.at("hash").get<std::string>(), s.at("files").get<std::size_t>()});
    m.filter = j.at("filter").get<std::string>();
    const nlohmann::json& shard = j.at("shard");
    m.shardIndex = shard.at("index").get<int>();
    m.shardCount = shard.at("count").get<int>();
    m.shardBy = shard.at("by").get<std::string>();
    m.drivers = strings(j, "drivers");
    m.candidates = strings(j, "candidates");
    m.candidatesHash = j.at("candidates_hash").get<std::string>();
    m.shardCandidates = strings(j, "shard_candidates");
    m.matching = j.at("matching").get<std::size_t>();
    m.version = j.at("version").get<std::string>();
    m.commit = j.at("commit").get<std::string>();
    m.host = j.at("host").get<std::string>();
    m.pid = j.at("pid").get<long long>();
    m.started = j.at("started").get<std::string>();
    m.resultsHash = j.at("results_hash").get<std::string>();
    m.mergedFrom = strings(j, "merged_from");
  } catch (const nlohmann::json::exception& e) {
    throw ManifestError(path + ": " + e.what());
  }
  if (m.kind != "run" && m.kind != "merge") throw ManifestError(path + ": kind '" + m.kind + "', expected run or merge");
  if (m.shardCount < 1 || m.shardIndex < 1 || m.shardIndex > m.shardCount)
    throw ManifestError(path + ": shard " + std::to_string(m.shardIndex) + "/" + std::to_string(m.shardCount) +
                        " is not a shard");
  if (m.shardBy != "cases" && m.shardBy != "candidates")
    throw ManifestError(path + ": shard.by '" + m.shardBy + "', expected cases or candidates");
  return m;
}

bool sameRequest(const RunManifest& a, const RunManifest& b) {
  auto hashes = [](const RunManifest& m) {
    std::vector<std::string> h;
    for (const SuiteFingerprint& s : m.suites) h.push_back(s.hash);
    return h;
  };
  return a.kind == b.kind && hashes(a) == hashes(b) && a.filter == b.filter && a.shardCount == b.shardCount &&
         a.shardBy == b.shardBy && a.drivers == b.drivers && a.candidates == b.candidates &&
         a.candidatesHash == b.candidatesHash && a.matching == b.matching;
}

OutFolderLock::~OutFolderLock() {
  if (fd >= 0) ::close(fd);
}

std::string claimOutFolder(const std::string& dir, const RunManifest& ours, bool force, OutFolderLock& lock) {
  fs::create_directories(dir);
  const std::string lockPath = (fs::path(dir) / ".zbuf-lock").string();
  lock.fd = ::open(lockPath.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
  if (lock.fd < 0) throw ManifestError(dir + ": cannot be written (" + lockPath + ")");
  if (::flock(lock.fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EWOULDBLOCK)
      throw ManifestError(dir + ": another zbuf conform is writing to this folder now; give each run an --out of its own");
    throw ManifestError(dir + ": cannot be locked for this run");
  }
  std::string note;
  const bool hasResults = fs::exists(fs::symlink_status(fs::path(dir) / "results.json"));
  const bool hasManifest = fs::exists(fs::symlink_status(fs::path(dir) / kManifestFile));
  if (hasManifest) {
    std::string theirs;
    bool replaceable = false;
    try {
      const RunManifest old = readManifest(dir);
      theirs = old.describe();
      if (!old.finished) theirs += ", which did not finish";
      // Reruns of the same request replace it; so do plain runs of zbuf itself, as a developer
      // runs one filter then another into the default folder. Shards, merges and grading runs
      // are kept: losing them loses a cluster's or a course's work.
      const auto plain = [](const RunManifest& m) {
        return m.kind == "run" && m.shardCount == 1 && m.candidates.empty();
      };
      replaceable = (sameRequest(old, ours) && old.shardIndex == ours.shardIndex) || (plain(old) && plain(ours));
    } catch (const ManifestError& e) {
      theirs = std::string("a run whose manifest does not read (") + e.what() + ")";
    }
    if (!replaceable && !force)
      throw ManifestError(dir + ": holds the results of another run (" + theirs + "); this is " + ours.describe() +
                          ". Give another --out, or --force to replace them");
    note = "replaced the results of " + theirs + " in " + dir;
  } else if (hasResults) {
    if (!force)
      throw ManifestError(dir + ": holds results.json without a run.json (written by an older zbuf, or not by zbuf). "
                                "Give another --out, or --force to replace it");
    note = "replaced the results (without a manifest) in " + dir;
  }
  std::error_code ec;
  fs::remove(fs::path(dir) / "results.json", ec);
  if (ec) throw ManifestError(dir + "/results.json: cannot be removed (" + ec.message() + ")");
  writeManifest(ours, dir);
  return note;
}

void finishManifest(RunManifest& m, const std::string& outDir) {
  m.resultsHash = fingerprintFile((fs::path(outDir) / "results.json").string());
  m.finished = true;
  writeManifest(m, outDir);
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

std::string hostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

}  // namespace zbuf
