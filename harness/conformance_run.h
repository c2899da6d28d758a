// The conformance run: selected cases rendered by the software renderer (z24 and f32) and
// by each OpenGL driver (each in a process of its own, since OSMesa picks its driver once
// per process), compared under each pair's bar, with every picture written to an output
// folder for the report. Used by `zbuf conform` and by the conformance suites.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "harness/compare.h"
#include "harness/conformance_cases.h"
#include "reference/osmesa_reference.h"

namespace zbuf {

// The bar a (driver, software depth format) pair is held to, and why (docs/conformance.md).
struct Bar {
  Tolerances tolerances;
  std::string rationale;
};
Bar barFor(ReferenceDriver driver, DepthFormat softwareFormat);

struct CaseOutcome {
  std::string caseName, family, driver, depthFormat, referenceRenderer;
  Comparison comparison;
  Counts countsOurs, countsReference;
  std::string folder;  // relative to the run's output folder: the case's pictures
  // Largest relative difference between the matrix package's V and P and OpenGL's own
  // (glFrustum, glTranslated, glRotated, gluLookAt read back); -1 for window-space cases.
  double matrixDifference = -1;
};

struct ConformOptions {
  std::string filter = "*";
  std::vector<ReferenceDriver> drivers{ReferenceDriver::Llvmpipe, ReferenceDriver::Softpipe};
  std::vector<DepthFormat> formats{DepthFormat::Z24, DepthFormat::F32};
  std::string outDir;        // empty: keep nothing on disk but a temporary folder
  int shardIndex = 1, shardCount = 1;
  CaseContext context;
  std::function<void(std::size_t done, std::size_t total, const std::string& what)> progress;
};

struct ConformResult {
  std::vector<CaseOutcome> outcomes;
  std::vector<std::string> errors;  // a case or driver that could not run at all
  bool passed() const;
};

// The cases a filter and shard select, in registry order.
std::vector<std::string> selectCases(const std::string& filter, int shardIndex, int shardCount);

ConformResult runConformance(const ConformOptions& options);

// The close-ups of a comparison's worst pixels (harness/neighbourhood.h), in the case's
// folder: at most kCloseUps per comparison.
constexpr std::size_t kCloseUps = 6;
std::string closeUpName(const std::string& driver, const std::string& depthFormat, std::size_t k);

}  // namespace zbuf
