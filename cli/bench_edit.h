// `zbuf bench --edit`: the cost of one editing step as the viewer makes it (a vertex drag's
// move, a brush dab), with the scene patched (session/edited_scene.h), beside what rebuilding
// the scene cost, zbuf's redraw of the result and (with --reference) OSMesa llvmpipe's upload
// and draw of it, in one run. docs/editing.md holds the table.
#pragma once

#include <string>
#include <vector>

namespace zbuf::cli {

struct EditBenchOptions {
  std::vector<std::string> scenes;  // default grid:707x707
  std::string size = "512x512";     // the canvas redrawn
  int frames = 30, warmup = 3, threads = 0;
  bool reference = false;
  std::string jsonPath;
};

int benchEdit(const EditBenchOptions& o);

}  // namespace zbuf::cli
