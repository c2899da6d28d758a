// The comparison of two renders (A: the renderer under test, B: the reference), pixel by
// pixel in colour and depth. Tolerances are OpenImageIO idiff's (fail threshold, fail
// percent, hard fail, allowed failures) plus a depth tolerance; with the scene and the job,
// every mismatched pixel is also classified by the triangles its colours name (contract
// section 5), the way dEQP separates ambiguous edge pixels from real errors.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "renderer/render/render_job.h"
#include "renderer/scene/triangle_colors.h"
#include "renderer/scene/triangle_soup.h"

namespace zbuf {

struct Tolerances {
  double failThreshold = 0;     // a channel difference (0..255) above this makes a pixel fail
  double failPercent = 0;       // the comparison fails when more than this % of pixels fail
  double hardFail = std::numeric_limits<double>::infinity();  // ... or any channel differs by more
  std::uint64_t allowedFailures = 0;  // ... or more than this many pixels fail
  // The depth two pictures may differ by under the same triangle, at a pixel: depthTolerance
  // (window z) + depthSteps z24 steps (1 / (2^24 - 1) each) + depthSlope times the triangle's
  // depth slope m = max(|dz/dx|, |dz/dy|) in window z per pixel: glPolygonOffset's units and
  // factor (docs/suites.md, "Bars for candidates", says why these). A larger difference is a
  // pixel of class Depth.
  double depthTolerance = 0;
  double depthSteps = 0;
  double depthSlope = 0;
  // Triangle-aware bars (with geometry): how many pixels of each ambiguous class may differ.
  std::uint64_t maxEdge = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t maxTie = std::numeric_limits<std::uint64_t>::max();
  double edgeSubpixels = 2;     // the edge zone: pixel centre within this many 1/256 px of an edge
  // Smooth shading (compareSmooth): the channel difference allowed where both pictures show
  // the same triangle.
  double colorTolerance = 0;
  // Gap pixels allowed (a float rasterizer's edge functions are not exactly antisymmetric, so
  // a centre within about 1e-6 pixel of a shared edge may be left to neither).
  std::uint64_t maxGap = 0;
};

enum class PixelClass : std::uint8_t {
  Match,       // same colour, depth within tolerance
  Edge,        // the centre lies in the edge zone of a triangle either side names
  Tie,         // both triangles cover the centre and their depths there are within tolerance
  Missing,     // B drew a triangle, A drew background: a real error
  Extra,       // A drew a triangle, B drew background: a real error
  Wrong,       // both drew, different triangles (a wrong winner or a wrong colour): a real error
  Depth,       // same triangle, depth differs beyond the tolerance: counted on its own
  // The centre is inside two triangles that share an edge near it, and neither drew it
  // (background, or a third triangle showing through): OpenGL draws it with exactly one.
  // Counted on its own, against the bar's gap allowance.
  Gap,
};

const char* toString(PixelClass c);
// "3 steps + 0.00390625 x slope": a bar's depth allowance, in z24 steps.
std::string depthAllowanceText(const Tolerances& t);
// A class that can fail a comparison (missing, extra, wrong, depth, gap): the worst pixels
// list these first.
bool isRealError(PixelClass c);

struct PixelReport {
  int x = 0, y = 0;                 // raster pixel: column, row from the top
  PixelClass kind = PixelClass::Match;
  std::uint32_t colorA = 0, colorB = 0;
  std::optional<std::uint32_t> triangleA, triangleB;
  float depthA = 1, depthB = 1;
  double edgeDistance = 0;          // sub-pixels to the nearest edge of either triangle
};

struct Comparison {
  int width = 0, height = 0;
  std::uint64_t pixels = 0, covered = 0, matching = 0;
  std::uint64_t edge = 0, tie = 0, missing = 0, extra = 0, wrong = 0, depth = 0, gap = 0;
  std::uint64_t failingPixels = 0;   // idiff's count: channel difference above failThreshold
  double maxChannelDifference = 0;
  double maxDepthError = 0, meanDepthError = 0;  // over pixels where both drew the same triangle
  double depthOffSteps = 0;          // the largest difference at a pixel of class Depth, in z24 steps
  double psnr = std::numeric_limits<double>::infinity();
  bool classified = false;           // geometry was given
  std::vector<PixelReport> worst;    // the real errors first, then the others, at most 20
  std::vector<std::uint8_t> mask;    // RGB8, raster order: a colour per class (see maskColor)
  std::vector<PixelClass> classes;   // the class of every pixel, raster order
  bool passed = false;
  std::string verdict;               // one line: why it passed or failed

  // A triangle missing, extra or the wrong one. Depth is its own class, never a real error.
  std::uint64_t realErrors() const { return missing + extra + wrong; }
};

// The mask's colour of a class: match grey (covered) or black (background), edge blue,
// tie green, missing red, extra magenta, wrong orange, depth yellow, gap white.
std::uint32_t maskColor(PixelClass c, bool covered);

// The geometry that classification needs: the scene's triangles, their colour mode and the
// render job both images came from.
struct CompareGeometry {
  const TriangleSoup* soup = nullptr;
  ColorMode colorMode = ColorMode::Random;
  RenderJob job;
};

// The outline of a scene triangle in raster space (x right, y down, pixels), as the geometry's
// job draws it: its three vertices, or in mode clip its clipped polygon; empty when nothing
// of it is drawn.
std::vector<glm::dvec2> triangleOutline(const CompareGeometry& geometry, std::uint32_t sceneTriangle);

Comparison compare(const RenderResult& a, const RenderResult& b, const Tolerances& tolerances,
                   const CompareGeometry* geometry = nullptr);

// Two averages of sample passes drawn with sample patterns of their own (a candidate's and the
// reference's), in colours that name triangles: a pixel whose 3 x 3 neighbourhood holds one
// colour in each picture (all its samples on one triangle, or all on the background) is judged
// as compare judges it, with half a pixel more of depth slope allowed; any other pixel that
// differs is an edge pixel, since a blend depends on where the samples fell.
Comparison compareAverages(const RenderResult& a, const RenderResult& b, const Tolerances& tolerances,
                           const CompareGeometry& geometry);

// Smooth shading, whose colours name no triangle: the coverage and depth are judged on the
// same job drawn flat in Id colours by both (idA, idB: compare with geometry in Id mode, the
// bar's edges, ties and real errors); then, on every pixel where both Id pictures show the same
// triangle, the smooth pictures' channels may differ by at most tolerances.colorTolerance;
// a pixel beyond it is a real error (class Wrong). `colourDifferences[d]` counts those pixels
// by their largest channel difference d (0, 1, 2, and 3 for 3 or more).
struct SmoothComparison {
  Comparison comparison;
  std::uint64_t colourDifferences[4] = {0, 0, 0, 0};
};
SmoothComparison compareSmooth(const RenderResult& smoothA, const RenderResult& smoothB, const RenderResult& idA,
                               const RenderResult& idB, const Tolerances& tolerances, const CompareGeometry& idGeometry);

}  // namespace zbuf
