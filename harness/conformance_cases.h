// The conformance cases: generated, seeded scenes with their view, in five families
// (fill, degenerate, frustum, depth, scale), each rendered by the software renderer and by
// the OpenGL reference and compared. Names are "family/case"; `zbuf conform --filter`
// takes a glob over them. What each case holds: docs/conformance.md.
#pragma once

#include <functional>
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
  // The sliders the job's matrices came from, for cases built from a view (the others
  // place triangles in window coordinates with identity matrices).
  std::optional<ViewParams> view;
  std::optional<Camera> camera;
  // Supersampling (contract section 6): the sample passes, each job under its shifted
  // projection; empty for one sample.
  int samples = 1;
  std::vector<RenderJob> passes;
};

struct CaseContext {
  std::string sourceDir;  // where examples/ lives
};

struct CaseInfo {
  std::string name, family, description;
};

// Every case, cheap to list: the scenes are built by makeCase.
const std::vector<CaseInfo>& conformanceCases();

// Throws std::runtime_error for an unknown name or a scene file that is missing.
ConformanceCase makeCase(const std::string& name, const CaseContext& context);

// fnmatch-style: '*' any run, '?' one character.
bool globMatch(const std::string& pattern, const std::string& text);

}  // namespace zbuf
