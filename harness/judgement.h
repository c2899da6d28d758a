// Stage: harness, the verdict. One comparison of a conformance case judged from what is in
// memory: the renderer's pictures and counts, the reference's, and the bar. No file is read or
// written and nothing is rendered here, so a verdict can be checked (and changed) apart from
// running the renderers (conformance_run.cpp) and from reporting (conformance_report.cpp).
#pragma once

#include <string>
#include <vector>

#include "harness/compare.h"
#include "harness/conformance_cases.h"
#include "renderer/render/render_job.h"

namespace zbuf {

// What one comparison is judged from.
struct JudgementInput {
  const ConformanceCase* c = nullptr;
  ReferenceDriver driver = ReferenceDriver::Llvmpipe;
  DepthFormat format = DepthFormat::Z24;  // the renderer's; a candidate's is not known
  bool candidate = false;                 // only a candidate's pictures are judged
  Tolerances bar;
  std::string failure;  // non-empty: the renderer gave nothing to compare, and why
  // The renderer's picture (with several samples, their average), its passes (zbuf with
  // several samples) and, for smooth shading, the same job drawn flat in Id colours.
  const RenderResult* ours = nullptr;
  const std::vector<RenderResult>* oursPasses = nullptr;
  const RenderResult* oursId = nullptr;
  // The reference's, the same way, and what it reported.
  const RenderResult* ref = nullptr;
  const std::vector<RenderResult>* refPasses = nullptr;
  const RenderResult* refId = nullptr;
  Counts refCounts;
  double matrixDifference = -1;  // -1: not compared
};

// The verdict and its reasons, the classes and the worst pixels (the mask too, for the report).
Comparison judge(const JudgementInput& in);

// Class counts summed over sample passes; the worst pixels of the passes, real errors first;
// passed only if every pass passed.
Comparison aggregate(const std::vector<Comparison>& passes);

// How far the matrix package's V and P may be from OpenGL's own, relative: 1e-6, grown with
// the depth range's condition (f + n) / (f - n).
double matrixTolerance(const ConformanceCase& c);

}  // namespace zbuf
