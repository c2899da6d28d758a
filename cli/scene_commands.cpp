// `zbuf info` and `zbuf convert`. See scene_commands.h.
#include "cli/scene_commands.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "cli/command_options.h"
#include "renderer/session/render_options_cli11.h"
#include "renderer/io/atomic_file.h"
#include "renderer/scene/composer.h"
#include "renderer/scene/generators.h"
#include "renderer/scene/gltf_hierarchy.h"
#include "renderer/scene/load_scene.h"
#include "renderer/scene/printable.h"
#include "renderer/scene/triangle_origin.h"
#include "renderer/scene/triangulate.h"

namespace zbuf::cli {
namespace {

struct InfoOptions {
  std::string file, binaryLayout = "be32", sphereRes = "32x16";
  LimitOptions limits;
};

std::string formatName(const LoadedSource& source) {
  switch (source.kind) {
    case SceneSourceKind::Generator: return "generated";
    case SceneSourceKind::ForeignMesh: return "foreign mesh (Assimp)";
    case SceneSourceKind::Composer: break;
  }
  const ComposerFile& f = source.file;
  return "Composer " + std::to_string(f.versionMajor) + "." + std::to_string(f.versionMinor) +
         (f.encoding == ComposerEncoding::Ascii ? " ascii" : " binary (" + f.layout.name() + ")");
}

TriangleSoup triangulateNamed(const Scene& scene, const TessellationOptions& tess, const std::string& name) {
  try {
    return triangulate(scene, tess);
  } catch (const TriangleBudgetError& e) {
    throw SceneError(name + ": " + e.what());
  }
}

const char* polySetTypeName(PolySetType t) {
  switch (t) {
    case PolySetType::TriMesh: return "POLYSET_TRI_MESH";
    case PolySetType::FaceSet: return "POLYSET_FACE_SET";
    case PolySetType::QuadMesh: return "POLYSET_QUAD_MESH";
  }
  return "?";
}

int info(const InfoOptions& o) {
  const auto [slices, stacks] = parseDims(o.sphereRes, "--sphere-res: expected SLICESxSTACKS such as 32x16");
  if (slices < 3 || stacks < 2) throw UsageError("--sphere-res: expected at least 3 slices and 2 stacks");
  const LoadedSource source = loadAnySource(o.file, o.binaryLayout, o.limits);
  const Scene& scene = source.file.scene;
  const TessellationOptions tess{slices, stacks, o.limits.maxTriangles};
  const TriangleSoup soup = triangulateNamed(scene, tess, o.file);
  std::printf("%s: %s\n", printable(o.file).c_str(), formatName(source).c_str());
  if (scene.camera) {
    const Camera& c = *scene.camera;
    std::printf("camera: position %g %g %g, viewDirection %g %g %g, focalDistance %g, orthoUp %g %g %g, verticalFOV %g rad\n",
                c.position.x, c.position.y, c.position.z, c.viewDirection.x, c.viewDirection.y, c.viewDirection.z,
                c.focalDistance, c.orthoUp.x, c.orthoUp.y, c.orthoUp.z, c.verticalFov);
  } else {
    std::printf("camera: none\n");
  }
  int kinds[3] = {0, 0, 0};
  for (const Light& l : scene.lights) ++kinds[int(l.type)];
  std::printf("lights: %zu (%d point, %d directional, %d spot)\n", scene.lights.size(), kinds[0], kinds[1], kinds[2]);
  std::printf("objects: %zu\n", scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& obj = scene.objects[i];
    Scene one;
    one.objects.push_back(obj);
    const TriangleSoup s = triangulate(one, tess);
    const std::string name = obj.name ? "\"" + printable(*obj.name) + "\"" : "NULL";
    if (const Sphere* sp = std::get_if<Sphere>(&obj.shape)) {
      std::printf("  %zu: sphere %s, %zu material%s, radius %g, %llu triangles (%dx%d)\n", i, name.c_str(),
                  obj.materials.size(), obj.materials.size() == 1 ? "" : "s", sp->radius,
                  (unsigned long long)s.input, slices, stacks);
    } else {
      const PolySet& ps = std::get<PolySet>(obj.shape);
      std::printf("  %zu: poly_set %s, %s, %zu material%s (%s), %zu polygons, %zu vertices, %llu triangles, %llu degenerate\n",
                  i, name.c_str(), polySetTypeName(ps.type), obj.materials.size(), obj.materials.size() == 1 ? "" : "s",
                  ps.materialBinding == MaterialBinding::PerVertex ? "per vertex" : "per object", ps.polygonCount(),
                  ps.positions.size(), (unsigned long long)s.input,
                  (unsigned long long)(s.degenerate3d + s.degeneratePolygons));
    }
  }
  std::printf("triangles: %llu, of which %llu degenerate (zero area or non-finite); %llu polygons with fewer than 3 vertices\n",
              (unsigned long long)soup.input, (unsigned long long)soup.degenerate3d,
              (unsigned long long)soup.degeneratePolygons);
  if (soup.bounds.empty()) {
    std::printf("bounds: empty\n");
  } else {
    std::printf("bounds: %g %g %g .. %g %g %g\n", soup.bounds.lo.x, soup.bounds.lo.y, soup.bounds.lo.z,
                soup.bounds.hi.x, soup.bounds.hi.y, soup.bounds.hi.z);
  }
  // A file or generator with a node tree (glTF and the other Assimp formats, arm:): what the
  // objects above were flattened from, and where to see it.
  const bool hasTree = source.kind == SceneSourceKind::ForeignMesh || o.file.starts_with("arm:");
  if (hasTree) {
    const SceneGraph g = isGeneratorSpec(o.file) ? generateGraph(o.file, o.limits.maxTriangles) : loadHierarchy(o.file);
    std::vector<int> depth(g.nodes.size(), 0);
    int deepest = 0;
    for (std::size_t i = 0; i < g.nodes.size(); ++i) {
      if (g.nodes[i].parent >= 0) depth[i] = depth[std::size_t(g.nodes[i].parent)] + 1;
      deepest = std::max(deepest, depth[i]);
    }
    std::printf("hierarchy: %zu node%s, %d level%s below the root (zbuf tree %s prints it)\n", g.nodes.size(),
                g.nodes.size() == 1 ? "" : "s", deepest, deepest == 1 ? "" : "s", printable(shellCommand({o.file})).c_str());
  }
  return 0;
}

struct ConvertOptions {
  std::string in, out, to, layout = "le64", binaryLayout = "be32";
  LimitOptions limits;
};

int convert(const ConvertOptions& o) {
  if (isGltfName(o.out)) {  // the hierarchy, kept (docs/hierarchy.md)
    const SceneGraph graph = isGeneratorSpec(o.in) ? generateGraph(o.in, o.limits.maxTriangles) : loadHierarchy(o.in);
    saveGltf(graph, o.out);
    return 0;
  }
  const auto layout = BinaryLayout::parse(o.layout);
  if (!layout) throw UsageError("--layout: expected le64, le32, be32 or be64, found '" + o.layout + "'");
  if (!o.to.empty() && o.to != "ascii" && o.to != "binary")
    throw UsageError("--to: expected ascii or binary, found '" + o.to + "'");
  std::string to = o.to;
  const LoadedSource source = loadAnySource(o.in, o.binaryLayout, o.limits);
  const Scene& scene = source.file.scene;
  if (to.empty())
    to = source.kind == SceneSourceKind::Composer && source.file.encoding == ComposerEncoding::Ascii ? "binary" : "ascii";
  std::string bytes;
  try {
    bytes = to == "ascii" ? writeComposerAscii(scene) : writeComposerBinary(scene, *layout);
  } catch (const SceneError& e) {
    throw SceneError(o.out + ": " + e.what());
  }
  writeFileAtomically(o.out, bytes);  // a failure never destroys the input when OUT is IN
  return 0;
}

}  // namespace

void addInfoCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand("info", "Print what a scene file holds: objects, polygons, triangles, "
                                             "materials, lights, camera, bounds, degenerate counts");
  cmd->add_option("FILE", o->file, "Composer .sc/.cam file, foreign mesh, or generator")->required();
  cmd->add_option("--binary-layout", o->binaryLayout, "Layout of binary Composer files older than 2.1")
      ->capture_default_str();
  cmd->add_option("--sphere-res", o->sphereRes, "Sphere tessellation SLICESxSTACKS")->capture_default_str();
  addLimitOptions(*cmd, o->limits);
  cmd->callback([o, &exitCode] { exitCode = info(*o); });
}

struct TreeOptions {
  std::string file;
  LimitOptions limits;
};

int tree(const TreeOptions& o) {
  const SceneGraph g = isGeneratorSpec(o.file) ? generateGraph(o.file, o.limits.maxTriangles) : loadHierarchy(o.file);
  const FlatScene flat = flatten(g);
  const TriangleSoup soup = triangulate(flat.scene);
  std::vector<std::uint64_t> perNode(g.nodes.size(), 0);
  const TriangleOrigins origins(flat.scene, {});
  for (std::uint32_t t = 0; t < origins.triangles(); ++t)
    if (const auto origin = origins.find(t)) ++perNode[std::size_t(flat.objectNode[origin->object])];
  std::printf("%s: %zu nodes, %zu triangles\n", o.file.c_str(), g.nodes.size(), soup.size());
  std::vector<int> depth(g.nodes.size(), 0);
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    const SceneNode& n = g.nodes[i];
    if (n.parent >= 0) depth[i] = depth[std::size_t(n.parent)] + 1;
    const NodeTransform& t = n.transform;
    std::printf("%*s%zu \"%s\": %zu object%s, %llu triangles; t %g %g %g, r %g %g %g %g (w x y z), s %g %g %g\n",
                2 * depth[i], "", i, n.name.c_str(), n.geometry.size(), n.geometry.size() == 1 ? "" : "s",
                (unsigned long long)perNode[i], t.translation.x, t.translation.y, t.translation.z, t.rotation.w,
                t.rotation.x, t.rotation.y, t.rotation.z, t.scale.x, t.scale.y, t.scale.z);
  }
  return 0;
}

void addTreeCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<TreeOptions>();
  CLI::App* cmd = app.add_subcommand("tree", "Print a scene's transformation hierarchy: nodes, their transforms "
                                             "(translation, rotation, scale) and triangles");
  cmd->add_option("FILE", o->file, "glTF (or any file Assimp reads), Composer file, or generator (arm:...)")->required();
  addLimitOptions(*cmd, o->limits);
  cmd->callback([o, &exitCode] { exitCode = tree(*o); });
}

void addGenerateCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<ConvertOptions>();
  CLI::App* cmd = app.add_subcommand("generate", "Write a generated scene (a procedural primitive, arm:, random:, "
                                                 "sphere:, grid:) as a Composer or glTF file, its light included");
  cmd->add_option("SPEC", o->in, "Generator, e.g. torus:1,0.3,64x32, teapot:8, terrain:seed=3,depth=9,roughness=0.6 "
                                 "(docs/primitives.md)")
      ->required();
  cmd->add_option("-o,--output", o->out, "Output file: Composer (.sc), or glTF 2.0 (.gltf, .glb) keeping arm:'s hierarchy")
      ->required();
  cmd->add_option("--to", o->to, "ascii or binary")->default_str("ascii");
  cmd->add_option("--layout", o->layout, "Binary output layout: le64, le32, be32, be64")->capture_default_str();
  addLimitOptions(*cmd, o->limits);
  cmd->callback([o, &exitCode] {
    if (!isGeneratorSpec(o->in))
      throw UsageError("generate: '" + o->in + "' is not a generator (docs/primitives.md); zbuf convert copies files");
    if (o->to.empty()) o->to = "ascii";
    exitCode = convert(*o);
  });
}

void addConvertCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<ConvertOptions>();
  CLI::App* cmd = app.add_subcommand("convert", "Convert a scene to Composer format: binary to ASCII and back "
                                                "(exact), or any readable scene to Composer, or to glTF 2.0 keeping "
                                                "its hierarchy");
  cmd->add_option("IN", o->in, "Input scene (Composer, foreign mesh, or generator)")->required();
  cmd->add_option("OUT", o->out, "Output Composer file, or glTF 2.0 (.gltf, .glb: the hierarchy kept)")->required();
  cmd->add_option("--to", o->to, "ascii or binary (default: the other encoding; ascii for non-Composer input)");
  cmd->add_option("--layout", o->layout, "Binary output layout: le64 (a modern Linux writer), le32, be32 "
                                         "(the course's SGIs), be64")
      ->capture_default_str();
  cmd->add_option("--binary-layout", o->binaryLayout, "Layout of binary input files older than 2.1")
      ->capture_default_str();
  addLimitOptions(*cmd, o->limits);
  cmd->callback([o, &exitCode] { exitCode = convert(*o); });
}

}  // namespace zbuf::cli
