// Stage: scene. See gltf_hierarchy.h.
#include "renderer/scene/gltf_hierarchy.h"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <system_error>

#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include "renderer/io/atomic_file.h"
#include "renderer/scene/assimp_sandbox.h"
#include "renderer/scene/load_scene.h"
#include "renderer/scene/scene_file.h"
#include "renderer/scene/triangulate.h"

namespace zbuf {
namespace {

// One object's triangles as zbuf draws them (its polygons cut by the contract's rule, spheres
// tessellated at slices x stacks), in its order. With materials per vertex (painted ones),
// each vertex's diffuse colour too; otherwise `colours` is empty.
struct ExportTriangles {
  std::vector<glm::vec3> positions, colours;
};

ExportTriangles exportTriangles(const Object& o, int slices, int stacks) {
  ExportTriangles out;
  if (const auto* sphere = std::get_if<Sphere>(&o.shape)) {
    out.positions = tessellateSphere(*sphere, slices, stacks);
    return out;
  }
  const PolySet& ps = std::get<PolySet>(o.shape);
  const bool perVertex = ps.materialBinding == MaterialBinding::PerVertex && !o.materials.empty() &&
                         ps.materialIndices.size() == ps.positions.size();
  std::vector<glm::vec3> polygon;
  for (std::size_t p = 0; p < ps.polygonCount(); ++p) {
    const std::uint32_t first = ps.polygonStart[p];
    polygon.assign(ps.positions.begin() + first, ps.positions.begin() + ps.polygonStart[p + 1]);
    if (polygon.size() < 3) continue;
    for (std::uint32_t i : triangulatePolygon(polygon)) {
      out.positions.push_back(polygon[i]);
      if (perVertex) out.colours.push_back(o.material(ps.materialIndices[first + i]).diffColor);
    }
  }
  return out;
}

// One Assimp mesh for one object; painted vertices carry their colour as vertex colour 0
// (glTF's COLOR_0).
aiMesh* meshFromObject(const Object& o, unsigned material, int slices, int stacks) {
  const ExportTriangles t = exportTriangles(o, slices, stacks);
  const std::vector<glm::vec3>& tris = t.positions;
  auto* mesh = new aiMesh;
  mesh->mName = aiString(o.name.value_or(""));
  mesh->mMaterialIndex = material;
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mNumVertices = unsigned(tris.size());
  mesh->mVertices = new aiVector3D[std::max<std::size_t>(1, tris.size())];
  for (std::size_t i = 0; i < tris.size(); ++i) mesh->mVertices[i] = aiVector3D(tris[i].x, tris[i].y, tris[i].z);
  if (!t.colours.empty()) {
    mesh->mColors[0] = new aiColor4D[t.colours.size()];
    for (std::size_t i = 0; i < t.colours.size(); ++i)
      mesh->mColors[0][i] = aiColor4D(t.colours[i].r, t.colours[i].g, t.colours[i].b, 1.0f);
  }
  mesh->mNumFaces = unsigned(tris.size() / 3);
  mesh->mFaces = new aiFace[std::max<std::size_t>(1, tris.size() / 3)];
  for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
    aiFace& face = mesh->mFaces[f];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3]{3 * f, 3 * f + 1, 3 * f + 2};
  }
  return mesh;
}

// T R S written out (Assimp's scaling-rotation-position constructor scales the rows, S R,
// which differs from glTF's R S under a non-uniform scale).
aiMatrix4x4 matrixOf(const NodeTransform& t) {
  const glm::dmat4 m = t.matrix();  // column-major: m[column][row]
  aiMatrix4x4 out;
  for (unsigned r = 0; r < 4; ++r)
    for (unsigned c = 0; c < 4; ++c) out[r][c] = ai_real(m[int(c)][int(r)]);
  return out;
}

}  // namespace

SceneGraph loadHierarchy(const std::string& path) {
  {
    SceneFile file(path, kDefaultMaxFileBytes);
    if (isComposerName(path, file.head())) return graphFromScene(readComposerFile(file).scene);
    if (file.empty()) throw SceneError(path + ": the file is empty");
    file.checkSize();
  }
  return importAssimpHierarchy(path);
}

SceneGraph importAssimpHierarchy(const std::string& path) {
  const std::string bytes = importInSandbox(path);
  try {
    return parseSceneGraph(bytes, path);
  } catch (const SceneError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw SceneError(e.what());
  }
}

bool isGltfName(const std::string& path) { return hasExtension(path, ".gltf") || hasExtension(path, ".glb"); }

namespace {

// The folder a save writes into; SceneError when it does not exist.
std::filesystem::path targetFolder(const std::string& path) {
  const std::filesystem::path target(path);
  const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec))
    throw SceneError(path + ": the folder " + folder.string() + " does not exist");
  return folder;
}

// The graph through Assimp's exporter `format` ("gltf2", "glb2"), written as `path`.
void exportGraph(const SceneGraph& graph, const std::string& path, const char* format, const char* what,
                 int sphereSlices, int sphereStacks) {
  graph.validate();
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path folder = targetFolder(path);
  std::error_code ec;

  auto scene = std::make_unique<aiScene>();
  std::vector<const Object*> objects;
  for (const SceneNode& n : graph.nodes)
    for (const Object& o : n.geometry) objects.push_back(&o);
  // One material per object (its first), so each mesh keeps its own base colour.
  scene->mNumMaterials = unsigned(std::max<std::size_t>(1, objects.size()));
  scene->mMaterials = new aiMaterial*[scene->mNumMaterials];
  for (unsigned m = 0; m < scene->mNumMaterials; ++m) {
    auto* mat = new aiMaterial;
    const glm::vec3 c = m < objects.size() && !objects[m]->materials.empty() ? objects[m]->materials[0].diffColor
                                                                            : Material{}.diffColor;
    const aiColor4D colour(c.r, c.g, c.b, 1.0f);
    mat->AddProperty(&colour, 1, AI_MATKEY_BASE_COLOR);
    mat->AddProperty(&colour, 1, AI_MATKEY_COLOR_DIFFUSE);
    scene->mMaterials[m] = mat;
  }
  scene->mNumMeshes = unsigned(objects.size());
  scene->mMeshes = new aiMesh*[std::max<std::size_t>(1, objects.size())];
  for (std::size_t i = 0; i < objects.size(); ++i)
    scene->mMeshes[i] = meshFromObject(*objects[i], unsigned(i), sphereSlices, sphereStacks);

  std::vector<aiNode*> nodes(graph.nodes.size());
  unsigned nextMesh = 0;
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
    const SceneNode& n = graph.nodes[i];
    auto* node = new aiNode(n.name);
    node->mTransformation = matrixOf(n.transform);
    node->mNumMeshes = unsigned(n.geometry.size());
    if (node->mNumMeshes > 0) {
      node->mMeshes = new unsigned[node->mNumMeshes];
      for (unsigned k = 0; k < node->mNumMeshes; ++k) node->mMeshes[k] = nextMesh++;
    }
    nodes[i] = node;
  }
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
    const std::vector<int> kids = graph.children(int(i));
    if (kids.empty()) continue;
    nodes[i]->mNumChildren = unsigned(kids.size());
    nodes[i]->mChildren = new aiNode*[kids.size()];
    for (std::size_t k = 0; k < kids.size(); ++k) {
      nodes[i]->mChildren[k] = nodes[std::size_t(kids[k])];
      nodes[std::size_t(kids[k])]->mParent = nodes[i];
    }
  }
  scene->mRootNode = nodes[0];

  // Exported into a fresh folder beside the target under the target's own name (a .gltf
  // names its .bin by it), then moved into place: a failure leaves the old files alone.
  const fs::path staging = folder / (".zbuf-save-" + target.filename().string());
  fs::remove_all(staging, ec);
  if (!fs::create_directory(staging, ec)) throw SceneError(path + ": cannot write (" + ec.message() + ")");
  Assimp::Exporter exporter;
  const fs::path staged = staging / target.filename();
  if (exporter.Export(scene.get(), format, staged.string()) != AI_SUCCESS) {
    fs::remove_all(staging, ec);
    throw SceneError(path + ": cannot write " + what + " (" + std::string(exporter.GetErrorString()) + ")");
  }
  for (const fs::directory_entry& e : fs::directory_iterator(staging)) {
    fs::rename(e.path(), folder / e.path().filename(), ec);
    if (ec) {
      fs::remove_all(staging, ec);
      throw SceneError(path + ": cannot write (" + ec.message() + ")");
    }
  }
  fs::remove_all(staging, ec);
}

}  // namespace

void saveGltf(const SceneGraph& graph, const std::string& path, int sphereSlices, int sphereStacks) {
  if (!isGltfName(path))
    throw SceneError(path + ": expected a .gltf or .glb file name (glTF 2.0, JSON or binary)");
  exportGraph(graph, path, hasExtension(path, ".glb") ? "glb2" : "gltf2", "glTF", sphereSlices, sphereStacks);
}

// Written here, not by Assimp's exporter: the one in Debian 12 (5.2) writes binary colours as
// four floats under a header that declares four uchars (assimp issue 3827), so its binary
// files cannot be read; and a PLY has one vertex element, so when any object is painted every
// vertex needs a colour (an unpainted object's is its material's).
void savePly(const SceneGraph& graph, const std::string& path, bool binary, int sphereSlices, int sphereStacks) {
  if (!hasExtension(path, ".ply")) throw SceneError(path + ": expected a .ply file name");
  graph.validate();
  targetFolder(path);

  // PLY has no hierarchy: the geometry goes in world space.
  const Scene world = flatten(graph).scene;
  std::vector<ExportTriangles> meshes;
  bool coloured = false;
  for (const Object& o : world.objects) {
    meshes.push_back(exportTriangles(o, sphereSlices, sphereStacks));
    if (!meshes.back().colours.empty()) coloured = true;
    else if (!meshes.back().positions.empty()) meshes.back().colours.assign(meshes.back().positions.size(), o.material(0).diffColor);
  }
  std::size_t vertices = 0;
  for (const ExportTriangles& m : meshes) vertices += m.positions.size();

  std::string out = "ply\nformat ";
  out += binary ? "binary_little_endian" : "ascii";
  out += " 1.0\ncomment written by zbuf\nelement vertex ";
  out += std::to_string(vertices);
  out += "\nproperty float x\nproperty float y\nproperty float z\n";
  if (coloured) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "element face ";
  out += std::to_string(vertices / 3);
  out += "\nproperty list uchar int vertex_indices\nend_header\n";
  auto put = [&out](const auto& value) {
    static_assert(std::endian::native == std::endian::little, "binary PLY is written little-endian");
    out.append(reinterpret_cast<const char*>(&value), sizeof value);
  };
  char line[128];
  for (const ExportTriangles& m : meshes)
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      const glm::vec3& p = m.positions[i];
      // 8 bits a channel, rounded as the renderer rounds a material's colour (packRgb).
      const std::uint32_t rgb = coloured ? packRgb(m.colours[i]) : 0;
      const std::uint8_t r = std::uint8_t(rgb >> 16), g = std::uint8_t(rgb >> 8), b = std::uint8_t(rgb);
      if (binary) {
        put(p.x), put(p.y), put(p.z);
        if (coloured) put(r), put(g), put(b);
        continue;
      }
      // %.9g: a float's shortest exact decimal is at most nine digits.
      int n = std::snprintf(line, sizeof line, "%.9g %.9g %.9g", double(p.x), double(p.y), double(p.z));
      if (coloured) n += std::snprintf(line + n, sizeof line - std::size_t(n), " %d %d %d", r, g, b);
      out.append(line, std::size_t(n));
      out += '\n';
    }
  for (std::int32_t f = 0; std::size_t(f) < vertices / 3; ++f) {
    if (binary) {
      put(std::uint8_t(3)), put(3 * f), put(3 * f + 1), put(3 * f + 2);
    } else {
      out += "3 " + std::to_string(3 * f) + ' ' + std::to_string(3 * f + 1) + ' ' + std::to_string(3 * f + 2) + '\n';
    }
  }
  try {
    writeFileAtomically(path, out);
  } catch (const std::runtime_error& e) {
    throw SceneError(e.what());
  }
}

}  // namespace zbuf
