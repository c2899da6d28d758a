// Stage: harness, the verdict. See judgement.h.
#include "harness/judgement.h"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace zbuf {

// Mesa's matrix stack is float32 and glFrustum subtracts far - near in float, so its
// matrix carries a relative error of about 6e-8 (f + n) / (f - n): 2.3e-5 for d2 = 0.01 at
// d1 = 5 (measured, depth/tiny-d2). The contract's 1e-6 is scaled by that condition number.
double matrixTolerance(const ConformanceCase& c) {
  if (!c.view) return 1e-6;
  const double n = c.view->d1 - c.view->d2 / 2, f = c.view->d1 + c.view->d2 / 2;
  return 1e-6 * std::max(1.0, (f + n) / (f - n));
}

// Class counts summed over the sample passes; the worst pixels of the passes, real errors
// first; passed only if every pass passed.
Comparison aggregate(const std::vector<Comparison>& passes) {
  Comparison sum = passes.front();
  sum.worst.clear();
  sum.pixels = sum.covered = sum.matching = sum.edge = sum.tie = sum.missing = sum.extra = sum.wrong = sum.depth = 0;
  sum.gap = 0;
  sum.failingPixels = 0;
  double meanSum = 0;
  for (std::size_t k = 0; k < passes.size(); ++k) {
    const Comparison& c = passes[k];
    sum.pixels += c.pixels, sum.covered += c.covered, sum.matching += c.matching, sum.edge += c.edge;
    sum.tie += c.tie, sum.missing += c.missing, sum.extra += c.extra, sum.wrong += c.wrong, sum.depth += c.depth;
    sum.gap += c.gap;
    sum.failingPixels += c.failingPixels;
    sum.maxDepthError = std::max(sum.maxDepthError, c.maxDepthError);
    sum.maxChannelDifference = std::max(sum.maxChannelDifference, c.maxChannelDifference);
    sum.psnr = std::min(sum.psnr, c.psnr);
    meanSum += c.meanDepthError;
    for (const PixelReport& p : c.worst)
      if (sum.worst.size() < 20 && (isRealError(p.kind) || k == 0)) sum.worst.push_back(p);
    if (!c.passed && sum.passed) {
      sum.passed = false;
      sum.verdict = "pass " + std::to_string(k + 1) + ": " + c.verdict;
    }
  }
  sum.meanDepthError = meanSum / double(passes.size());
  if (sum.passed)
    sum.verdict = "pass: " + std::to_string(sum.realErrors()) + " real errors, " + std::to_string(sum.edge) +
                  " edge, " + std::to_string(sum.tie) + " tie over " + std::to_string(passes.size()) + " passes";
  return sum;
}

Comparison judge(const JudgementInput& in) {
  const ConformanceCase& c = *in.c;
  const Tolerances& bar = in.bar;
  Comparison result;
  if (!in.failure.empty()) {
    result.width = c.job.width, result.height = c.job.height;
    result.passed = false;
    result.verdict = in.failure;
    return result;
  }
  const RenderResult& ours = *in.ours;
  const RenderResult& ref = *in.ref;
  if (c.samples > 1 && !in.candidate) {
    // Each pass against the same pass, classified under its own shifted projection; then the
    // averages, which against llvmpipe in z24 must be equal to the bit.
    std::vector<Comparison> perPass;
    for (int p = 0; p < c.samples; ++p) {
      const CompareGeometry g{&c.soup, c.colorMode, c.passes[std::size_t(p)]};
      perPass.push_back(compare((*in.oursPasses)[std::size_t(p)], (*in.refPasses)[std::size_t(p)], bar, &g));
    }
    result = aggregate(perPass);
    Tolerances exact;
    exact.depthTolerance = bar.depthTolerance;
    const Comparison averages = compare(ours, ref, exact);
    result.mask = averages.mask;
    if (result.passed && bar.maxEdge == 0 && bar.depthTolerance == 0 && averages.matching != averages.pixels) {
      result.passed = false;
      result.verdict = "the averaged pictures differ in " + std::to_string(averages.pixels - averages.matching) + " pixels";
    } else if (result.passed) {
      result.verdict += "; averages differ in " + std::to_string(averages.pixels - averages.matching) + " pixels";
    }
  } else if (c.samples > 1) {
    // A candidate gives only the average, drawn with a sample pattern of its own: where all of
    // a pixel's samples fall on one triangle its colour names it and is judged as one sample
    // is; a blend near an edge is an edge pixel (compareAverages).
    // With a lens or moving triangles a pass's depth at a pixel is another point's, as far off as
    // the blur is wide: the averages' depths then depend on the lens points and times chosen,
    // and only their colours are judged.
    const bool blurred = std::any_of(c.passes.begin(), c.passes.end(), [&](const RenderJob& p) {
      return p.motion || p.eyeFromWorld != c.passes.front().eyeFromWorld;
    });
    Tolerances averagedBar = bar;
    if (blurred) averagedBar.depthTolerance = std::numeric_limits<double>::infinity();
    const CompareGeometry geometry{&c.soup, c.colorMode, c.job};
    result = compareAverages(ours, ref, averagedBar, geometry);
  } else if (c.job.shading == Shading::Smooth && !in.candidate) {
    RenderJob flat = c.job;
    flat.shading = Shading::Flat;
    const CompareGeometry idGeometry{&c.soup, ColorMode::Id, in.oursId->width ? flat : c.job};
    result = compareSmooth(ours, ref, *in.oursId, *in.refId, bar, idGeometry).comparison;
  } else {
    const CompareGeometry geometry{&c.soup, c.colorMode, c.job};
    result = compare(ours, ref, bar, &geometry);
  }
  // Counts the reference can see must agree too; with llvmpipe in z24 every depth-test pass
  // happens in both, so the occlusion query counts the same fragments. In mode clip OpenGL
  // decides what is outside on its own and reports nothing of it. A candidate reports no
  // counts and no matrices: only its pictures are judged.
  const Counts& counts = ours.counts;
  const bool cpuRule = c.job.frustumMode == FrustumMode::Discard;
  if (in.candidate) {
    // pictures only (above)
  } else if ((cpuRule && in.refCounts.outside != counts.outside) || in.refCounts.input != counts.input) {
    result.passed = false;
    result.verdict = "counts differ: outside " + std::to_string(counts.outside) + " vs " +
                     std::to_string(in.refCounts.outside);
  } else if (in.matrixDifference > matrixTolerance(c)) {
    result.passed = false;
    result.verdict = "the matrix package differs from OpenGL's matrix stacks by " +
                     std::to_string(in.matrixDifference) + " (relative; allowed " +
                     std::to_string(matrixTolerance(c)) + ")";
  } else if (in.driver == ReferenceDriver::Llvmpipe && in.format == DepthFormat::Z24 &&
             in.refCounts.fragmentsWritten != counts.fragmentsWritten) {
    result.passed = false;
    result.verdict = "fragments written differ: " + std::to_string(counts.fragmentsWritten) +
                     " vs the occlusion query's " + std::to_string(in.refCounts.fragmentsWritten);
  }
  return result;
}

}  // namespace zbuf
