// The conformance run: the selected cases of one or more suites (harness/suite.h) rendered by
// each OpenGL driver (each in a process of its own, since OSMesa picks its driver once per
// process) and by the renderer under test, compared under each case's bars, with every
// picture written to an output folder for the report. The renderer under test is zbuf's
// software renderer (in each depth format a case names), or candidates: external commands
// run with the `zbuf render` arguments of each case, judged against llvmpipe by the same
// triangle-aware classes. Used by `zbuf conform` and by the conformance tests.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "harness/compare.h"
#include "harness/conformance_cases.h"
#include "harness/suite.h"
#include "reference/osmesa_reference.h"

namespace zbuf {

// The default bar a (driver, software depth format) pair is held to (suite.h's defaultBars,
// which the bundled suite's suite.json repeats as data), for comparisons outside a suite
// (the viewer's live comparison).
BarSpec barFor(ReferenceDriver driver, DepthFormat softwareFormat);

// An external renderer: `command` is run by /bin/sh with a case's `zbuf render` arguments
// appended (quoted), plus --colors id, -o PNG and, when the case checks depth, --depth EXR.
struct Candidate {
  std::string label, command;
  std::string fileName;  // set by the run: the label made safe and unique for file names
};

// Labels (a grader's, any bytes) as file names: letters, digits, '-', '.' and '_' kept, the rest
// '_', at most 64 of them, never starting with '.'; one made alike by that is numbered (-2, -3).
std::vector<std::string> labelFileNames(const std::vector<std::string>& labels);
// Sets each candidate's fileName from labelFileNames of all their labels.
void nameCandidateFiles(std::vector<Candidate>& candidates);

struct CaseOutcome {
  std::string caseName, family, driver, depthFormat, referenceRenderer;
  // Who was judged: "zbuf", or a candidate's label; the picture judged (in `folder`), and the
  // name that tells this outcome's mask and close-ups apart ("z24", "f32" or "cand-LABEL").
  std::string renderer = "zbuf", picture, variant;
  // Judged as a candidate (any label, "zbuf" too), not as zbuf's own software renderer.
  bool candidate = false;
  // A candidate's run: its exit status (-1: it did not exit, but was ended by `signal` or
  // stopped at the time limit), wall time, command line.
  int exitStatus = 0, signal = 0;
  bool timedOut = false;
  double seconds = -1;
  std::string command;
  Comparison comparison;
  Counts countsOurs, countsReference;
  std::string folder;  // relative to the run's output folder: the case's pictures
  // Largest relative difference between the matrix package's V and P and OpenGL's own
  // (glFrustum, glTranslated, glRotated, gluLookAt read back); -1 when not compared (a candidate).
  double matrixDifference = -1;
};

struct ConformOptions {
  std::vector<std::string> suites;  // suite folders or manifests; empty: the bundled suite
  std::string filter = "*";
  std::vector<ReferenceDriver> drivers{ReferenceDriver::Llvmpipe, ReferenceDriver::Softpipe};
  std::vector<DepthFormat> formats{DepthFormat::Z24, DepthFormat::F32};
  std::string outDir;        // empty: keep nothing on disk but a temporary folder
  int shardIndex = 1, shardCount = 1;
  CaseContext context;               // the data folder (the bundled suite, examples/)
  std::vector<Candidate> candidates;  // judge these instead of zbuf
  double candidateTimeout = 300;      // seconds a candidate may take for one case
  // --sandbox: each candidate in bubblewrap with memory and processor limits, as far as this
  // machine gives them (harness/candidate_sandbox.h; the result's notes say what it lacks).
  bool sandbox = false;
  std::uint64_t candidateMemoryBytes = std::uint64_t(4) << 30;
  // The program that draws the reference side, one process per driver: a zbuf binary, run as
  // `PROGRAM reference-worker ORDER.json` (the zbuf command gives its own path).
  std::string workerProgram;
  std::function<void(std::size_t done, std::size_t total, const std::string& what)> progress;
};

// A case the run selected, with what grading needs of it (harness/grading.h): kept even when
// the case could not be drawn, so that every candidate is scored out of the same points.
struct CaseInfo {
  std::string name, note;
  double weight = 1;
  std::string visibility = "visible";
  // Its place among the cases the filter matched, before sharding: the order a merge of
  // shards puts their cases back in.
  std::size_t index = 0;
};

struct ConformResult {
  std::vector<CaseInfo> cases;  // in suite order
  std::vector<CaseOutcome> outcomes;
  std::vector<std::string> errors;  // a case or driver that could not run at all
  std::vector<std::string> notes;   // how the run went: the sandbox given or lacking, an empty shard
  // No error, every comparison passed, and at least one made, unless no case was selected
  // (an empty shard).
  bool passed() const;
};

// The suites the options name (the bundled one when none), loaded; throws SuiteError.
std::vector<Suite> loadSuites(const ConformOptions& options);
// The cases a filter and shard select, in suite order, each with its SuiteCase::index; throws SuiteError when two suites
// hold cases of the same name.
std::vector<SuiteCase> selectCases(const std::vector<Suite>& suites, const std::string& filter, int shardIndex,
                                   int shardCount);

// Throws SuiteError, before anything runs, for a suite or case file that does not read; a
// case that reads but cannot be drawn is one of the result's errors.
ConformResult runConformance(const ConformOptions& options);

// `zbuf reference-worker ORDER.json`: draws the order's cases with its driver into its output
// folder (a case it cannot draw is a message on stderr, and the run finds no pictures for it).
// Returns the exit status.
int runReferenceWorker(const std::string& orderFile);

// The close-ups of a comparison's worst pixels (harness/neighbourhood.h), in the case's
// folder: at most kCloseUps per comparison.
constexpr std::size_t kCloseUps = 6;
std::string closeUpName(const std::string& driver, const std::string& variant, std::size_t k);

// A picture in triangle-id colours is near black; the run writes beside it, under this name
// ("llvmpipe-shown.png" for "llvmpipe.png"), the same picture with a bright colour per triangle.
std::string shownPictureName(const std::string& picture);

}  // namespace zbuf
