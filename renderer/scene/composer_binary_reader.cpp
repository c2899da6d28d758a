// Stage: scene. The binary Composer reader: the bytes after the header line in, the scene
// model out. Fields are read one by one with no padding, in the writer's byte order and
// long size, which version 2.1 tells with a long 123456789 and a float 3.1415926.
#include <bit>
#include <cmath>
#include <cstring>
#include <string>

#include "renderer/scene/composer_detail.h"
#include "renderer/scene/load_scene.h"

namespace zbuf::composer_detail {
namespace {

class Reader {
 public:
  Reader(std::string_view bytes, const std::string& name, std::size_t offset, BinaryLayout layout)
      : bytes_(bytes), name_(name), base_(offset), layout_(layout) {}

  [[noreturn]] void fail(const std::string& what) const { failAt(pos_, what); }
  [[noreturn]] void failAt(std::size_t at, const std::string& what) const {
    throw SceneError(name_ + ": byte " + std::to_string(base_ + at) + ": " + what);
  }

  std::size_t remaining() const { return bytes_.size() - pos_; }
  std::size_t position() const { return pos_; }

  std::uint64_t raw(int size, const char* what) {
    if (remaining() < std::size_t(size))
      fail(std::string("the file ends inside ") + what + " (" + std::to_string(size) + " bytes expected, " +
           std::to_string(remaining()) + " left)");
    std::uint64_t v = 0;
    for (int i = 0; i < size; ++i) {
      const std::uint64_t b = static_cast<unsigned char>(bytes_[pos_ + i]);
      v |= layout_.bigEndian ? b << (8 * (size - 1 - i)) : b << (8 * i);
    }
    pos_ += size;
    return v;
  }
  std::int64_t longValue(const char* what) {
    const std::uint64_t v = raw(layout_.longSize, what);
    if (layout_.longSize == 4) return static_cast<std::int32_t>(static_cast<std::uint32_t>(v));
    return static_cast<std::int64_t>(v);
  }
  std::int32_t intValue(const char* what) { return static_cast<std::int32_t>(static_cast<std::uint32_t>(raw(4, what))); }
  float floatValue(const char* what) {
    const std::size_t at = pos_;
    const float f = std::bit_cast<float>(static_cast<std::uint32_t>(raw(4, what)));
    if (!std::isfinite(f)) failAt(at, std::string(what) + " is not a finite number");
    return f;
  }
  glm::vec3 vec3(const char* what) {
    glm::vec3 v;
    for (int i = 0; i < 3; ++i) v[i] = floatValue(what);
    return v;
  }
  // A count whose records take at least minRecord bytes each.
  std::int64_t count(const char* what, std::size_t minRecord) {
    const std::size_t at = pos_;
    const std::int64_t n = longValue(what);
    if (n < 0) failAt(at, std::string(what) + " is negative (" + std::to_string(n) + ")" + hint());
    if (minRecord > 0 && std::uint64_t(n) > remaining() / minRecord)
      failAt(at, std::string(what) + " " + std::to_string(n) + " is more than the remaining " +
                     std::to_string(remaining()) + " bytes can hold" + hint());
    return n;
  }
  template <typename Enum>
  Enum enumValue(std::int64_t v, std::size_t at, const char* what, int count) {
    if (v < 0 || v >= count)
      failAt(at, std::string(what) + " " + std::to_string(v) + " is not one of 0.." + std::to_string(count - 1) + hint());
    return static_cast<Enum>(v);
  }
  std::string hint() const {
    return " (read as " + layout_.name() + "; is the file from another kind of machine?)";
  }
  void skip(std::size_t n) { pos_ += n; }
  std::string_view peekBytes(std::size_t n) const { return bytes_.substr(pos_, n); }
  const BinaryLayout& layout() const { return layout_; }

 private:
  std::string_view bytes_;
  const std::string& name_;
  std::size_t base_;
  std::size_t pos_ = 0;
  BinaryLayout layout_;
};

Material material(Reader& r) {
  Material m;
  m.diffColor = r.vec3("a material's diffColor");
  m.ambColor = r.vec3("a material's ambColor");
  m.specColor = r.vec3("a material's specColor");
  m.emisColor = r.vec3("a material's emisColor");
  m.shininess = r.floatValue("a material's shininess");
  m.ktran = r.floatValue("a material's ktran");
  return m;
}

PolySet polySet(Reader& r, bool v21, std::size_t materialCount) {
  PolySet ps;
  std::size_t at = r.position();
  ps.type = r.enumValue<PolySetType>(r.intValue("a poly_set's type"), at, "poly_set type", 3);
  at = r.position();
  ps.normType = r.enumValue<NormalType>(r.longValue("a poly_set's normType"), at, "normType", 2);
  if (v21) {
    at = r.position();
    ps.materialBinding = r.enumValue<MaterialBinding>(r.intValue("materialBinding"), at, "materialBinding", 2);
    at = r.position();
    ps.hasTextureCoords = r.enumValue<int>(r.intValue("hasTextureCoords"), at, "hasTextureCoords", 2) == 1;
  }
  at = r.position();
  ps.rowSize = r.longValue("rowSize");
  if (ps.rowSize < 0) r.failAt(at, "rowSize is negative (" + std::to_string(ps.rowSize) + ")" + r.hint());
  if (ps.rowSize > kMaxRowSize)
    r.failAt(at, "rowSize " + std::to_string(ps.rowSize) + " is more than any mesh has (at most 2^40)" + r.hint());
  const std::size_t longSize = std::size_t(r.layout().longSize);
  const bool normals = ps.normType == NormalType::PerVertex;
  const bool perVertexMaterial = ps.materialBinding == MaterialBinding::PerVertex;
  const std::size_t vertexSize = 12 + (normals ? 12 : 0) + (perVertexMaterial ? longSize : 0) +
                                 (ps.hasTextureCoords ? 8 : 0);
  const std::int64_t polys = r.count("numPolys", longSize);
  for (std::int64_t p = 0; p < polys; ++p) {
    const std::int64_t k = r.count("numVertices", vertexSize);
    for (std::int64_t v = 0; v < k; ++v) {
      ps.positions.push_back(r.vec3("a vertex position"));
      if (normals) ps.normals.push_back(r.vec3("a vertex normal"));
      if (perVertexMaterial) {
        at = r.position();
        const std::int64_t index = r.longValue("a materialIndex");
        if (index < 0 || std::uint64_t(index) >= materialCount)
          r.failAt(at, "materialIndex " + std::to_string(index) + " is out of range: the object has " +
                           std::to_string(materialCount) + " material" + (materialCount == 1 ? "" : "s"));
        ps.materialIndices.push_back(index);
      }
      if (ps.hasTextureCoords) {
        const float s = r.floatValue("a texture coordinate");
        const float t = r.floatValue("a texture coordinate");
        ps.texCoords.push_back({s, t});
      }
    }
    if (ps.positions.size() > 0xFFFFFFF0u) r.fail("more than 4 billion vertices in one poly_set");
    ps.polygonStart.push_back(static_cast<std::uint32_t>(ps.positions.size()));
  }
  return ps;
}

}  // namespace

Scene parseBinary(std::string_view body, const std::string& name, std::size_t offset, bool v21,
                  BinaryLayout& layout) {
  if (v21) {
    // The marker: a long 123456789 then a float 3.1415926, in the writer's byte order.
    bool found = false;
    for (const BinaryLayout candidate : {BinaryLayout{false, 8}, BinaryLayout{false, 4},
                                         BinaryLayout{true, 4}, BinaryLayout{true, 8}}) {
      Reader probe(body, name, offset, candidate);
      if (probe.remaining() < std::size_t(candidate.longSize) + 4) continue;
      const std::int64_t marker = probe.longValue("the byte-order marker");
      const std::uint32_t bits = static_cast<std::uint32_t>(probe.raw(4, "the float marker"));
      if (marker == kByteOrderMarker && std::bit_cast<float>(bits) == kFloatMarker) {
        layout = candidate;
        found = true;
        break;
      }
    }
    if (!found)
      throw SceneError(name + ": byte " + std::to_string(offset) +
                       ": expected the byte-order marker (a long 123456789 and a float 3.1415926) "
                       "in any of le64, le32, be32, be64");
  }
  Reader r(body, name, offset, layout);
  if (v21) r.skip(std::size_t(layout.longSize) + 4);

  Scene scene;
  Camera cam;
  cam.position = r.vec3("the camera's position");
  cam.viewDirection = r.vec3("the camera's viewDirection");
  cam.focalDistance = r.floatValue("the camera's focalDistance");
  cam.orthoUp = r.vec3("the camera's orthoUp");
  cam.verticalFov = r.floatValue("the camera's verticalFOV");
  const Camera none{{0, 0, 0}, {0, 0, 0}, 0, {0, 0, 0}, 0};
  if (!(cam == none)) scene.camera = cam;

  const std::size_t longSize = std::size_t(layout.longSize);
  const std::int64_t lights = r.count("the light count", 4 + 11 * 4);
  for (std::int64_t i = 0; i < lights; ++i) {
    Light l;
    const std::size_t at = r.position();
    l.type = r.enumValue<LightType>(r.intValue("a light's type"), at, "light type", 3);
    l.position = r.vec3("a light's position");
    l.direction = r.vec3("a light's direction");
    l.color = r.vec3("a light's color");
    l.dropOffRate = r.floatValue("a light's dropOffRate");
    l.cutOffAngle = r.floatValue("a light's cutOffAngle");
    scene.lights.push_back(l);
  }
  const std::int64_t objects = r.count("the object count", 4 + longSize);
  for (std::int64_t i = 0; i < objects; ++i) {
    Object o;
    std::size_t at = r.position();
    const int type = r.enumValue<int>(r.intValue("an object's type"), at, "object type", 2);
    at = r.position();
    const std::int64_t nameLength = r.longValue("an object's name length");
    if (nameLength < -1) r.failAt(at, "the name length is " + std::to_string(nameLength) + r.hint());
    if (nameLength >= 0) {
      if (std::uint64_t(nameLength) + 1 > r.remaining())
        r.failAt(at, "the name length " + std::to_string(nameLength) + " is more than the remaining " +
                         std::to_string(r.remaining()) + " bytes" + r.hint());
      const std::string_view text = r.peekBytes(std::size_t(nameLength) + 1);
      if (text.back() != '\0') r.fail("the object's name does not end with its NUL byte");
      o.name = std::string(text.substr(0, std::size_t(nameLength)));
      r.skip(std::size_t(nameLength) + 1);
    }
    const std::int64_t materials = v21 ? r.count("numMaterials", 14 * 4) : 1;
    for (std::int64_t m = 0; m < materials; ++m) o.materials.push_back(material(r));
    if (type == 0) {
      Sphere s;
      s.origin = r.vec3("a sphere's origin");
      s.radius = r.floatValue("a sphere's radius");
      s.xaxis = r.vec3("a sphere's xaxis");
      s.xlength = r.floatValue("a sphere's xlength");
      s.yaxis = r.vec3("a sphere's yaxis");
      s.ylength = r.floatValue("a sphere's ylength");
      s.zaxis = r.vec3("a sphere's zaxis");
      s.zlength = r.floatValue("a sphere's zlength");
      o.shape = s;
    } else {
      o.shape = polySet(r, v21, o.materials.size());
    }
    scene.objects.push_back(std::move(o));
  }
  if (r.remaining() != 0)
    r.fail(std::to_string(r.remaining()) + " bytes after the last object" + r.hint());
  return scene;
}

}  // namespace zbuf::composer_detail
