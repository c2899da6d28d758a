// Stage: scene. Composer files: the header line, the dispatch to the ASCII or binary
// reader, and both writers. See composer.h.
#include "renderer/scene/composer.h"

#include <bit>
#include <charconv>
#include <cstdint>
#include <sstream>

#include "renderer/scene/composer_detail.h"
#include "renderer/scene/load_scene.h"
#include "renderer/scene/printable.h"
#include "renderer/scene/scene_file.h"

namespace zbuf {

std::optional<BinaryLayout> BinaryLayout::parse(std::string_view n) {
  if (n == "le64") return BinaryLayout{false, 8};
  if (n == "le32") return BinaryLayout{false, 4};
  if (n == "be32") return BinaryLayout{true, 4};
  if (n == "be64") return BinaryLayout{true, 8};
  return std::nullopt;
}

std::string BinaryLayout::name() const {
  return std::string(bigEndian ? "be" : "le") + (longSize == 8 ? "64" : "32");
}

bool isComposerData(std::string_view bytes) { return bytes.starts_with("Composer format"); }

ComposerHeader parseComposerHeader(std::string_view bytes, const std::string& name) {
  const std::size_t eol = bytes.find('\n');
  std::string_view header = bytes.substr(0, eol == std::string_view::npos ? bytes.size() : eol);
  if (header.ends_with('\r')) header.remove_suffix(1);
  const std::string expected = "expected the header 'Composer format 2.1 ascii' or 'Composer format 2.1 binary'";
  const std::string found = ", found '" + printable(header.substr(0, 40)) + "'";
  if (!header.starts_with("Composer format ")) throw SceneError(name + ":1:1: " + expected + found);
  const std::string_view rest = header.substr(16);
  const std::size_t space = rest.find(' ');
  const std::string_view version = rest.substr(0, space), kind = space == std::string_view::npos ? "" : rest.substr(space + 1);
  ComposerHeader h;
  const std::size_t dot = version.find('.');
  const auto [p1, e1] = std::from_chars(version.data(), version.data() + (dot == std::string_view::npos ? version.size() : dot), h.versionMajor);
  const auto [p2, e2] = dot == std::string_view::npos
                            ? std::from_chars_result{version.data(), std::errc::invalid_argument}
                            : std::from_chars(version.data() + dot + 1, version.data() + version.size(), h.versionMinor);
  if (e1 != std::errc() || e2 != std::errc() || p2 != version.data() + version.size() || (kind != "ascii" && kind != "binary"))
    throw SceneError(name + ":1:17: " + expected + found);
  if (h.versionMajor > 2 || (h.versionMajor == 2 && h.versionMinor > 1))
    throw SceneError(name + ":1:17: version " + printable(version) + " is newer than 2.1, the newest this reader knows");
  h.encoding = kind == "ascii" ? ComposerEncoding::Ascii : ComposerEncoding::Binary;
  h.bodyStart = eol == std::string_view::npos ? bytes.size() : eol + 1;
  return h;
}

ComposerFile parseComposer(std::string_view bytes, const std::string& name, BinaryLayout legacyLayout) {
  const ComposerHeader h = parseComposerHeader(bytes, name);
  ComposerFile file;
  file.versionMajor = h.versionMajor;
  file.versionMinor = h.versionMinor;
  file.encoding = h.encoding;
  const bool v21 = h.versionMajor == 2 && h.versionMinor == 1;
  const std::string_view body = bytes.substr(h.bodyStart);
  if (h.encoding == ComposerEncoding::Ascii) {
    file.scene = composer_detail::parseAscii(body, name, 2, v21);
  } else {
    file.layout = legacyLayout;
    file.scene = composer_detail::parseBinary(body, name, h.bodyStart, v21, file.layout);
  }
  return file;
}

ComposerFile readComposerFile(SceneFile& file, BinaryLayout legacyLayout) {
  parseComposerHeader(file.head(), file.path());  // a file that is not Composer is refused before it is read
  return parseComposer(file.readAll(), file.path(), legacyLayout);
}

ComposerFile readComposerFile(const std::string& path, BinaryLayout legacyLayout, std::uint64_t maxBytes) {
  SceneFile file(path, maxBytes);
  return readComposerFile(file, legacyLayout);
}

// ---- writers ----

namespace {

std::string num(float v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

std::string vec(const glm::vec3& v) { return num(v.x) + " " + num(v.y) + " " + num(v.z); }

// The reader's escapes (docs/composer-format.md), so that any name reads back byte for byte.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c == 0x7f) {
      appendHexEscape(out, c);
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

void writeMaterial(std::ostringstream& o, const Material& m) {
  o << "  material {\n"
    << "    diffColor " << vec(m.diffColor) << "\n"
    << "    ambColor " << vec(m.ambColor) << "\n"
    << "    specColor " << vec(m.specColor) << "\n"
    << "    emisColor " << vec(m.emisColor) << "\n"
    << "    shininess " << num(m.shininess) << "\n"
    << "    ktran " << num(m.ktran) << "\n"
    << "  }\n";
}

class BinaryWriter {
 public:
  explicit BinaryWriter(BinaryLayout layout) : layout_(layout) {}
  void raw(std::uint64_t v, int size) {
    for (int i = 0; i < size; ++i) {
      const int shift = layout_.bigEndian ? 8 * (size - 1 - i) : 8 * i;
      out_.push_back(static_cast<char>((v >> shift) & 0xFF));
    }
  }
  // A 32-bit layout cannot hold every value the scene model can: refuse rather than write a
  // truncated long that reads back as something else (found by fuzz_composer).
  void longValue(std::int64_t v, const char* what = "a count") {
    if (layout_.longSize == 4 && (v < INT32_MIN || v > INT32_MAX))
      throw SceneError(std::string(what) + " " + std::to_string(v) + " does not fit in the 32-bit longs of " +
                       layout_.name() + ": write le64 or be64 instead (--layout)");
    raw(static_cast<std::uint64_t>(v), layout_.longSize);
  }
  void intValue(std::int32_t v) { raw(static_cast<std::uint32_t>(v), 4); }
  void floatValue(float f) { raw(std::bit_cast<std::uint32_t>(f), 4); }
  void vec3(const glm::vec3& v) {
    floatValue(v.x), floatValue(v.y), floatValue(v.z);
  }
  void bytes(std::string_view s) { out_.append(s); }
  std::string take() { return std::move(out_); }

 private:
  BinaryLayout layout_;
  std::string out_;
};

}  // namespace

std::string writeComposerAscii(const Scene& scene) {
  std::ostringstream o;
  o << "Composer format 2.1 ascii\n";
  if (scene.camera) {
    const Camera& c = *scene.camera;
    o << "camera {\n  position " << vec(c.position) << "\n  viewDirection " << vec(c.viewDirection)
      << "\n  focalDistance " << num(c.focalDistance) << "\n  orthoUp " << vec(c.orthoUp)
      << "\n  verticalFOV " << num(c.verticalFov) << "\n}\n";
  }
  for (const Light& l : scene.lights) {
    switch (l.type) {
      case LightType::Point:
        o << "point_light {\n  position " << vec(l.position) << "\n  color " << vec(l.color) << "\n}\n";
        break;
      case LightType::Directional:
        o << "directional_light {\n  direction " << vec(l.direction) << "\n  color " << vec(l.color) << "\n}\n";
        break;
      case LightType::Spot:
        o << "spot_light {\n  position " << vec(l.position) << "\n  direction " << vec(l.direction)
          << "\n  color " << vec(l.color) << "\n  dropOffRate " << num(l.dropOffRate)
          << "\n  cutOffAngle " << num(l.cutOffAngle) << "\n}\n";
        break;
    }
  }
  for (const Object& obj : scene.objects) {
    const Sphere* sphere = std::get_if<Sphere>(&obj.shape);
    o << (sphere ? "sphere {\n" : "poly_set {\n");
    o << "  name " << (obj.name ? quoted(*obj.name) : "NULL") << "\n";
    o << "  numMaterials " << obj.materials.size() << "\n";
    for (const Material& m : obj.materials) writeMaterial(o, m);
    if (sphere) {
      o << "  origin " << vec(sphere->origin) << "\n  radius " << num(sphere->radius) << "\n  xaxis "
        << vec(sphere->xaxis) << "\n  xlength " << num(sphere->xlength) << "\n  yaxis " << vec(sphere->yaxis)
        << "\n  ylength " << num(sphere->ylength) << "\n  zaxis " << vec(sphere->zaxis) << "\n  zlength "
        << num(sphere->zlength) << "\n}\n";
      continue;
    }
    const PolySet& ps = std::get<PolySet>(obj.shape);
    static const char* types[] = {"POLYSET_TRI_MESH", "POLYSET_FACE_SET", "POLYSET_QUAD_MESH"};
    o << "  type " << types[int(ps.type)] << "\n  normType "
      << (ps.normType == NormalType::PerVertex ? "PER_VERTEX_NORMAL" : "PER_FACE_NORMAL")
      << "\n  materialBinding "
      << (ps.materialBinding == MaterialBinding::PerVertex ? "PER_VERTEX_MATERIAL" : "PER_OBJECT_MATERIAL")
      << "\n  hasTextureCoords " << (ps.hasTextureCoords ? "TRUE" : "FALSE") << "\n  rowSize " << ps.rowSize
      << "\n  numPolys " << ps.polygonCount() << "\n";
    for (std::size_t p = 0; p < ps.polygonCount(); ++p) {
      const std::uint32_t first = ps.polygonStart[p], last = ps.polygonStart[p + 1];
      o << "  poly {\n    numVertices " << (last - first) << "\n";
      for (std::uint32_t v = first; v < last; ++v) {
        o << "    pos " << vec(ps.positions[v]) << "\n";
        if (ps.normType == NormalType::PerVertex) o << "    norm " << vec(ps.normals[v]) << "\n";
        if (ps.materialBinding == MaterialBinding::PerVertex) o << "    materialIndex " << ps.materialIndices[v] << "\n";
        if (ps.hasTextureCoords) o << "    s " << num(ps.texCoords[v].x) << " t " << num(ps.texCoords[v].y) << "\n";
      }
      o << "  }\n";
    }
    o << "}\n";
  }
  return o.str();
}

std::string writeComposerBinary(const Scene& scene, BinaryLayout layout) {
  BinaryWriter w(layout);
  w.bytes("Composer format 2.1 binary\n");
  w.longValue(composer_detail::kByteOrderMarker);
  w.floatValue(composer_detail::kFloatMarker);
  const Camera none{{0, 0, 0}, {0, 0, 0}, 0, {0, 0, 0}, 0};
  const Camera& c = scene.camera ? *scene.camera : none;
  w.vec3(c.position), w.vec3(c.viewDirection), w.floatValue(c.focalDistance), w.vec3(c.orthoUp),
      w.floatValue(c.verticalFov);
  w.longValue(static_cast<std::int64_t>(scene.lights.size()));
  for (const Light& l : scene.lights) {
    w.intValue(int(l.type)), w.vec3(l.position), w.vec3(l.direction), w.vec3(l.color);
    w.floatValue(l.dropOffRate), w.floatValue(l.cutOffAngle);
  }
  w.longValue(static_cast<std::int64_t>(scene.objects.size()));
  for (const Object& obj : scene.objects) {
    const Sphere* sphere = std::get_if<Sphere>(&obj.shape);
    w.intValue(sphere ? 0 : 1);
    if (obj.name) {
      w.longValue(static_cast<std::int64_t>(obj.name->size()));
      w.bytes(*obj.name);
      w.bytes(std::string_view("\0", 1));
    } else {
      w.longValue(-1);
    }
    w.longValue(static_cast<std::int64_t>(obj.materials.size()));
    for (const Material& m : obj.materials) {
      w.vec3(m.diffColor), w.vec3(m.ambColor), w.vec3(m.specColor), w.vec3(m.emisColor);
      w.floatValue(m.shininess), w.floatValue(m.ktran);
    }
    if (sphere) {
      w.vec3(sphere->origin), w.floatValue(sphere->radius), w.vec3(sphere->xaxis), w.floatValue(sphere->xlength);
      w.vec3(sphere->yaxis), w.floatValue(sphere->ylength), w.vec3(sphere->zaxis), w.floatValue(sphere->zlength);
      continue;
    }
    const PolySet& ps = std::get<PolySet>(obj.shape);
    w.intValue(int(ps.type)), w.longValue(int(ps.normType)), w.intValue(int(ps.materialBinding));
    w.intValue(ps.hasTextureCoords ? 1 : 0), w.longValue(ps.rowSize, "rowSize");
    w.longValue(static_cast<std::int64_t>(ps.polygonCount()));
    for (std::size_t p = 0; p < ps.polygonCount(); ++p) {
      const std::uint32_t first = ps.polygonStart[p], last = ps.polygonStart[p + 1];
      w.longValue(last - first);
      for (std::uint32_t v = first; v < last; ++v) {
        w.vec3(ps.positions[v]);
        if (ps.normType == NormalType::PerVertex) w.vec3(ps.normals[v]);
        if (ps.materialBinding == MaterialBinding::PerVertex) w.longValue(ps.materialIndices[v], "materialIndex");
        if (ps.hasTextureCoords) w.floatValue(ps.texCoords[v].x), w.floatValue(ps.texCoords[v].y);
      }
    }
  }
  return w.take();
}

}  // namespace zbuf
