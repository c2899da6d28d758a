// Results kept over time. See history.h.
#include "harness/history.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include <sqlite3.h>

#include "harness/baseline.h"
#include "harness/conformance_report.h"
#include "renderer/io/build_info.h"
#include "renderer/scene/printable.h"

namespace fs = std::filesystem;

namespace zbuf {
namespace {

constexpr int kHistoryFormat = 1;

const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS runs(
  id INTEGER PRIMARY KEY, kind TEXT NOT NULL, commit_id TEXT NOT NULL, version TEXT NOT NULL,
  time TEXT NOT NULL, host TEXT NOT NULL, cpu TEXT NOT NULL, cpus INTEGER NOT NULL, kernel TEXT NOT NULL,
  request TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS cases(
  run INTEGER NOT NULL REFERENCES runs(id), name TEXT NOT NULL, family TEXT NOT NULL, renderer TEXT NOT NULL,
  passed INTEGER NOT NULL, comparisons INTEGER NOT NULL, verdict TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS comparisons(
  run INTEGER NOT NULL REFERENCES runs(id), case_name TEXT NOT NULL, renderer TEXT NOT NULL, driver TEXT NOT NULL,
  variant TEXT NOT NULL, passed INTEGER NOT NULL, pixels INTEGER, edge INTEGER, tie INTEGER, missing INTEGER,
  extra INTEGER, wrong INTEGER, depth INTEGER, gap INTEGER, max_depth_error REAL, verdict TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS timings(
  run INTEGER NOT NULL REFERENCES runs(id), workload TEXT NOT NULL, median_ms REAL NOT NULL, min_ms REAL NOT NULL,
  reference_median_ms REAL);
)sql";

// One open history file; every statement's failure is a HistoryError naming the file.
class Db {
 public:
  Db(const std::string& file, bool create) : file_(file) {
    if (!create && !fs::exists(file)) throw HistoryError(file + ": not there");
    const int flags = create ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE : SQLITE_OPEN_READONLY;
    // The handle is closed however the constructor ends: a throw below skips ~Db.
    const int opened = sqlite3_open_v2(file.c_str(), &db_, flags, nullptr);
    handle_.reset(db_);
    if (opened != SQLITE_OK) fail("cannot be opened");
    // Runs that finish at once (shards on one machine) take turns instead of failing.
    sqlite3_busy_timeout(db_, 30000);
    if (create) {
      exec(kSchema);
      exec("INSERT OR IGNORE INTO meta VALUES('format', '" + std::to_string(kHistoryFormat) + "')");
    }
    Statement format(*this, "SELECT value FROM meta WHERE key = 'format'");
    if (!format.step() || format.text(0) != std::to_string(kHistoryFormat))
      throw HistoryError(file + ": not a zbuf history of format " + std::to_string(kHistoryFormat));
  }
  ~Db() = default;
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  [[noreturn]] void fail(const std::string& what) const {
    throw HistoryError(file_ + ": " + what + " (" + (db_ ? sqlite3_errmsg(db_) : "out of memory") + ")");
  }
  void exec(const std::string& sql) {
    char* message = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
      const std::string m = message ? message : "?";
      sqlite3_free(message);
      throw HistoryError(file_ + ": " + m);
    }
  }
  long long lastId() const { return sqlite3_last_insert_rowid(db_); }
  // `body` as one transaction, taken at once (IMMEDIATE: a run waiting for another's append
  // waits here, not half-way), rolled back when it throws.
  template <class Body>
  void transaction(Body&& body) {
    exec("BEGIN IMMEDIATE");
    try {
      body();
      exec("COMMIT");
    } catch (...) {
      try {
        exec("ROLLBACK");
      } catch (const HistoryError&) {
      }
      throw;
    }
  }

  class Statement {
   public:
    Statement(Db& db, const char* sql) : db_(db) {
      if (sqlite3_prepare_v2(db.db_, sql, -1, &s_, nullptr) != SQLITE_OK) db.fail("is not a zbuf history");
    }
    ~Statement() { sqlite3_finalize(s_); }
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;
    Statement& bind(int i, const std::string& v) {
      sqlite3_bind_text(s_, i, v.c_str(), int(v.size()), SQLITE_TRANSIENT);
      return *this;
    }
    Statement& bind(int i, long long v) {
      sqlite3_bind_int64(s_, i, v);
      return *this;
    }
    Statement& bind(int i, double v) {
      if (std::isfinite(v)) sqlite3_bind_double(s_, i, v);
      else sqlite3_bind_null(s_, i);
      return *this;
    }
    bool step() {
      const int rc = sqlite3_step(s_);
      if (rc == SQLITE_ROW) return true;
      if (rc != SQLITE_DONE) db_.fail("cannot be read or written");
      return false;
    }
    void run() {
      step();
      sqlite3_reset(s_);
    }
    std::string text(int i) const {
      const unsigned char* t = sqlite3_column_text(s_, i);
      return t ? reinterpret_cast<const char*>(t) : "";
    }
    long long integer(int i) const { return sqlite3_column_int64(s_, i); }
    double real(int i) const { return sqlite3_column_type(s_, i) == SQLITE_NULL ? -1 : sqlite3_column_double(s_, i); }

   private:
    Db& db_;
    sqlite3_stmt* s_ = nullptr;
  };

 private:
  struct Close {
    void operator()(sqlite3* db) const { sqlite3_close(db); }
  };
  std::string file_;
  sqlite3* db_ = nullptr;
  std::unique_ptr<sqlite3, Close> handle_;  // owns db_
};

long long insertRun(Db& db, const std::string& kind, const RunStamp& s, const std::string& request) {
  Db::Statement run(db, "INSERT INTO runs(kind, commit_id, version, time, host, cpu, cpus, kernel, request) "
                        "VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?)");
  run.bind(1, kind).bind(2, s.commit).bind(3, s.version).bind(4, s.time).bind(5, s.machine.host);
  run.bind(6, s.machine.cpu).bind(7, (long long)s.machine.cpus).bind(8, s.machine.kernel).bind(9, request);
  run.run();
  return db.lastId();
}

std::string familyOf(const ConformResult& r, const std::string& caseName) {
  for (const CaseOutcome& o : r.outcomes)
    if (o.caseName == caseName) return o.family;
  return caseName.substr(0, caseName.find('/'));
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0 : n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

std::string shortCommit(const std::string& c) {
  const std::size_t dirty = c.find("-dirty");
  return c.substr(0, std::min<std::size_t>(10, dirty)) + (dirty == std::string::npos ? "" : "-dirty");
}

std::string escape(const std::string& text) { return escapeMarkup(text); }

std::string number(double v, const char* format = "%.3g") {
  char text[32];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

// The measure a workload is followed by: its time over llvmpipe's when both were timed in the
// run (the machine's load moves both), else its own median.
double measureOf(const BenchTiming& t) { return t.referenceMedianMs > 0 ? t.medianMs / t.referenceMedianMs : t.medianMs; }

// A line chart of series over the runs (x: the runs in order, labelled by commit), with the
// runs in `marked` circled in red.
std::string chart(const std::vector<std::string>& labels, const std::vector<std::pair<std::string, std::vector<double>>>& series,
                  const std::set<std::size_t>& marked, const std::string& unit) {
  const double w = 720, h = 220, left = 60, right = 20, top = 15, bottom = 60;
  double top_value = 0;
  for (const auto& [name, values] : series)
    for (double v : values)
      if (v > 0) top_value = std::max(top_value, v);
  if (top_value <= 0) top_value = 1;
  top_value *= 1.1;
  const std::size_t n = labels.size();
  auto x = [&](std::size_t i) { return left + (n <= 1 ? 0.5 : double(i) / double(n - 1)) * (w - left - right); };
  auto y = [&](double v) { return top + (1 - v / top_value) * (h - top - bottom); };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h << "\" font-size=\"10\">";
  s << "<line x1=\"" << left << "\" y1=\"" << y(0) << "\" x2=\"" << w - right << "\" y2=\"" << y(0) << "\" stroke=\"#999\"/>";
  for (int k = 0; k <= 4; ++k) {
    const double v = top_value * k / 4;
    s << "<text x=\"" << left - 4 << "\" y=\"" << y(v) + 3 << "\" text-anchor=\"end\">" << number(v) << "</text>";
  }
  s << "<text x=\"4\" y=\"" << top + 8 << "\">" << escape(unit) << "</text>";
  const std::size_t every = std::max<std::size_t>(1, n / 24);
  for (std::size_t i = 0; i < n; i += every)
    s << "<text transform=\"translate(" << x(i) << "," << h - bottom + 12 << ") rotate(40)\">" << escape(labels[i])
      << "</text>";
  const char* colours[] = {"#1f5fbf", "#888888", "#2a9d3f", "#c07000"};
  for (std::size_t k = 0; k < series.size(); ++k) {
    std::string points;
    for (std::size_t i = 0; i < series[k].second.size(); ++i)
      if (series[k].second[i] > 0) points += number(x(i), "%.1f") + "," + number(y(series[k].second[i]), "%.1f") + " ";
    s << "<polyline fill=\"none\" stroke=\"" << colours[k % 4] << "\" stroke-width=\"1.5\" points=\"" << points << "\"/>";
    for (std::size_t i = 0; i < series[k].second.size(); ++i)
      if (series[k].second[i] > 0)
        s << "<circle cx=\"" << number(x(i), "%.1f") << "\" cy=\"" << number(y(series[k].second[i]), "%.1f")
          << "\" r=\"" << (marked.count(i) && k == 0 ? 5 : 2) << "\" fill=\"" << (marked.count(i) && k == 0 ? "#d00" : colours[k % 4])
          << "\"><title>" << escape(labels[i]) << ": " << number(series[k].second[i]) << " " << escape(unit) << "</title></circle>";
    s << "<text x=\"" << left + 8 + 110 * double(k) << "\" y=\"" << h - 4 << "\" fill=\"" << colours[k % 4] << "\">"
      << escape(series[k].first) << "</text>";
  }
  s << "</svg>";
  return s.str();
}

}  // namespace

RunStamp stampNow() { return {buildCommit(), buildVersion(), utcNow(), thisMachine()}; }

void recordConformance(const std::string& file, const RunStamp& stamp, const RunManifest& manifest,
                       const ConformResult& result) {
  Db db(file, true);
  db.transaction([&] {
    const long long run = insertRun(db, "conform", stamp, manifest.describe());
    Db::Statement c(db, "INSERT INTO cases VALUES(?, ?, ?, ?, ?, ?, ?)");
    for (const CaseVerdict& v : caseVerdicts(result)) {
      c.bind(1, run).bind(2, v.caseName).bind(3, familyOf(result, v.caseName)).bind(4, v.renderer);
      c.bind(5, (long long)v.passed).bind(6, (long long)v.comparisons).bind(7, v.text);
      c.run();
    }
    Db::Statement o(db, "INSERT INTO comparisons VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    for (const CaseOutcome& x : result.outcomes) {
      const Comparison& k = x.comparison;
      o.bind(1, run).bind(2, x.caseName).bind(3, x.renderer).bind(4, x.driver).bind(5, x.variant);
      o.bind(6, (long long)k.passed).bind(7, (long long)k.pixels).bind(8, (long long)k.edge).bind(9, (long long)k.tie);
      o.bind(10, (long long)k.missing).bind(11, (long long)k.extra).bind(12, (long long)k.wrong);
      o.bind(13, (long long)k.depth).bind(14, (long long)k.gap).bind(15, k.maxDepthError).bind(16, k.verdict);
      o.run();
    }
  });
}

void recordBench(const std::string& file, const RunStamp& stamp, const std::vector<BenchTiming>& timings) {
  Db db(file, true);
  db.transaction([&] {
    const long long run = insertRun(db, "bench", stamp, "");
    Db::Statement t(db, "INSERT INTO timings VALUES(?, ?, ?, ?, ?)");
    for (const BenchTiming& b : timings) {
      t.bind(1, run).bind(2, b.workload).bind(3, b.medianMs).bind(4, b.minMs);
      t.bind(5, b.referenceMedianMs > 0 ? b.referenceMedianMs : NAN);
      t.run();
    }
  });
}

std::size_t historyCaseRows(const std::string& file, const std::string& caseName) {
  Db db(file, false);
  Db::Statement s(db, "SELECT COUNT(*) FROM cases WHERE name = ?");
  s.bind(1, caseName);
  return s.step() ? std::size_t(s.integer(0)) : 0;
}

HistoryTrend readTrend(const std::string& file) {
  Db db(file, false);
  HistoryTrend t;
  {
    Db::Statement s(db, "SELECT id, kind, commit_id, version, time, host, cpu, cpus, kernel, request FROM runs ORDER BY id");
    while (s.step()) {
      HistoryRun r;
      r.id = s.integer(0), r.kind = s.text(1);
      r.stamp = {s.text(2), s.text(3), s.text(4), {}};
      r.stamp.machine.cpu = s.text(6), r.stamp.machine.cpus = int(s.integer(7));
      r.stamp.machine.kernel = s.text(8), r.stamp.machine.host = s.text(5);
      r.request = s.text(9);
      t.runs.push_back(std::move(r));
    }
  }
  {
    Db::Statement s(db, "SELECT run, family, SUM(passed), COUNT(*) FROM cases GROUP BY run, family ORDER BY run, family");
    while (s.step()) t.families.push_back({s.integer(0), s.text(1), int(s.integer(2)), int(s.integer(3))});
  }
  {
    Db::Statement s(db, "SELECT run, workload, median_ms, min_ms, reference_median_ms FROM timings ORDER BY run, workload");
    while (s.step()) t.workloads.push_back({s.integer(0), {s.text(1), s.real(2), s.real(3), s.real(4)}});
  }
  std::map<long long, std::string> commitOf;
  for (const HistoryRun& r : t.runs) commitOf[r.id] = r.stamp.commit;
  // A family's passing cases: any change between one conformance run and the next is real.
  std::map<std::string, FamilyCount> lastFamily;
  for (const FamilyCount& f : t.families) {
    const auto it = lastFamily.find(f.family);
    if (it != lastFamily.end() && (it->second.passed != f.passed || it->second.cases != f.cases)) {
      const bool worse = double(f.passed) / f.cases < double(it->second.passed) / it->second.cases;
      t.changes.push_back({f.run, commitOf[f.run],
                           f.family + ": " + std::to_string(it->second.passed) + "/" + std::to_string(it->second.cases) +
                               " -> " + std::to_string(f.passed) + "/" + std::to_string(f.cases) + " passing",
                           worse});
    }
    lastFamily[f.family] = f;
  }
  // A workload's measure against the median of its last runs at the same level (up to five,
  // since the last change): a change beyond both 5% and four times their median deviation.
  std::map<std::string, std::vector<const WorkloadPoint*>> byWorkload;
  for (const WorkloadPoint& p : t.workloads) byWorkload[p.timing.workload].push_back(&p);
  for (const auto& [name, points] : byWorkload) {
    std::vector<double> level;
    for (const WorkloadPoint* p : points) {
      const double m = measureOf(p->timing);
      if (level.size() >= 2) {
        const double base = median(level);
        std::vector<double> deviation;
        for (double v : level) deviation.push_back(std::abs(v - base) / base);
        const double threshold = std::max(0.05, 4 * median(deviation));
        const double change = m / base - 1;
        if (std::abs(change) > threshold) {
          const bool ratio = p->timing.referenceMedianMs > 0;
          std::string what = name + ": " + number(std::abs(change) * 100, "%.0f") + "% " + (change > 0 ? "slower" : "faster");
          what += ratio ? " (llvmpipe / zbuf " + number(1 / base, "%.2f") + "x -> " + number(1 / m, "%.2f") + "x)"
                        : " (median " + number(base, "%.3f") + " ms -> " + number(m, "%.3f") + " ms)";
          t.changes.push_back({p->run, commitOf[p->run], what, change > 0});
          level.clear();
        }
      }
      level.push_back(m);
      if (level.size() > 5) level.erase(level.begin());
    }
  }
  std::stable_sort(t.changes.begin(), t.changes.end(), [](const TrendChange& a, const TrendChange& b) { return a.run < b.run; });
  return t;
}

std::string trendSummary(const HistoryTrend& t) {
  std::ostringstream s;
  std::size_t conform = 0, bench = 0;
  for (const HistoryRun& r : t.runs) (r.kind == "bench" ? bench : conform)++;
  s << t.runs.size() << " runs (" << conform << " conformance, " << bench << " bench)";
  if (!t.runs.empty())
    s << " from " << printable(t.runs.front().stamp.time) << " to " << printable(t.runs.back().stamp.time);
  s << "\n";
  if (t.changes.empty()) s << "no change beyond the noise\n";
  for (const TrendChange& c : t.changes)
    s << (c.worse ? "worse  " : "better ") << printable(shortCommit(c.commit)) << "  " << printable(c.what) << "\n";
  return s.str();
}

void writeTrendPage(const HistoryTrend& t, const std::string& dir) {
  fs::create_directories(dir);
  std::map<long long, const HistoryRun*> runOf;
  for (const HistoryRun& r : t.runs) runOf[r.id] = &r;
  std::ostringstream h;
  h << "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>zbuf over time</title>\n<style>"
       "body{font-family:sans-serif;margin:1.5em;background:#fafafa}table{border-collapse:collapse}"
       "td,th{border:1px solid #ccc;padding:2px 6px;font-size:12px;text-align:right}th{background:#eee}"
       "td.l,th.l{text-align:left}.worse{color:#b00;font-weight:bold}.better{color:#070}.all{background:#e6f4e6}"
       ".some{background:#fbe3e3}section{border-top:2px solid #ddd;margin-top:1.5em}</style></head><body>\n";
  const std::string summary = trendSummary(t);
  h << "<h1>zbuf over time</h1>\n<p>" << escape(summary.substr(0, summary.find('\n'))) << "</p>\n";
  std::set<std::string> machines;
  for (const HistoryRun& r : t.runs) machines.insert(r.stamp.machine.describe());
  for (const std::string& m : machines) h << "<p>Machine: " << escape(m) << "</p>\n";
  h << "<section><h2>Changes beyond the noise</h2>\n";
  if (t.changes.empty()) h << "<p>None.</p>\n";
  else h << "<table><tr><th class=\"l\">commit</th><th class=\"l\">time</th><th class=\"l\">what</th></tr>\n";
  for (const TrendChange& c : t.changes)
    h << "<tr><td class=\"l\">" << escape(shortCommit(c.commit)) << "</td><td class=\"l\">"
      << escape(runOf.count(c.run) ? runOf[c.run]->stamp.time : "") << "</td><td class=\"l " << (c.worse ? "worse" : "better")
      << "\">" << escape(c.what) << "</td></tr>\n";
  if (!t.changes.empty()) h << "</table>\n";
  h << "</section>\n";

  // Conformance: a row per family, a column per conformance run.
  std::vector<long long> conformRuns;
  std::set<std::string> familyNames;
  std::map<std::pair<std::string, long long>, FamilyCount> cell;
  for (const FamilyCount& f : t.families) {
    if (conformRuns.empty() || conformRuns.back() != f.run) conformRuns.push_back(f.run);
    familyNames.insert(f.family);
    cell[{f.family, f.run}] = f;
  }
  h << "<section><h2>Conformance per family</h2>\n";
  if (conformRuns.empty()) h << "<p>No conformance run recorded (zbuf conform --history FILE).</p>\n";
  else {
    h << "<table><tr><th class=\"l\">family</th>";
    for (long long r : conformRuns) h << "<th title=\"" << escape(runOf[r]->request) << "\">" << escape(shortCommit(runOf[r]->stamp.commit)) << "</th>";
    h << "</tr>\n";
    for (const std::string& family : familyNames) {
      h << "<tr><td class=\"l\">" << escape(family) << "</td>";
      for (long long r : conformRuns) {
        const auto it = cell.find({family, r});
        if (it == cell.end()) h << "<td>-</td>";
        else h << "<td class=\"" << (it->second.passed == it->second.cases ? "all" : "some") << "\">" << it->second.passed << "/"
               << it->second.cases << "</td>";
      }
      h << "</tr>\n";
    }
    h << "</table>\n";
  }
  h << "</section>\n";

  // Speed: per workload, the medians and the ratio over the bench runs.
  std::map<std::string, std::vector<const WorkloadPoint*>> byWorkload;
  for (const WorkloadPoint& p : t.workloads) byWorkload[p.timing.workload].push_back(&p);
  h << "<section><h2>Speed per workload</h2>\n";
  if (byWorkload.empty()) h << "<p>No bench run recorded (zbuf bench --reference --history FILE).</p>\n";
  for (const auto& [name, points] : byWorkload) {
    std::vector<std::string> labels;
    std::vector<double> ours, reference, ratio;
    std::set<std::size_t> marked;
    for (std::size_t i = 0; i < points.size(); ++i) {
      labels.push_back(shortCommit(runOf[points[i]->run]->stamp.commit));
      ours.push_back(points[i]->timing.medianMs);
      reference.push_back(points[i]->timing.referenceMedianMs);
      ratio.push_back(points[i]->timing.referenceMedianMs > 0 ? points[i]->timing.referenceMedianMs / points[i]->timing.medianMs : -1);
      for (const TrendChange& c : t.changes)
        if (c.run == points[i]->run && c.what.rfind(name + ": ", 0) == 0) marked.insert(i);
    }
    h << "<h3>" << escape(name) << "</h3>\n" << chart(labels, {{"zbuf median", ours}, {"llvmpipe median", reference}}, marked, "ms")
      << "\n";
    if (std::any_of(ratio.begin(), ratio.end(), [](double r) { return r > 0; }))
      h << chart(labels, {{"llvmpipe / zbuf", ratio}}, marked, "x") << "\n";
  }
  h << "</section>\n</body></html>\n";
  const fs::path page = fs::path(dir) / "index.html";
  std::ofstream out(page, std::ios::binary | std::ios::trunc);
  out << h.str();
  if (!out) throw HistoryError(page.string() + ": cannot be written");
}

}  // namespace zbuf
