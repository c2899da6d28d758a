// `zbuf bench --edit`. See bench_edit.h. A step is timed as zbuf-view's GUI thread spends it
// (main_window.cpp: hierarchyEdited): the edit in the hierarchy editor, the edited scene's
// update, the viewing state's adoption of it and the render request (the colour table). Two
// requests stay held between steps, as a render in flight and a picture shown hold their
// scenes in the viewer, so the pool copies while it grows; those first steps are reported on
// their own, before the steps that are timed.
#include "cli/bench_edit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <string>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "cli/command_options.h"
#include "cli/json_result.h"
#include "renderer/io/stopwatch.h"
#include "renderer/io/machine_info.h"
#include "renderer/render/software_renderer.h"
#include "renderer/scene/printable.h"
#include "renderer/session/edited_scene.h"
#include "renderer/session/mesh_editing.h"
#include "renderer/session/render_options.h"
#ifdef ZBUF_HAVE_REFERENCE
#include "reference/osmesa_reference.h"
#endif

namespace zbuf::cli {
namespace {

// One kind of step: the first (a rebuild), the ones that copied a held scene while the pool
// grew, then the timed ones.
struct StepRow {
  std::string kind;
  double vertices = 0;  // changed per step, the mean
  double firstMs = 0;
  std::vector<double> copyMs;
  double medianMs = 0, minMs = 0;
};

struct EditRow {
  std::string scene;
  std::uint64_t triangles = 0;
  std::vector<StepRow> steps;
  double rebuildMs = 0, redrawMs = 0, referenceMs = -1;
  EditedScene::Counts counts;
};

class Stepper {
 public:
  Stepper(ViewingState& state, HierarchyEditor& editor, EditedScene& edited)
      : state_(state), editor_(editor), edited_(edited) {}

  // Times one step; true in `copied` when the edited scene copied one first.
  double step(const std::function<void()>& edit, bool& copied) {
    const std::uint64_t copiesBefore = edited_.counts().copied;
    const auto t0 = std::chrono::steady_clock::now();
    edit();
    state_.replaceScene(edited_.update(*state_.scene(), editor_));
    RenderRequest r = state_.request();
    const double t = millisecondsSince(t0);
    held_.push_back(std::move(r));
    while (held_.size() > 2) held_.pop_front();
    copied = edited_.counts().copied != copiesBefore;
    return t;
  }

  // An edit: how many vertices it changes and the change itself, made ready untimed (the
  // viewer finds a brush's vertices from the frame's ids, in time that grows with the brush's
  // pixels, not with the scene).
  using Edit = std::function<std::pair<std::size_t, std::function<void()>>(int)>;

  // The first step, then steps until one copies nothing (at least `warmup`), then `frames`.
  StepRow run(const std::string& kind, int warmup, int frames, const Edit& edit) {
    StepRow row;
    row.kind = kind;
    int i = 0;
    bool copied = false;
    row.firstMs = step(edit(i++).second, copied);
    for (int w = 0; w < warmup || copied; ++w) {
      const double t = step(edit(i++).second, copied);
      if (copied) row.copyMs.push_back(t);
      if (w > 64) break;  // a pool that never settles: the timed steps say so
    }
    std::vector<double> times;
    std::size_t vertices = 0;
    for (int f = 0; f < frames; ++f) {
      auto [n, change] = edit(i++);
      vertices += n;
      times.push_back(step(change, copied));
      if (copied) row.copyMs.push_back(times.back());
    }
    row.vertices = double(vertices) / double(frames);
    row.medianMs = median(times);
    row.minMs = *std::min_element(times.begin(), times.end());
    return row;
  }

  const RenderRequest& last() const { return held_.back(); }

 private:
  ViewingState& state_;
  HierarchyEditor& editor_;
  EditedScene& edited_;
  std::deque<RenderRequest> held_;
};

// Every poly set vertex of the graph with its world position.
std::vector<std::pair<VertexRef, glm::dvec3>> worldVertices(const SceneGraph& g) {
  std::vector<std::pair<VertexRef, glm::dvec3>> out;
  for (std::size_t n = 0; n < g.nodes.size(); ++n) {
    const glm::dmat4 world = g.worldFromNode(int(n));
    for (std::size_t o = 0; o < g.nodes[n].geometry.size(); ++o)
      if (const PolySet* ps = std::get_if<PolySet>(&g.nodes[n].geometry[o].shape))
        for (std::uint32_t v = 0; v < ps->positions.size(); ++v)
          out.push_back({{int(n), int(o), v}, glm::dvec3(world * glm::dvec4(glm::dvec3(ps->positions[v]), 1.0))});
  }
  return out;
}

EditRow measureEdits(const std::string& spec, int width, int height, const EditBenchOptions& o) {
  EditRow row;
  row.scene = spec;
  const std::shared_ptr<const LoadedScene> loaded = loadSceneSource(spec, {});
  row.triangles = loaded->soup.input;
  ViewingState state;
  state.setScene(loaded);
  state.setCanvasSize(width, height);
  HierarchyEditor editor(loaded->graph ? *loaded->graph : graphFromScene(loaded->scene));
  const std::vector<std::pair<VertexRef, glm::dvec3>> vertices = worldVertices(editor.graph());
  if (vertices.empty()) throw UsageError("--scene " + printable(spec) + ": it has no vertices to edit (only spheres)");
  const Bounds3& b = loaded->soup.bounds;
  const glm::dvec3 centre = b.empty() ? glm::dvec3(0) : (b.lo + b.hi) / 2.0;
  const double diagonal = b.empty() ? 1.0 : std::max(glm::length(b.hi - b.lo), 1e-6);
  EditedScene edited;
  Stepper stepper(state, editor, edited);

  // A drag of the vertex nearest the middle and the vertices at its position (the grid's
  // centre: six), back and forth by a thousandth of the scene's size.
  const auto nearest = std::min_element(vertices.begin(), vertices.end(), [&](const auto& a, const auto& c) {
    return glm::length(a.second - centre) < glm::length(c.second - centre);
  });
  const std::vector<VertexRef> moving = sharedVertices(editor.graph(), nearest->first);
  editor.beginVertexDrag(moving);
  row.steps.push_back(stepper.run("drag", o.warmup, o.frames, [&](int i) {
    const double a = 0.001 * diagonal;
    const glm::dvec3 offset(a * (i % 7 - 3), a * (i % 5 - 2), a * (i % 3 - 1));
    return std::pair(moving.size(), std::function<void()>([&editor, offset] { editor.previewVertexOffset(offset); }));
  }));
  editor.commitDrag();

  // What a step cost before the patches: the scene flattened and triangulated again.
  std::vector<double> rebuilds;
  for (int k = 0; k < std::min(o.frames, 3); ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    state.replaceScene(sceneFromGraph(*state.scene(), editor.graph()));
    (void)state.request();
    rebuilds.push_back(millisecondsSince(t0));
  }
  row.rebuildMs = median(rebuilds);

  // Dabs of a brush 2% of the scene wide on the dragged vertex, moving along x, in material
  // colours as the viewer paints; the first gives the object one material per vertex (a rebuild).
  state.setColorMode(ColorMode::Material);
  const double radius = 0.02 * diagonal;
  const glm::dvec3 surface = worldPosition(editor.graph(), nearest->first);
  std::vector<std::pair<VertexRef, glm::dvec3>> near;
  for (const auto& v : worldVertices(editor.graph()))
    if (glm::length(v.second - surface) < 20 * radius) near.push_back(v);
  editor.beginStroke({1, 0, 0});
  row.steps.push_back(stepper.run("dab", o.warmup, o.frames, [&](int i) {
    const glm::dvec3 at = surface + glm::dvec3(radius / 4 * ((i + 32) % 64 - 32), 0, 0);
    std::vector<PaintedVertex> dabs;
    for (const auto& [v, p] : near) {
      const double s = brushFalloff(glm::length(p - at), radius, 0.5);
      if (s > 0) dabs.push_back({v, float(s)});
    }
    const std::size_t n = dabs.size();
    return std::pair(n, std::function<void()>([&editor, dabs = std::move(dabs)] { editor.paint(dabs); }));
  }));
  editor.commitDrag();
  row.counts = edited.counts();

  // The edited scene drawn: zbuf's redraw, and llvmpipe's upload and draw of it.
  const RenderRequest& r = stepper.last();
  SoftwareRenderer renderer(o.threads);
  renderer.prepare(r.soup(), r.colors(), r.passes);
  std::vector<double> redraws;
  for (int k = 0; k < std::min(o.frames, 10); ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    renderer.redraw(r.soup(), r.colors(), r.passes);
    redraws.push_back(millisecondsSince(t0));
  }
  row.redrawMs = median(redraws);
#ifdef ZBUF_HAVE_REFERENCE
  if (o.reference) {
    ReferenceBackend& gl = osmesaBackend(ReferenceDriver::Llvmpipe);
    std::vector<std::uint8_t> rgb;
    std::vector<double> draws;
    renderer.rest();
    for (int k = 0; k < std::min(o.frames, 5); ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      gl.prepare(r.soup(), r.colors(), r.passes);  // the scene changed: its arrays again
      gl.redrawPrepared(rgb);
      draws.push_back(millisecondsSince(t0));
    }
    row.referenceMs = median(draws);
  }
#endif
  return row;
}

std::string copies(const std::vector<double>& ms) {
  if (ms.empty()) return "0";
  std::string out = std::to_string(ms.size()) + " (";
  char number[32];
  for (std::size_t k = 0; k < ms.size(); ++k) {
    std::snprintf(number, sizeof number, "%s%.0f", k ? ", " : "", ms[k]);
    out += number;
  }
  return out + " ms)";
}

}  // namespace

int benchEdit(const EditBenchOptions& o) {
  if (o.frames < 1) throw UsageError("--frames: expected at least 1");
#ifndef ZBUF_HAVE_REFERENCE
  if (o.reference) throw UsageError("--reference: this zbuf was built without OSMesa");
#endif
  const auto [width, height] = parseDims(o.size, "--size: expected WIDTHxHEIGHT such as 512x512");
  const std::vector<std::string> scenes = o.scenes.empty() ? std::vector<std::string>{"grid:707x707"} : o.scenes;
  std::vector<EditRow> rows;
  for (const std::string& s : scenes) {
    rows.push_back(measureEdits(s, width, height, o));
    std::fprintf(stderr, "%s done\n", printable(s).c_str());
  }
  std::printf("One editing step as zbuf-view makes it (the edit, the scene's update, the render request), median of "
              "%d steps after the first ones; 'rebuild' is the step without patches (flatten and triangulate again)\n",
              o.frames);
  std::printf("%-22s %10s %5s %9s %10s %-24s %10s %9s %11s %8s %10s", "scene", "triangles", "step", "vertices",
              "first ms", "copies", "median ms", "min ms", "rebuild ms", "rebuild/", "redraw ms");
  if (o.reference) std::printf(" %12s %10s", "llvmpipe ms", "llvmpipe/");
  std::printf("\n");
  nlohmann::json doc = {{"frames", o.frames}, {"warmup", o.warmup}, {"scenes", nlohmann::json::array()}};
  for (const EditRow& r : rows) {
    nlohmann::json steps = nlohmann::json::array();
    for (const StepRow& s : r.steps) {
      std::printf("%-22s %10llu %5s %9.0f %10.1f %-24s %10.3f %9.3f %11.1f %7.0fx %10.3f", printable(r.scene).c_str(),
                  (unsigned long long)r.triangles, s.kind.c_str(), s.vertices, s.firstMs, copies(s.copyMs).c_str(),
                  s.medianMs, s.minMs, r.rebuildMs, r.rebuildMs / s.medianMs, r.redrawMs);
      if (o.reference) std::printf(" %12.3f %9.0fx", r.referenceMs, r.referenceMs / s.medianMs);
      std::printf("\n");
      steps.push_back({{"kind", s.kind}, {"vertices", s.vertices}, {"first_ms", s.firstMs}, {"copy_ms", s.copyMs},
                       {"median_ms", s.medianMs}, {"min_ms", s.minMs}});
    }
    nlohmann::json rebuilt;
    for (std::size_t k = 0; k < r.counts.rebuilt.size(); ++k)
      rebuilt[std::string(kRebuildReasonNames.entries[k].name)] = r.counts.rebuilt[k];
    doc["scenes"].push_back({{"scene", r.scene}, {"triangles", r.triangles}, {"steps", steps},
                             {"rebuild_ms", r.rebuildMs}, {"redraw_ms", r.redrawMs},
                             {"reference_ms", r.referenceMs}, {"patched", r.counts.patched},
                             {"copied", r.counts.copied}, {"rebuilt", rebuilt}});
  }
  const MachineInfo machine = thisMachine();
  std::printf("machine: %s\n", machine.describe().c_str());
  std::printf("cpu: %s\n", machine.details().c_str());
  doc["machine"] = machineJson(machine);
  std::printf("redraw: zbuf's, the %s kernel, of the scene after the last dab at %dx%d", passKernel().name, width,
              height);
  if (o.reference) std::printf("; llvmpipe's: the scene's arrays handed over again, drawn, glFinish and read back");
  std::printf("\n");
  if (!o.jsonPath.empty()) writeJson(o.jsonPath, doc);
  return 0;
}

}  // namespace zbuf::cli
