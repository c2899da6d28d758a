// Conformance suites as data (docs/suites.md): a case is a JSON file of its own, a suite a
// folder of cases (sub-folders are families) or a manifest listing them. In: paths; out: the
// cases with everything resolved (scene and camera paths, the bars each driver is held to),
// ready for the run (conformance_run.h) or for a candidate's command line. Nothing here
// renders; makeCase loads a case's scene and view through the same options `zbuf render`
// parses, so a case means exactly what its command line means.
#pragma once

#include <initializer_list>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "harness/compare.h"
#include "harness/conformance_cases.h"
#include "renderer/session/render_options.h"

namespace zbuf {

constexpr int kCaseFormatVersion = 1;   // "zbuf-case" in a case file
constexpr int kSuiteFormatVersion = 1;  // "zbuf-suite" in suite.json

// A mistake in a suite or case file: "FILE:LINE:COL: message" (or "FILE: message").
struct SuiteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The bar one comparison is held to: pixels of each class allowed, the depth tolerance, and why.
struct BarSpec {
  Tolerances tolerances;
  std::string rationale;
};

struct SuiteCase {
  std::string name;     // "fill/strips": the file's path in its suite without ".json", or its "name"
  std::string file;     // the case file
  std::string note;     // what it tests
  std::vector<std::string> tags;
  std::string scene;    // as resolved: a generator spec as written, a file as a path from here
  std::string camera;   // likewise; empty for none
  std::vector<std::string> view;          // `zbuf render` view options, e.g. {"--size", "300x300"}
  std::vector<std::string> drivers;       // llvmpipe, softpipe
  std::vector<std::string> depthFormats;  // the software renderer's formats compared: z24, f32
  std::map<std::string, BarSpec> bars;    // "llvmpipe/z24" -> bar, for every driver x format
  // What a candidate earns for passing the case (points; grading, docs/grading.md), and who
  // sees its result on a course's autograder: visible, hidden, after_due_date, after_published.
  double weight = 1;
  std::string visibility = "visible";
  // Set by a run's selectCases (harness/conformance_run.h): the case's place among those the
  // filter matched, so that shards can be merged back into suite order.
  std::size_t index = 0;

  // The `zbuf render` arguments that draw this case: SCENE [--cam FILE] VIEW...
  std::vector<std::string> renderArguments() const;
  const BarSpec& bar(const std::string& driver, const std::string& depthFormat) const;
};

struct Suite {
  std::string path;  // the folder or manifest given
  std::string name;
  std::vector<SuiteCase> cases;  // manifest order, else sorted by name
};

// Throws SuiteError at the first mistake. Reads the folder's suite.json (defaults, an
// optional case list) when there is one.
Suite loadSuite(const std::string& path);

// Every mistake of a suite, one line each (empty: the suite is good): each file parses, every
// field is known and well formed, every scene and camera loads, every view option is known
// and the view is possible.
std::vector<std::string> checkSuite(const std::string& path);

// The bundled suite: suites/bundled in the data folder (renderer/io/data_dir.h).
std::string bundledSuitePath(const std::string& dataDir);

// `args` without the named options and their values (both "--x V" and "--x=V"), e.g. a
// command line's --colors for a candidate, or --cam and --depth-format for a case's view.
std::vector<std::string> withoutOptions(const std::vector<std::string>& args,
                                        std::initializer_list<std::string_view> options);

// The case's command line (renderArguments) read as `zbuf render` reads it; throws SuiteError
// placed at the argument in the case file's "view" that is unknown or wrong.
RenderOptions renderOptions(const SuiteCase& c);

// Loads the case's scene and camera and applies its view (throws SceneError, ViewError or
// SuiteError naming the case file for what cannot be drawn).
ConformanceCase makeCase(const SuiteCase& c);

// The case of that name; throws SuiteError when there is none.
const SuiteCase& findCase(const Suite& suite, const std::string& name);

// The case of that name in the bundled suite of the data folder (the golden images name
// theirs so), made; throws SuiteError when there is none.
ConformanceCase makeBundledCase(const std::string& name, const CaseContext& context);

// A new case file at `path` (NAME.json; folders made as needed). Scene and camera files given
// relative to the working folder are written relative to the case's folder, so that a suite
// folder can move as a whole; absolute ones stay absolute. Throws
// SuiteError when the file exists and `overwrite` is false.
// `bar` is `zbuf suite add --bar` as given, KEY=VALUE each (the candidate bar's fields, with
// depth in z24 steps); a mistake in it throws SuiteError naming the argument.
struct NewCase {
  std::string scene, camera, note;
  std::vector<std::string> view, tags, drivers, bar;
  std::optional<double> weight;
  std::string visibility;  // empty: not written (the suite's default)
};
void writeCaseFile(const std::string& path, const NewCase& c, bool overwrite = false);

// The visibilities a case may have (Gradescope's names).
extern const std::vector<std::string> kVisibilities;

// The bars of the bundled suite's suite.json, by "driver/format" (docs/conformance.md says why).
std::map<std::string, BarSpec> defaultBars();

}  // namespace zbuf
