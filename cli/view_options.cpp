// The CLI's view options. See view_options.h.
#include "cli/view_options.h"

#include <charconv>

#include "renderer/scene/assimp_mesh.h"
#include "renderer/scene/load_scene.h"
#include "renderer/scene/triangulate.h"
#include "renderer/view/sample_offsets.h"

namespace zbuf::cli {

std::pair<int, int> parseDims(const std::string& s, const std::string& what) {
  const auto x = s.find('x');
  int w = 0, h = 0;
  bool ok = x != std::string::npos;
  if (ok) {
    const auto [e1, r1] = std::from_chars(s.data(), s.data() + x, w);
    const auto [e2, r2] = std::from_chars(s.data() + x + 1, s.data() + s.size(), h);
    ok = r1 == std::errc() && r2 == std::errc() && e1 == s.data() + x && e2 == s.data() + s.size();
  }
  if (!ok) throw UsageError(what + ", found '" + s + "'");
  return {w, h};
}

Scene loadAnyScene(const std::string& name, const std::string& legacyLayout) {
  LoadOptions options;
  const auto layout = BinaryLayout::parse(legacyLayout);
  if (!layout) throw UsageError("--binary-layout: expected be32, le32, be64 or le64, found '" + legacyLayout + "'");
  options.legacyLayout = *layout;
  options.foreignMeshes = loadAssimpScene;
  return loadScene(name, options);
}

void ViewOptions::addTo(CLI::App& app) {
  app.add_option("SCENE", scene,
                 "Scene: a file, or a generator: random:N[:seed=S][:size=X], sphere:SLICESxSTACKS, "
                 "grid:NxM")
      ->required();
  app.add_option("--cam", camFile, "Camera file (.cam); its camera wins over the scene's");
  app.add_option("--size", size, "Canvas WIDTHxHEIGHT in pixels")->capture_default_str();
  app.add_option("--d1", d1, "Observer to frustum centre (default 5, or the camera's focal distance)");
  app.add_option("--d2", d2, "Near plane to far plane, less than 2*d1 (default 4, or fitted to the scene)");
  app.add_option("--fov", fov, "Full vertical field of view in degrees, 0 < fov < 180 (default 40)");
  app.add_option("--rx", rx, "Rotation about x, degrees, about the frustum centre");
  app.add_option("--ry", ry, "Rotation about y, degrees");
  app.add_option("--rz", rz, "Rotation about z, degrees");
  app.add_option("--tx", tx, "Translation along x, after the rotations");
  app.add_option("--ty", ty, "Translation along y");
  app.add_option("--tz", tz, "Translation along z");
  app.add_option("--colors", colors, "Triangle colours: random, id or material")->capture_default_str();
  app.add_option("--depth-format", depthFormat, "Depth buffer: z24 (24-bit integers) or f32")
      ->capture_default_str();
  app.add_option("--samples", samples, "Samples per pixel, 1 to 256: shifted passes, box-filtered (Red Book jitter "
                                      "tables for 2, 3, 4, 8, 15, 24, 66)")
      ->capture_default_str();
  app.add_option("--sphere-res", sphereRes, "Sphere tessellation SLICESxSTACKS")->capture_default_str();
  app.add_option("--binary-layout", binaryLayout,
                 "Byte order and long size of binary Composer files older than 2.1 (be32, le32, be64, le64)")
      ->capture_default_str();
}

PreparedRender prepare(const ViewOptions& o) {
  PreparedRender p;
  const auto mode = parseColorMode(o.colors);
  if (!mode) throw UsageError("--colors: expected random, id or material, found '" + o.colors + "'");
  const auto format = parseDepthFormat(o.depthFormat);
  if (!format) throw UsageError("--depth-format: expected z24 or f32, found '" + o.depthFormat + "'");
  const auto [w, h] = parseDims(o.size, "--size: expected WIDTHxHEIGHT such as 400x300");
  const auto [slices, stacks] = parseDims(o.sphereRes, "--sphere-res: expected SLICESxSTACKS such as 32x16");
  if (slices < 3 || stacks < 2) throw UsageError("--sphere-res: expected at least 3 slices and 2 stacks");

  p.scene = loadAnyScene(o.scene, o.binaryLayout);
  if (!o.camFile.empty()) {
    Scene camScene = loadAnyScene(o.camFile, o.binaryLayout);
    if (!camScene.camera) throw SceneError(o.camFile + ": holds no camera");
    p.scene.camera = camScene.camera;
  }
  p.soup = triangulate(p.scene, TessellationOptions{slices, stacks});
  p.colorMode = *mode;
  p.colors = triangleColors(p.soup, *mode);
  p.camera = p.scene.camera;

  ViewParams v;
  v.width = w;
  v.height = h;
  if (p.camera) v = viewForCamera(*p.camera, p.soup.bounds, v);
  auto apply = [](double& field, const std::optional<double>& value) {
    if (value) field = *value;
  };
  apply(v.d1, o.d1), apply(v.d2, o.d2), apply(v.fov, o.fov);
  apply(v.rx, o.rx), apply(v.ry, o.ry), apply(v.rz, o.rz);
  apply(v.tx, o.tx), apply(v.ty, o.ty), apply(v.tz, o.tz);
  p.view = v;
  p.matrices = makeViewMatrices(v, p.camera);  // validates
  p.job = RenderJob{w, h, p.matrices.eyeFromWorld, p.matrices.clipFromEye, *format};
  if (o.samples < 1 || o.samples > kMaxSamples)
    throw UsageError("--samples: expected 1 to " + std::to_string(kMaxSamples) + ", found " + std::to_string(o.samples));
  p.samples = o.samples;
  p.passes = samplePasses(v, p.camera, o.samples, *format);
  return p;
}

}  // namespace zbuf::cli
