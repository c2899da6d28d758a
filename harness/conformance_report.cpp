// The conformance run's outputs. See conformance_report.h.
#include "harness/conformance_report.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "harness/grading.h"
#include "harness/untrusted_files.h"
#include "renderer/math/decimal.h"
#include "renderer/scene/printable.h"

namespace fs = std::filesystem;

namespace zbuf {
namespace {

std::string escape(const std::string& text) { return escapeMarkup(text); }

std::string hex(std::uint32_t c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "%06X", c & 0xFFFFFF);
  return buf;
}

std::string triangleText(const std::optional<std::uint32_t>& t) { return t ? std::to_string(*t) : "-"; }

std::string fmt(double v, const char* f = "%.3g") {
  if (std::isinf(v)) return "inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

nlohmann::json pixelJson(const PixelReport& p) {
  nlohmann::json j = {{"x", p.x}, {"y", p.y}, {"class", toString(p.kind)}, {"color_a", p.colorA},
                      {"color_b", p.colorB}, {"depth_a", p.depthA}, {"depth_b", p.depthB},
                      {"edge_subpixels", std::isfinite(p.edgeDistance) ? p.edgeDistance : -1.0}};
  if (p.triangleA) j["triangle_a"] = *p.triangleA;
  if (p.triangleB) j["triangle_b"] = *p.triangleB;
  return j;
}

// A number as written; JSON has no NaN or infinity, which nlohmann writes as null.
double number(const nlohmann::json& j, const char* key) {
  const nlohmann::json& v = j.at(key);
  return v.is_null() ? NAN : v.get<double>();
}

PixelReport pixelFromJson(const nlohmann::json& j) {
  PixelReport p;
  p.x = j.at("x").get<int>(), p.y = j.at("y").get<int>();
  const std::string k = j.at("class").get<std::string>();
  for (PixelClass c : {PixelClass::Match, PixelClass::Edge, PixelClass::Tie, PixelClass::Missing, PixelClass::Extra,
                       PixelClass::Wrong, PixelClass::Depth, PixelClass::Gap})
    if (k == toString(c)) p.kind = c;
  p.colorA = j.at("color_a").get<std::uint32_t>(), p.colorB = j.at("color_b").get<std::uint32_t>();
  p.depthA = float(number(j, "depth_a")), p.depthB = float(number(j, "depth_b"));
  p.edgeDistance = number(j, "edge_subpixels");
  if (j.contains("triangle_a")) p.triangleA = j.at("triangle_a").get<std::uint32_t>();
  if (j.contains("triangle_b")) p.triangleB = j.at("triangle_b").get<std::uint32_t>();
  return p;
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error(path + ": cannot write");
}

}  // namespace

void writeResultsJson(const ConformResult& r, const std::string& outDir) {
  nlohmann::json doc;
  doc["errors"] = r.errors;
  doc["notes"] = r.notes;
  doc["cases"] = nlohmann::json::array();
  for (const CaseInfo& c : r.cases)
    doc["cases"].push_back(
        {{"name", c.name}, {"note", c.note}, {"weight", c.weight}, {"visibility", c.visibility}, {"index", c.index}});
  doc["outcomes"] = nlohmann::json::array();
  for (const CaseOutcome& o : r.outcomes) {
    const Comparison& c = o.comparison;
    nlohmann::json worst = nlohmann::json::array();
    for (const PixelReport& p : c.worst) worst.push_back(pixelJson(p));
    doc["outcomes"].push_back({{"case", o.caseName}, {"family", o.family}, {"driver", o.driver},
                               {"renderer", o.renderer}, {"candidate", o.candidate}, {"picture", o.picture},
                               {"variant", o.variant}, {"exit_status", o.exitStatus}, {"signal", o.signal},
                               {"timed_out", o.timedOut}, {"seconds", o.seconds}, {"command", o.command},
                               {"depth_format", o.depthFormat}, {"reference_renderer", o.referenceRenderer},
                               {"folder", o.folder}, {"width", c.width}, {"height", c.height},
                               {"pixels", c.pixels}, {"covered", c.covered}, {"matching", c.matching},
                               {"edge", c.edge}, {"tie", c.tie}, {"missing", c.missing}, {"extra", c.extra},
                               {"wrong", c.wrong}, {"depth", c.depth}, {"gap", c.gap}, {"max_depth_error", c.maxDepthError},
                               {"depth_off_steps", c.depthOffSteps},
                               {"mean_depth_error", c.meanDepthError},
                               {"psnr", std::isfinite(c.psnr) ? c.psnr : -1.0}, {"passed", c.passed},
                               {"verdict", c.verdict}, {"worst", worst},
                               {"fragments_written", o.countsOurs.fragmentsWritten},
                               {"clipped", o.countsOurs.clipped}, {"pieces", o.countsOurs.pieces},
                               {"reference_fragments_written", o.countsReference.fragmentsWritten},
                               {"matrix_difference", o.matrixDifference}});
  }
  // Every string from a candidate is made printable where it is made; `replace` is the last
  // guard, so that no byte can keep the results from being written.
  writeFile((fs::path(outDir) / "results.json").string(),
            doc.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

// For HTML and XML: the text made printable first (renderer/scene/printable.h), since a control
// byte is not allowed in XML 1.0 even as a character reference, and invalid UTF-8 breaks both.
std::string escapeMarkup(const std::string& text) {
  const std::string s = printable(text);
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

ConformResult readResultsJson(const std::string& runDir) {
  return readResultsFile((fs::path(runDir) / "results.json").string());
}

ConformResult readResultsFile(const std::string& path) { return parseResults(readResultsText(path), path); }

std::string readResultsText(const std::string& path) {
  // A shard's or a baseline's folder is untrusted: the file is read only if it is a regular
  // file of a sane size.
  try {
    return readUntrustedFile(path, kResultsMaxBytes);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(printable(e.what()) + " (is it a zbuf conform --out folder?)");
  }
}

ConformResult parseResults(const std::string& text, const std::string& path) {
  // Every field is read for its type (a wrong one is an error naming the file, never a
  // crash), and the names that become paths stay inside the folder.
  ConformResult r;
  try {
    const nlohmann::json doc = nlohmann::json::parse(text);
    for (const auto& e : doc.at("errors")) r.errors.push_back(e.get<std::string>());
    if (doc.contains("notes"))
      for (const auto& n : doc.at("notes")) r.notes.push_back(n.get<std::string>());
    if (doc.contains("cases"))
      for (const auto& c : doc.at("cases"))
        r.cases.push_back({c.at("name").get<std::string>(), c.value("note", std::string()), c.value("weight", 1.0),
                           c.value("visibility", std::string("visible")), c.value("index", r.cases.size())});
    for (const auto& j : doc.at("outcomes")) {
      CaseOutcome o;
      o.caseName = j.at("case").get<std::string>(), o.family = j.at("family").get<std::string>();
      o.driver = j.at("driver").get<std::string>(), o.depthFormat = j.at("depth_format").get<std::string>();
      o.referenceRenderer = j.at("reference_renderer").get<std::string>();
      o.renderer = j.value("renderer", std::string("zbuf"));
      // Before "candidate" was written, a renderer other than "zbuf" was a candidate.
      o.candidate = j.value("candidate", o.renderer != "zbuf");
      o.signal = j.value("signal", 0);
      o.timedOut = j.value("timed_out", false);
      o.variant = j.value("variant", o.depthFormat);
      o.picture = j.value("picture", "zbuf-" + o.depthFormat + ".png");
      o.exitStatus = j.value("exit_status", 0);
      o.seconds = j.value("seconds", -1.0);
      o.command = j.value("command", std::string());
      o.folder = j.at("folder").get<std::string>();
      // These name files in the case's folder (masks, close-ups, logs): a name that could
      // point anywhere else is refused.
      const auto fileName = [](const std::string& n) { return n.empty() || (isPlainRelativePath(n) && n.find('/') == std::string::npos); };
      if (!isPlainRelativePath(o.folder) || !fileName(o.picture) || !fileName(o.variant) || !fileName(o.driver) ||
          o.driver.empty() || o.variant.empty())
        throw std::runtime_error("outcome " + std::to_string(r.outcomes.size() + 1) + " (" + printable(o.caseName) +
                                 ") names a folder or file outside its case's folder");
      Comparison& c = o.comparison;
      c.width = j.at("width").get<int>(), c.height = j.at("height").get<int>();
      c.pixels = j.at("pixels").get<std::uint64_t>(), c.covered = j.at("covered").get<std::uint64_t>();
      c.matching = j.at("matching").get<std::uint64_t>(), c.edge = j.at("edge").get<std::uint64_t>();
      c.tie = j.at("tie").get<std::uint64_t>(), c.missing = j.at("missing").get<std::uint64_t>();
      c.extra = j.at("extra").get<std::uint64_t>(), c.wrong = j.at("wrong").get<std::uint64_t>();
      c.depth = j.at("depth").get<std::uint64_t>();
      c.gap = j.value("gap", std::uint64_t(0));
      c.maxDepthError = number(j, "max_depth_error"), c.meanDepthError = number(j, "mean_depth_error");
      c.depthOffSteps = j.value("depth_off_steps", 0.0);
      const double psnr = number(j, "psnr");
      c.psnr = psnr < 0 ? INFINITY : psnr;
      c.passed = j.at("passed").get<bool>(), c.verdict = j.at("verdict").get<std::string>(), c.classified = true;
      for (const auto& p : j.at("worst")) c.worst.push_back(pixelFromJson(p));
      o.countsOurs.fragmentsWritten = j.at("fragments_written").get<std::uint64_t>();
      o.countsOurs.clipped = j.value("clipped", std::uint64_t(0));
      o.countsOurs.pieces = j.value("pieces", std::uint64_t(0));
      o.countsReference.fragmentsWritten = j.at("reference_fragments_written").get<std::uint64_t>();
      o.matrixDifference = j.value("matrix_difference", -1.0);
      r.outcomes.push_back(std::move(o));
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return r;
}

std::vector<CandidateSummary> candidateSummaries(const ConformResult& r) {
  std::vector<CandidateSummary> out;
  for (const CaseOutcome& o : r.outcomes) {
    if (!o.candidate) continue;
    auto it = std::find_if(out.begin(), out.end(), [&](const CandidateSummary& c) { return c.label == o.renderer; });
    if (it == out.end()) it = out.insert(out.end(), CandidateSummary{o.renderer, 0, 0, 0, 0, {}});
    ++it->comparisons;
    it->passed += o.comparison.passed;
    if (o.seconds >= 0) it->times.push_back(o.seconds);
  }
  for (CandidateSummary& c : out) {
    for (double t : c.times) c.totalSeconds += t;
    std::vector<double> t = c.times;
    std::sort(t.begin(), t.end());
    c.medianSeconds = t.empty() ? 0 : t.size() % 2 ? t[t.size() / 2] : (t[t.size() / 2 - 1] + t[t.size() / 2]) / 2;
  }
  return out;
}

std::string summaryTable(const ConformResult& r) {
  std::ostringstream s;
  char line[512];
  std::snprintf(line, sizeof line, "%-40s %-12s %-9s %-4s %8s %6s %6s %6s %6s %10s  %s\n", "case", "renderer", "driver",
                "z", "pixels", "edge", "tie", "real", "depth", "max dz", "verdict");
  s << line;
  for (const CaseOutcome& o : r.outcomes) {
    const Comparison& c = o.comparison;
    // Names and verdicts carry a suite's and a candidate's bytes: made printable for the terminal.
    std::snprintf(line, sizeof line, "%-40s %-12s %-9s %-4s %8llu %6llu %6llu %6llu %6llu %10.3g  %s\n",
                  printable(o.caseName).c_str(), printable(o.renderer).c_str(), o.driver.c_str(), o.depthFormat.c_str(),
                  (unsigned long long)c.pixels, (unsigned long long)c.edge, (unsigned long long)c.tie,
                  (unsigned long long)c.realErrors(), (unsigned long long)c.depth, c.maxDepthError,
                  c.passed ? "PASS" : ("FAIL: " + printable(c.verdict)).c_str());
    s << line;
  }
  for (const std::string& e : r.errors) s << "ERROR: " << printable(e) << "\n";
  for (const std::string& n : r.notes) s << "note: " << printable(n) << "\n";
  const std::vector<CandidateScore> scores = scoreCandidates(r);
  for (const CandidateSummary& c : candidateSummaries(r)) {
    const auto score = std::find_if(scores.begin(), scores.end(), [&](const CandidateScore& x) { return x.label == c.label; });
    std::snprintf(line, sizeof line,
                  "candidate %s: %zu of %zu passed (%.0f%%); score %s of %s; %.2f s in all, %.3f s median per case\n",
                  printable(c.label).c_str(), c.passed, c.comparisons,
                  c.comparisons ? 100.0 * double(c.passed) / double(c.comparisons) : 0.0,
                  roundTripDecimal(score->score).c_str(), roundTripDecimal(score->maxScore).c_str(), c.totalSeconds,
                  c.medianSeconds);
    s << line;
  }
  std::size_t passed = 0;
  for (const CaseOutcome& o : r.outcomes) passed += o.comparison.passed;
  s << passed << " passed, " << (r.outcomes.size() - passed) << " failed\n";
  return s.str();
}

void writeJunit(const ConformResult& r, const std::string& path) {
  std::map<std::string, std::vector<const CaseOutcome*>> byFamily;
  for (const CaseOutcome& o : r.outcomes) byFamily[o.family].push_back(&o);
  std::ostringstream x;
  std::size_t failures = 0;
  for (const CaseOutcome& o : r.outcomes) failures += !o.comparison.passed;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"zbuf conform\" tests=\"" << r.outcomes.size()
    << "\" failures=\"" << failures << "\" errors=\"" << r.errors.size() << "\">\n";
  for (const auto& [family, outcomes] : byFamily) {
    std::size_t f = 0;
    for (const CaseOutcome* o : outcomes) f += !o->comparison.passed;
    x << "  <testsuite name=\"" << escape(family) << "\" tests=\"" << outcomes.size() << "\" failures=\"" << f << "\">\n";
    for (const CaseOutcome* o : outcomes) {
      const Comparison& c = o->comparison;
      x << "    <testcase classname=\"conform." << escape(family) << "\" name=\"" << escape(o->caseName) << " ["
        << escape(!o->candidate ? o->driver + ", " + o->depthFormat : o->renderer + " vs " + o->driver)
        << "]\">\n";
      x << "      <system-out>" << c.pixels << " pixels, " << c.edge << " edge, " << c.tie << " tie, " << c.realErrors()
        << " real, " << c.depth << " depth, max depth error " << c.maxDepthError << "</system-out>\n";
      if (!c.passed) x << "      <failure message=\"" << escape(c.verdict) << "\"/>\n";
      x << "    </testcase>\n";
    }
    x << "  </testsuite>\n";
  }
  for (const std::string& e : r.errors)
    x << "  <testsuite name=\"errors\" tests=\"1\" errors=\"1\"><testcase name=\"run\"><error message=\"" << escape(e)
      << "\"/></testcase></testsuite>\n";
  x << "</testsuites>\n";
  writeFile(path, x.str());
}

void writeHtmlReport(const ConformResult& r, const std::string& outDir, const BaselineDiff* baseline) {
  std::ostringstream h;
  std::size_t passed = 0;
  for (const CaseOutcome& o : r.outcomes) passed += o.comparison.passed;
  h << "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>zbuf conformance</title>\n<style>\n"
       "body{font-family:sans-serif;margin:1.5em;background:#fafafa}table{border-collapse:collapse}"
       "td,th{border:1px solid #ccc;padding:2px 6px;text-align:right;font-size:13px}th{background:#eee}"
       "td.l{text-align:left}.pass{color:#070}.fail{color:#b00;font-weight:bold}"
       "figure{display:inline-block;margin:4px;text-align:center;font-size:12px;vertical-align:top}"
       ".none{display:inline-block;width:240px;padding:1em;border:1px dashed #b00;color:#b00;text-align:left}"
       "img{image-rendering:pixelated;border:1px solid #999;max-width:320px}"
       ".legend span{display:inline-block;width:12px;height:12px;margin:0 4px 0 12px;vertical-align:middle}"
       ".closeups img{max-width:none}section{border-top:2px solid #ddd;margin-top:1.5em}</style></head><body>\n";
  h << "<h1>zbuf conformance</h1>\n<p><b>" << passed << " passed, " << (r.outcomes.size() - passed)
    << " failed</b>";
  if (!r.outcomes.empty()) h << " &mdash; reference: " << escape(r.outcomes.front().referenceRenderer);
  h << "</p>\n";
  if (baseline) {
    // What changed leads: the regressions first, each linked to its case.
    h << "<section id=\"baseline\"><h2>Since the baseline</h2>\n<p>" << escape(baseline->description) << "</p>\n<p><b>"
      << escape(baseline->counts()) << "</b></p>\n";
    bool listed = false;
    for (const CaseChange& c : baseline->changes) {
      if (c.change == Change::StillPassing || c.change == Change::StillFailing) continue;
      if (!listed) h << "<table><tr><th>change</th><th>case</th><th>was</th><th>now</th></tr>\n";
      listed = true;
      const bool bad = c.change == Change::Regressed || (c.change == Change::New && c.now != "PASS");
      std::string who = c.caseName;
      if (c.renderer != "zbuf") who += " [" + c.renderer + "]";
      h << "<tr><td class=\"l " << (bad ? "fail" : "pass") << "\">" << toString(c.change) << "</td><td class=\"l\">"
        << (c.change == Change::Gone ? escape(who)
                                     : "<a href=\"#case-" + escape(c.caseName) + "\">" + escape(who) + "</a>")
        << "</td><td class=\"l\">" << escape(c.was.empty() ? "-" : c.was) << "</td><td class=\"l\">"
        << escape(c.now.empty() ? "-" : c.now) << "</td></tr>\n";
    }
    if (listed) h << "</table>\n";
    h << "</section>\n";
  }
  for (const std::string& e : r.errors) h << "<p class=\"fail\">ERROR: " << escape(e) << "</p>\n";
  for (const std::string& n : r.notes) h << "<p>Note: " << escape(n) << "</p>\n";
  h << "<p class=\"legend\">Mask:<span style=\"background:#404040\"></span>match"
       "<span style=\"background:#3070FF\"></span>edge (ambiguous)<span style=\"background:#20C040\"></span>depth tie"
       "<span style=\"background:#FF2020\"></span>missing<span style=\"background:#FF20FF\"></span>extra"
       "<span style=\"background:#FF9000\"></span>wrong triangle<span style=\"background:#FFFF00\"></span>depth error"
       "<span style=\"background:#FFFFFF;border:1px solid #999\"></span>gap (shared edge drawn by neither)</p>\n";
  const std::vector<CandidateSummary> candidates = candidateSummaries(r);
  if (!candidates.empty()) {
    // Cases by candidate, then each candidate's pass rate and times.
    h << "<h2>Candidates</h2>\n<table><tr><th>case</th>";
    for (const CandidateSummary& c : candidates) h << "<th>" << escape(c.label) << "</th>";
    h << "</tr>\n";
    std::vector<std::string> caseOrder;
    for (const CaseOutcome& o : r.outcomes)
      if (std::find(caseOrder.begin(), caseOrder.end(), o.caseName) == caseOrder.end()) caseOrder.push_back(o.caseName);
    const std::vector<CandidateScore> scores = scoreCandidates(r);
    for (const std::string& name : caseOrder) {
      h << "<tr><td class=\"l\"><a href=\"#case-" << escape(name) << "\">" << escape(name) << "</a></td>";
      for (const CandidateSummary& c : candidates) {
        // Each comparison of the case (one per driver), linked to its verdict and pictures.
        std::string cell;
        bool allPassed = true, any = false;
        for (std::size_t i = 0; i < r.outcomes.size(); ++i) {
          const CaseOutcome& o = r.outcomes[i];
          if (o.caseName != name || !o.candidate || o.renderer != c.label) continue;
          any = true, allPassed = allPassed && o.comparison.passed;
          cell += std::string(cell.empty() ? "" : "<br>") + "<a href=\"#cmp-" + std::to_string(i) + "\">" +
                  (o.comparison.passed ? "PASS" : "FAIL: " + escape(o.comparison.verdict)) + "</a> (" +
                  fmt(o.seconds, "%.2f") + " s)";
        }
        if (!any) h << "<td>-</td>";
        else h << "<td class=\"l " << (allPassed ? "pass" : "fail") << "\">" << cell << "</td>";
      }
      h << "</tr>\n";
    }
    h << "<tr><th>score</th>";
    for (const CandidateSummary& c : candidates) {
      const auto it = std::find_if(scores.begin(), scores.end(), [&](const CandidateScore& x) { return x.label == c.label; });
      h << "<td><b>" << roundTripDecimal(it->score) << " / " << roundTripDecimal(it->maxScore) << "</b> (" << it->passed
        << " of " << it->cases.size() << " cases)</td>";
    }
    h << "</tr><tr><th>comparisons passed</th>";
    for (const CandidateSummary& c : candidates) h << "<td>" << c.passed << " / " << c.comparisons << "</td>";
    h << "</tr><tr><th>time in all</th>";
    for (const CandidateSummary& c : candidates) h << "<td>" << fmt(c.totalSeconds, "%.2f") << " s</td>";
    h << "</tr><tr><th>median per case</th>";
    for (const CandidateSummary& c : candidates) h << "<td>" << fmt(c.medianSeconds, "%.3f") << " s</td>";
    h << "</tr></table>\n<h2>Comparisons</h2>\n";
  }
  h << "<table><tr><th>case</th><th>renderer</th><th>driver</th><th>z</th><th>pixels</th><th>edge</th><th>tie</th><th>real</th>"
       "<th>depth</th><th>max depth error</th><th>PSNR</th><th>verdict</th></tr>\n";
  for (std::size_t i = 0; i < r.outcomes.size(); ++i) {
    const CaseOutcome& o = r.outcomes[i];
    const Comparison& c = o.comparison;
    h << "<tr><td class=\"l\"><a href=\"#case-" << escape(o.caseName) << "\">" << escape(o.caseName) << "</a></td><td>"
      << escape(o.renderer) << "</td><td>" << o.driver << "</td><td>" << o.depthFormat << "</td><td>" << c.pixels << "</td><td>" << c.edge << "</td><td>"
      << c.tie << "</td><td>" << c.realErrors() << "</td><td>" << c.depth << "</td><td>" << fmt(c.maxDepthError) << "</td><td>" << fmt(c.psnr, "%.1f")
      << "</td><td class=\"l " << (c.passed ? "pass\">PASS" : "fail\">FAIL: " + escape(c.verdict)) << "</td></tr>\n";
  }
  h << "</table>\n";
  std::map<std::string, std::vector<const CaseOutcome*>> byCase;
  std::vector<std::string> order;
  for (const CaseOutcome& o : r.outcomes) {
    if (!byCase.count(o.caseName)) order.push_back(o.caseName);
    byCase[o.caseName].push_back(&o);
  }
  for (const std::string& name : order) {
    const std::vector<const CaseOutcome*>& outs = byCase[name];
    const std::string folder = outs.front()->folder;
    h << "<section id=\"case-" << escape(name) << "\"><h2>" << escape(name) << "</h2>\n<div>";
    // A picture in triangle-id colours is shown by its bright copy (the run wrote it beside it);
    // one that is not there, or that the run could not read, by the reason instead.
    auto fig = [&](const std::string& file, const std::string& caption, const std::string& missing = "") {
      const bool shown = fs::exists(fs::path(outDir) / folder / shownPictureName(file));
      const std::string src = folder + "/" + (shown ? shownPictureName(file) : file);
      if (!missing.empty() || !fs::exists(fs::path(outDir) / folder / file)) {
        h << "<figure><div class=\"none\">no picture: " << escape(missing.empty() ? "not written" : missing)
          << "</div><figcaption>" << escape(caption) << "</figcaption></figure>";
        return;
      }
      h << "<figure><a href=\"" << escape(src) << "\"><img src=\"" << escape(src) << "\" alt=\"" << escape(caption)
        << "\"></a><figcaption>" << escape(caption) << (shown ? " (a colour per triangle)" : "")
        << "</figcaption></figure>";
    };
    std::vector<std::string> pictures;
    for (const CaseOutcome* o : outs)
      if (!o->picture.empty() && std::find(pictures.begin(), pictures.end(), o->picture) == pictures.end()) {
        pictures.push_back(o->picture);
        // A candidate's picture that could not be judged (none, unreadable, the wrong size) shows why.
        const bool unread = o->candidate && o->comparison.pixels == 0;
        fig(o->picture, !o->candidate ? "zbuf, " + o->depthFormat : o->renderer, unread ? o->comparison.verdict : "");
      }
    std::vector<std::string> drivers;
    for (const CaseOutcome* o : outs)
      if (std::find(drivers.begin(), drivers.end(), o->driver) == drivers.end()) drivers.push_back(o->driver);
    for (const std::string& d : drivers) fig(d + ".png", d);
    for (const CaseOutcome* o : outs)
      if (!o->picture.empty() && o->comparison.width && fs::exists(fs::path(outDir) / folder / ("mask-" + o->driver + "-" + o->variant + ".png")))
        fig("mask-" + o->driver + "-" + o->variant + ".png", "mask: " + o->renderer + " vs " + o->driver);
    if (fs::exists(fs::path(outDir) / folder / "zbuf-z24-depth.png")) fig("zbuf-z24-depth.png", "zbuf depth");
    for (const std::string& d : drivers)
      if (fs::exists(fs::path(outDir) / folder / (d + "-depth.png"))) fig(d + "-depth.png", d + " depth");
    h << "</div>\n";
    for (const CaseOutcome* o : outs) {
      const Comparison& c = o->comparison;
      const std::string who = !o->candidate ? "zbuf in " + o->depthFormat : o->renderer;
      h << "<h3 id=\"cmp-" << (o - r.outcomes.data()) << "\">" << escape(who) << " vs " << o->driver << ": <span class=\"" << (c.passed ? "pass" : "fail")
        << "\">" << escape(c.verdict) << "</span></h3>\n";
      if (!o->command.empty())
        h << "<p>Ran <code>" << escape(o->command) << "</code>: "
          << (o->timedOut ? std::string("stopped at the time limit")
              : o->signal ? "killed by signal " + std::to_string(o->signal)
                          : "exit status " + std::to_string(o->exitStatus))
          << " after "
          << fmt(o->seconds, "%.3f") << " s (its output: " << escape(o->folder + "/" + o->variant + ".log") << ").</p>\n";
      h << "<p>" << c.covered << " covered pixels; " << c.edge << " edge, " << c.tie << " tie, " << c.missing
        << " missing, " << c.extra << " extra, " << c.wrong << " wrong, " << c.depth << " depth, " << c.gap << " gap";
      if (!o->candidate)  // what only zbuf reports: counts and matrices
        h << "; mean depth error " << fmt(c.meanDepthError) << "; fragments written: zbuf "
          << o->countsOurs.fragmentsWritten << ", " << o->driver << " (occlusion query) "
          << o->countsReference.fragmentsWritten
          << (o->countsOurs.clipped ? "; clipped: " + std::to_string(o->countsOurs.clipped) + " triangles into " +
                                          std::to_string(o->countsOurs.pieces) + " pieces"
                                    : std::string())
          << "; V and P against OpenGL's matrix stacks: "
          << (o->matrixDifference < 0 ? std::string("not compared")
                                      : "largest relative difference " + fmt(o->matrixDifference));
      h << ".</p>\n";
      if (!c.worst.empty()) {
        h << "<table><tr><th>pixel (x, row from top)</th><th>class</th><th>" << escape(o->renderer) << " colour</th><th>triangle</th><th>"
          << o->driver << " colour</th><th>triangle</th><th>" << escape(o->renderer) << " z</th><th>ref z</th><th>edge distance (1/256 px)</th></tr>\n";
        for (const PixelReport& p : c.worst)
          h << "<tr><td>" << p.x << ", " << p.y << "</td><td class=\"l\">" << toString(p.kind) << "</td><td>#" << hex(p.colorA)
            << "</td><td>" << triangleText(p.triangleA) << "</td><td>#" << hex(p.colorB) << "</td><td>"
            << triangleText(p.triangleB) << "</td><td>" << fmt(p.depthA, "%.8f") << "</td><td>" << fmt(p.depthB, "%.8f")
            << "</td><td>" << fmt(p.edgeDistance, "%.2f") << "</td></tr>\n";
        h << "</table>\n";
        // The close-ups the run wrote (harness/neighbourhood.h), where it wrote them.
        std::ostringstream ups;
        for (std::size_t w = 0; w < std::min(c.worst.size(), kCloseUps); ++w) {
          const std::string rel = o->folder + "/" + closeUpName(o->driver, o->variant, w);
          if (!fs::exists(fs::path(outDir) / rel)) continue;
          ups << "<figure><img src=\"" << escape(rel) << "\" alt=\"close-up\"><figcaption>pixel (" << c.worst[w].x
              << ", " << c.worst[w].y << "), " << toString(c.worst[w].kind) << "</figcaption></figure>\n";
        }
        if (!ups.str().empty())
          h << "<p>Close-ups, 15 x 15 pixels enlarged 12 times: " << escape(o->renderer) << " | " << o->driver
            << " | mask; the pixel framed in yellow; outlines of zbuf's triangle in white, " << o->driver
            << "'s in cyan.</p>\n<div class=\"closeups\">" << ups.str() << "</div>\n";
      }
    }
    h << "</section>\n";
  }
  h << "</body></html>\n";
  writeFile((fs::path(outDir) / "index.html").string(), h.str());
}

}  // namespace zbuf
