// The --json document. See json_result.h.
#include "cli/json_result.h"

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "renderer/view/sample_offsets.h"

namespace zbuf::cli {
namespace {

nlohmann::json columnMajor(const glm::dmat4& m) {
  nlohmann::json out = nlohmann::json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out.push_back(m[c][r]);
  return out;
}

}  // namespace

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

nlohmann::json machineJson(const MachineInfo& m) {
  return {{"cpu", m.cpu},
          {"cpus", m.cpus},
          {"vendor", m.vendor},
          {"family", m.family},
          {"model", m.model},
          {"stepping", m.stepping},
          {"features", m.features},
          {"kernel", m.kernel},
          {"clock_source", m.clockSource}};
}

nlohmann::json countsJson(const Counts& c) {
  return {{"input", c.input},
          {"degenerate_3d", c.degenerate3d},
          {"outside", c.outside},
          {"backfacing", c.backfacing},
          {"degenerate_2d", c.degenerate2d},
          {"rasterized", c.rasterized},
          {"clipped", c.clipped},
          {"pieces", c.pieces},
          {"fragments_tested", c.fragmentsTested},
          {"fragments_written", c.fragmentsWritten}};
}

nlohmann::json renderJson(const RenderRequest& p, const std::string& sceneName,
                          const Counts& counts, const std::string& renderer,
                          const std::vector<double>& redrawMs, const std::vector<Counts>& passCounts) {
  const ViewParams& v = p.view;
  nlohmann::json doc;
  doc["renderer"] = renderer;
  doc["scene"] = sceneName;
  doc["size"] = {p.job.width, p.job.height};
  doc["view"] = {{"d1", v.d1}, {"d2", v.d2}, {"fov", v.fov}, {"rx", v.rx}, {"ry", v.ry},
                 {"rz", v.rz}, {"tx", v.tx}, {"ty", v.ty}, {"tz", v.tz},
                 {"camera", p.camera.has_value()}};
  const Frustum& f = p.matrices.frustum;
  doc["frustum"] = {{"left", f.left}, {"right", f.right}, {"bottom", f.bottom},
                    {"top", f.top}, {"near", f.zNear}, {"far", f.zFar}};
  doc["colors"] = std::string(toString(p.colorMode));
  doc["depth_format"] = std::string(toString(p.job.depthFormat));
  doc["frustum_mode"] = std::string(toString(p.frustumMode));
  const ProjectionParams& q = v.projection;
  // The projection's kind and parameters belong to the view; "projection" is P's matrix.
  nlohmann::json& kind = doc["view"]["projection"];
  kind = {{"kind", std::string(toString(q.kind))}};
  if (q.kind == Projection::Axonometric) kind.update({{"alpha", q.alpha}, {"beta", q.beta}});
  if (q.kind == Projection::Oblique)
    kind.update({{"length", q.length}, {"phi", q.phi}, {"face", std::string(toString(q.face))}});
  doc["modelview"] = columnMajor(p.job.eyeFromWorld);
  doc["projection"] = columnMajor(p.job.clipFromEye);
  doc["counts"] = countsJson(counts);
  doc["samples"] = p.samples;
  doc["sample_offsets"] = nlohmann::json::array();
  for (const glm::dvec2& o : sampleOffsets(p.samples)) doc["sample_offsets"].push_back({o.x, o.y});
  if (p.dof.enabled()) doc["dof"] = {{"aperture", p.dof.aperture}, {"focus", p.dof.focus}};
  if (p.shutter > 0 || p.frame != 0) doc["time"] = {{"frame", p.frame}, {"shutter", p.shutter}};
  // Every pass as drawn: its sub-pixel offset, its eye on the lens (world units), its time
  // and its matrices, so that another renderer can draw exactly these passes.
  doc["passes"] = nlohmann::json::array();
  const std::vector<glm::dvec2> offsets = sampleOffsets(p.samples), lens = lensOffsets(p.samples);
  for (std::size_t k = 0; k < p.passes.size(); ++k) {
    const glm::dvec2 eye = p.dof.enabled() ? p.dof.aperture * lens[k] : glm::dvec2(0);
    doc["passes"].push_back({{"sample_offset", {offsets[k].x, offsets[k].y}},
                             {"lens_offset", {eye.x, eye.y}},
                             {"time", p.passes[k].time},
                             {"modelview", columnMajor(p.passes[k].eyeFromWorld)},
                             {"projection", columnMajor(p.passes[k].clipFromEye)}});
  }
  doc["degenerate_polygons"] = p.soup().degeneratePolygons;
  if (passCounts.size() > 1) {
    doc["pass_counts"] = nlohmann::json::array();
    for (const Counts& c : passCounts) doc["pass_counts"].push_back(countsJson(c));
  }
  if (!redrawMs.empty()) {
    doc["redraw_ms"] = {{"median", median(redrawMs)},
                        {"first", redrawMs.front()},
                        {"min", *std::min_element(redrawMs.begin(), redrawMs.end())},
                        {"all", redrawMs}};
  }
  return doc;
}

void writeJson(const std::string& path, const nlohmann::json& doc) {
  std::ofstream out(path);
  out << doc.dump(2) << "\n";
  if (!out) throw std::runtime_error(path + ": cannot write");
}

}  // namespace zbuf::cli
