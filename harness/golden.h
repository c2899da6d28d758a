// Golden images (golden/): a manifest of cases, each with its colour (PNG) and depth (EXR,
// float window z) made by the OpenGL reference, and its tolerances as data beside it. The
// renderer is compared with them (our regressions) and so is the reference (a changed
// Mesa). Candidates are written as *.unapproved.* with a diff mask and moved in only by
// approval (scripts/update-goldens), never edited by hand.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "harness/compare.h"
#include "harness/conformance_cases.h"

namespace zbuf {

struct GoldenEntry {
  std::string name;          // the conformance case it renders, e.g. "degenerate/edge-on"
  int samples = 1;
  std::string depthFormat = "z24";
  Tolerances tolerances;
  std::string madeByDriver, madeByRenderer;  // what rendered the stored images
  std::string description;

  std::string colorFile() const { return name + ".png"; }
  std::string depthFile() const { return name + ".exr"; }
};

struct GoldenManifest {
  std::vector<GoldenEntry> entries;
};

GoldenManifest readGoldenManifest(const std::string& dir);   // dir/manifest.json
void writeGoldenManifest(const std::string& dir, const GoldenManifest& manifest);

// The golden images of an entry as a RenderResult (depth from the EXR).
RenderResult readGolden(const std::string& dir, const GoldenEntry& entry);

using CaseRenderer = std::function<RenderResult(const ConformanceCase&)>;

struct GoldenCheck {
  std::string name;
  Comparison comparison;
};

// Renders every entry's case with `render` and compares it with the stored images.
std::vector<GoldenCheck> checkGoldens(const std::string& dir, const CaseContext& context, const CaseRenderer& render);

// Renders candidates with `render`; where one differs from its golden (or there is none),
// writes NAME.unapproved.png, NAME.unapproved.exr and NAME.unapproved-mask.png beside it.
// Returns the names written.
std::vector<std::string> writeGoldenCandidates(const std::string& dir, const CaseContext& context,
                                               const CaseRenderer& render, const std::string& renderer,
                                               const std::string& driver);

// Moves every NAME.unapproved.* in place and records who made them. Returns the names.
std::vector<std::string> approveGoldenCandidates(const std::string& dir);

}  // namespace zbuf
