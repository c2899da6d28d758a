// A conformance case as the run draws it: the triangles, their colours and the job (with its
// sample passes), made from a case file of a suite (harness/suite.h) through the options
// `zbuf render` takes. Names are "family/case"; `zbuf conform --filter` takes a glob over
// them. What the bundled cases hold: docs/conformance.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "renderer/render/render_job.h"
#include "renderer/scene/triangle_colors.h"
#include "renderer/scene/triangle_soup.h"
#include "renderer/view/view.h"

namespace zbuf {

struct ConformanceCase {
  std::string name, family, description;
  TriangleSoup soup;
  ColorMode colorMode = ColorMode::Random;
  RenderJob job;  // depth format z24; the runner also renders the software side in f32
  // The sliders the job's matrices came from (window-space cases: --projection clip-space,
  // identity matrices); empty for a case built by hand in code.
  std::optional<ViewParams> view;
  std::optional<Camera> camera;
  // Supersampling (contract section 6): the sample passes, each job under its shifted
  // projection; empty for one sample.
  int samples = 1;
  std::vector<RenderJob> passes;
};

struct CaseContext {
  std::string sourceDir;  // the data folder: where examples/ and suites/ live
};

// fnmatch-style: '*' any run, '?' one character.
bool globMatch(const std::string& pattern, const std::string& text);

}  // namespace zbuf
