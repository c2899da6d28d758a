// Stage: scene. See assimp_import.h.
#include "renderer/scene/assimp_import.h"

#include <csignal>
#include <cstdio>
#include <array>
#include <map>
#include <new>
#include <string_view>
#include <utility>
#include <vector>

#include <sys/resource.h>
#include <unistd.h>

#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "renderer/scene/load_scene.h"

namespace zbuf {
namespace {

// AddressSanitizer reserves terabytes of address space for its shadow memory, so an
// address-space limit makes every import fail under it.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

Object objectFromMesh(const aiScene* ai, const aiMesh* mesh, const std::string& path) {
  Object o;
  if (mesh->mName.length > 0) o.name = std::string(mesh->mName.C_Str());
  Material mat;
  if (mesh->mMaterialIndex < ai->mNumMaterials) {
    const aiMaterial* m = ai->mMaterials[mesh->mMaterialIndex];
    aiColor4D c;
    if (aiGetMaterialColor(m, AI_MATKEY_BASE_COLOR, &c) == AI_SUCCESS ||
        aiGetMaterialColor(m, AI_MATKEY_COLOR_DIFFUSE, &c) == AI_SUCCESS)
      mat.diffColor = {c.r, c.g, c.b};
  }
  o.materials.push_back(mat);
  PolySet ps;
  ps.type = PolySetType::FaceSet;
  // Vertex colours (PLY's red, green, blue; glTF's COLOR_0) become per-vertex materials, one per
  // distinct colour, each the mesh's material with that diffuse colour: what painting makes
  // (docs/editing.md), so a painted PLY or glTF reads back as it was saved.
  const bool coloured = mesh->HasVertexColors(0);
  std::map<std::array<float, 3>, std::int64_t> colourIndex;
  if (coloured) {
    ps.materialBinding = MaterialBinding::PerVertex;
    o.materials.clear();
  }
  for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
    const aiFace& face = mesh->mFaces[f];
    for (unsigned k = 0; k < face.mNumIndices; ++k) {
      const unsigned v = face.mIndices[k];
      if (v >= mesh->mNumVertices)
        throw SceneError(path + ": mesh '" + std::string(mesh->mName.C_Str()) + "' face " + std::to_string(f) +
                         " names vertex " + std::to_string(v) + " of " + std::to_string(mesh->mNumVertices));
      const aiVector3D& p = mesh->mVertices[v];
      ps.positions.push_back({p.x, p.y, p.z});
      if (!coloured) continue;
      const aiColor4D& c = mesh->mColors[0][v];
      const std::array<float, 3> key{c.r, c.g, c.b};
      auto [it, inserted] = colourIndex.try_emplace(key, std::int64_t(o.materials.size()));
      if (inserted) {
        Material m = mat;
        m.diffColor = {c.r, c.g, c.b};
        o.materials.push_back(m);
      }
      ps.materialIndices.push_back(it->second);
    }
    ps.polygonStart.push_back(std::uint32_t(ps.positions.size()));
  }
  if (o.materials.empty()) o.materials.push_back(mat);
  o.shape = std::move(ps);
  return o;
}

NodeTransform transformOf(const aiMatrix4x4& m) {
  aiVector3D scaling, position;
  aiQuaternion rotation;
  m.Decompose(scaling, rotation, position);
  NodeTransform t;
  t.translation = {position.x, position.y, position.z};
  t.rotation = glm::normalize(glm::dquat(rotation.w, rotation.x, rotation.y, rotation.z));
  t.scale = {scaling.x, scaling.y, scaling.z};
  return t;
}

}  // namespace

SceneGraph importAssimpHierarchyInProcess(const std::string& path) {
  Assimp::Importer importer;
  // No aiProcess_PreTransformVertices: the node tree is what this reader is for. No
  // aiProcess_Triangulate: polygons are cut by triangulate.h's rule, as everywhere.
  const aiScene* ai = importer.ReadFile(path, aiProcess_ValidateDataStructure);
  if (!ai) {
    if (std::string_view(importer.GetErrorString()) == "std::bad_alloc") throw std::bad_alloc();
    throw SceneError(path + ": " + importer.GetErrorString());
  }
  if (!ai->mRootNode || (ai->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw SceneError(path + ": incomplete scene (" + importer.GetErrorString() + ")");
  SceneGraph g;
  // Depth first, children in order: the pre-order SceneGraph asks for.
  std::vector<std::pair<const aiNode*, int>> stack{{ai->mRootNode, -1}};
  while (!stack.empty()) {
    const auto [node, parent] = stack.back();
    stack.pop_back();
    SceneNode n;
    n.name = node->mName.length > 0 ? std::string(node->mName.C_Str()) : "node " + std::to_string(g.nodes.size());
    n.parent = parent;
    n.transform = transformOf(node->mTransformation);
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      if (node->mMeshes[k] >= ai->mNumMeshes) throw SceneError(path + ": node '" + n.name + "' names a mesh it lacks");
      n.geometry.push_back(objectFromMesh(ai, ai->mMeshes[node->mMeshes[k]], path));
    }
    const int self = int(g.nodes.size());
    g.nodes.push_back(std::move(n));
    for (unsigned c = node->mNumChildren; c-- > 0;) stack.emplace_back(node->mChildren[c], self);
  }
  return g;
}


std::string importReport(const std::string& path) {
  try {
    // Not "S" + serializeSceneGraph(...): gcc 12 warns (-Wrestrict, a false positive) on that.
    std::string report = "S";
    report += serializeSceneGraph(importAssimpHierarchyInProcess(path));
    return report;
  } catch (const std::bad_alloc&) {
    return "E" + path + ": the file needs more memory than the importer may use (is it corrupt?)";
  } catch (const std::exception& e) {
    return std::string("E") + e.what();
  }
}

MemoryUse memoryUse(int pid) {
  char path[64];
  std::snprintf(path, sizeof path, "/proc/%d/statm", pid);
  std::FILE* f = std::fopen(path, "r");
  if (!f) return {};
  unsigned long long size = 0, resident = 0;
  const int n = std::fscanf(f, "%llu %llu", &size, &resident);
  std::fclose(f);
  const std::uint64_t page = std::uint64_t(::sysconf(_SC_PAGESIZE));
  return n == 2 ? MemoryUse{size * page, resident * page} : MemoryUse{};
}

void limitImportProcess(std::uint64_t memoryAllowance, unsigned cpuSeconds) {
  if (!kAddressSanitizer) {
    const rlim_t cap = rlim_t(memoryUse(int(::getpid())).virtualBytes + memoryAllowance);
    const rlimit limit{cap, cap};
    ::setrlimit(RLIMIT_AS, &limit);
  }
  // The soft limit sends SIGXCPU, the hard one a second later SIGKILL; the parent reports
  // either as the time limit. Processor time, not the clock: a loaded machine slows an
  // import down but does not make it use more processor time.
  const rlimit cpu{rlim_t(cpuSeconds), rlim_t(cpuSeconds) + 1};
  ::setrlimit(RLIMIT_CPU, &cpu);
  // A crash or the limit ends the process by its signal, which the parent reports; no
  // handler inherited (a sanitizer's, a fuzzer's, an embedding program's) runs in its place.
  for (const int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGXCPU}) std::signal(sig, SIG_DFL);
}

}  // namespace zbuf
