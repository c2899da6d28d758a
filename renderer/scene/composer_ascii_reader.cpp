// Stage: scene. The ASCII Composer reader: the bytes after the header line in, the scene
// model out. Blocks come in any order; inside a block the fields come in scene_io's order,
// so a message can say what was expected ("scene.sc:41:5: expected 'pos', found 'norm'").
#include <charconv>
#include <cmath>
#include <string>

#include "renderer/scene/composer_detail.h"
#include "renderer/scene/load_scene.h"
#include "renderer/scene/printable.h"

namespace zbuf::composer_detail {
namespace {

class Tokenizer {
 public:
  Tokenizer(std::string_view text, const std::string& name, int firstLine)
      : text_(text), name_(name), line_(firstLine) {}

  struct Token {
    std::string_view text;
    int line, col;
    bool quoted = false;
    std::string value;  // a quoted string with its escapes undone
  };

  // The next token: a brace, a quoted string, or a run of other non-space characters.
  // At the end, a token with empty text.
  Token next() {
    skipSpace();
    Token t{{}, line_, col_, false, {}};
    if (pos_ >= text_.size()) return t;
    const char c = text_[pos_];
    if (c == '{' || c == '}') {
      t.text = text_.substr(pos_, 1);
      advance(1);
      return t;
    }
    if (c == '"') {
      // Escapes (docs/composer-format.md): \" \\ \xHH; a backslash before anything else is
      // itself, so that older files with backslashes in names ("C:\temp") read as before.
      std::size_t end = pos_ + 1;
      for (; end < text_.size() && text_[end] != '"' && text_[end] != '\n'; ++end) {
        if (text_[end] != '\\' || end + 1 >= text_.size()) {
          t.value.push_back(text_[end]);
          continue;
        }
        const char e = text_[end + 1];
        const int hi = end + 2 < text_.size() ? hexDigit(text_[end + 2]) : -1,
                  lo = end + 3 < text_.size() ? hexDigit(text_[end + 3]) : -1;
        if (e == '"' || e == '\\') {
          t.value.push_back(e), end += 1;
        } else if (e == 'x' && hi >= 0 && lo >= 0) {
          t.value.push_back(static_cast<char>(hi * 16 + lo)), end += 3;
        } else {
          t.value.push_back('\\');
        }
      }
      if (end >= text_.size() || text_[end] != '"') fail(t, "unterminated string");
      t.text = text_.substr(pos_ + 1, end - pos_ - 1);
      t.quoted = true;
      advance(end + 1 - pos_);
      return t;
    }
    std::size_t end = pos_;
    while (end < text_.size() && !isSpace(text_[end]) && text_[end] != '{' && text_[end] != '}') ++end;
    t.text = text_.substr(pos_, end - pos_);
    advance(end - pos_);
    return t;
  }

  std::size_t remaining() const { return text_.size() - pos_; }

  [[noreturn]] void fail(const Token& at, const std::string& what) const {
    throw SceneError(name_ + ":" + std::to_string(at.line) + ":" + std::to_string(at.col) + ": " + what);
  }

 private:
  static int hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  }
  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
  void skipSpace() {
    while (pos_ < text_.size() && isSpace(text_[pos_])) advance(1);
  }
  void advance(std::size_t n) {
    for (std::size_t i = 0; i < n; ++i, ++pos_) {
      if (text_[pos_] == '\n') {
        ++line_;
        col_ = 1;
      } else {
        ++col_;
      }
    }
  }

  std::string_view text_;
  const std::string& name_;
  std::size_t pos_ = 0;
  int line_, col_ = 1;
};

std::string shown(const Tokenizer::Token& t) {
  if (t.text.empty() && !t.quoted) return "the end of the file";
  std::string s = "'";  // appended, not one chain of +: gcc 12 warns falsely (-Wrestrict) on that
  s += printable(t.text.substr(0, 40));
  s += t.text.size() > 40 ? "...'" : "'";
  return s;
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& name, int firstLine, bool v21)
      : tok_(text, name, firstLine), v21_(v21) {}

  Scene parse() {
    Scene scene;
    for (;;) {
      const Tokenizer::Token t = tok_.next();
      if (t.text.empty() && !t.quoted) break;
      if (t.text == "camera") {
        if (scene.camera) tok_.fail(t, "a second camera block");
        scene.camera = camera();
      } else if (t.text == "point_light" || t.text == "directional_light" || t.text == "spot_light") {
        scene.lights.push_back(light(t.text));
      } else if (t.text == "sphere" || t.text == "poly_set") {
        scene.objects.push_back(object(t.text == "sphere"));
      } else {
        tok_.fail(t, "expected camera, point_light, directional_light, spot_light, sphere or "
                     "poly_set, found " + shown(t));
      }
    }
    return scene;
  }

 private:
  void expect(std::string_view word) {
    const Tokenizer::Token t = tok_.next();
    if (t.quoted || t.text != word) tok_.fail(t, "expected '" + std::string(word) + "', found " + shown(t));
  }
  float number(std::string_view field) {
    const Tokenizer::Token t = tok_.next();
    float v = 0;
    const char* begin = t.text.data();
    const char* end = begin + t.text.size();
    if (begin != end && *begin == '+') ++begin;
    const auto [p, ec] = std::from_chars(begin, end, v);
    if (t.quoted || t.text.empty() || p != end || (ec != std::errc() && ec != std::errc::result_out_of_range))
      tok_.fail(t, "expected a number for " + std::string(field) + ", found " + shown(t));
    if (ec == std::errc::result_out_of_range && std::abs(std::strtod(std::string(t.text).c_str(), nullptr)) > 1)
      tok_.fail(t, std::string(field) + " is out of float range: " + shown(t));
    if (!std::isfinite(v)) tok_.fail(t, std::string(field) + " is not a finite number: " + shown(t));
    return v;
  }
  glm::vec3 vec3(std::string_view field) {
    glm::vec3 v;
    for (int i = 0; i < 3; ++i) v[i] = number(field);
    return v;
  }
  glm::vec3 field3(std::string_view field) {
    expect(field);
    return vec3(field);
  }
  float field1(std::string_view field) {
    expect(field);
    return number(field);
  }
  // `field` then a whole number no larger than what the rest of the file could hold.
  std::int64_t count(std::string_view field, std::int64_t max) {
    expect(field);
    const Tokenizer::Token t = peek();
    const std::int64_t v = countValue(field);
    if (v > max)
      tok_.fail(t, std::string(field) + " " + printable(t.text) + " is more than the rest of the file can hold");
    return v;
  }
  template <typename Enum>
  Enum keyword(std::string_view field, std::initializer_list<std::pair<std::string_view, Enum>> choices) {
    expect(field);
    const Tokenizer::Token t = tok_.next();
    std::string names;
    for (const auto& [word, value] : choices) {
      if (!t.quoted && t.text == word) return value;
      names += (names.empty() ? "" : ", ") + std::string(word);
    }
    tok_.fail(t, "expected " + names + " for " + std::string(field) + ", found " + shown(t));
  }

  Camera camera() {
    expect("{");
    Camera c;
    c.position = field3("position");
    c.viewDirection = field3("viewDirection");
    c.focalDistance = field1("focalDistance");
    c.orthoUp = field3("orthoUp");
    c.verticalFov = field1("verticalFOV");
    expect("}");
    return c;
  }

  Light light(std::string_view kind) {
    expect("{");
    Light l;
    if (kind == "point_light") {
      l.type = LightType::Point;
      l.position = field3("position");
      l.color = field3("color");
    } else if (kind == "directional_light") {
      l.type = LightType::Directional;
      l.direction = field3("direction");
      l.color = field3("color");
    } else {
      l.type = LightType::Spot;
      l.position = field3("position");
      l.direction = field3("direction");
      l.color = field3("color");
      l.dropOffRate = field1("dropOffRate");
      l.cutOffAngle = field1("cutOffAngle");
    }
    expect("}");
    return l;
  }

  Material material() {
    expect("material");
    expect("{");
    Material m;
    m.diffColor = field3("diffColor");
    m.ambColor = field3("ambColor");
    m.specColor = field3("specColor");
    m.emisColor = field3("emisColor");
    m.shininess = field1("shininess");
    m.ktran = field1("ktran");
    expect("}");
    return m;
  }

  Object object(bool isSphere) {
    expect("{");
    Object o;
    expect("name");
    const Tokenizer::Token n = tok_.next();
    if (n.quoted) {
      o.name = n.value;
    } else if (n.text != "NULL") {
      tok_.fail(n, "expected a quoted name or NULL, found " + shown(n));
    }
    // A material block is at least ~90 characters; older files hold exactly one.
    const std::int64_t materials = v21_ ? count("numMaterials", std::int64_t(tok_.remaining() / 60)) : 1;
    for (std::int64_t i = 0; i < materials; ++i) o.materials.push_back(material());
    if (isSphere) {
      Sphere s;
      s.origin = field3("origin");
      s.radius = field1("radius");
      s.xaxis = field3("xaxis");
      s.xlength = field1("xlength");
      s.yaxis = field3("yaxis");
      s.ylength = field1("ylength");
      s.zaxis = field3("zaxis");
      s.zlength = field1("zlength");
      o.shape = s;
    } else {
      o.shape = polySet(o.materials.size());
    }
    expect("}");
    return o;
  }

  PolySet polySet(std::size_t materialCount) {
    PolySet ps;
    ps.type = keyword<PolySetType>("type", {{"POLYSET_TRI_MESH", PolySetType::TriMesh},
                                            {"POLYSET_FACE_SET", PolySetType::FaceSet},
                                            {"POLYSET_QUAD_MESH", PolySetType::QuadMesh}});
    ps.normType = keyword<NormalType>("normType", {{"PER_VERTEX_NORMAL", NormalType::PerVertex},
                                                   {"PER_FACE_NORMAL", NormalType::PerFace}});
    if (v21_ || peekIs("materialBinding"))
      ps.materialBinding = keyword<MaterialBinding>(
          "materialBinding", {{"PER_OBJECT_MATERIAL", MaterialBinding::PerObject},
                              {"PER_VERTEX_MATERIAL", MaterialBinding::PerVertex}});
    if (v21_ || peekIs("hasTextureCoords"))
      ps.hasTextureCoords = keyword<bool>("hasTextureCoords", {{"TRUE", true}, {"FALSE", false}});
    ps.rowSize = count("rowSize", kMaxRowSize);
    // The shortest polygon, "poly{numVertices 0}", is 18 characters.
    const std::int64_t polys = count("numPolys", std::int64_t(tok_.remaining() / 18));
    const bool normals = ps.normType == NormalType::PerVertex;
    const bool perVertexMaterial = ps.materialBinding == MaterialBinding::PerVertex;
    for (std::int64_t p = 0; p < polys; ++p) {
      expect("poly");
      expect("{");
      // The shortest vertex, "pos 0 0 0", is 9 characters.
      const std::int64_t k = count("numVertices", std::int64_t(tok_.remaining() / 9));
      for (std::int64_t v = 0; v < k; ++v) {
        ps.positions.push_back(field3("pos"));
        if (normals) ps.normals.push_back(field3("norm"));
        if (perVertexMaterial) {
          expect("materialIndex");
          const Tokenizer::Token t = peek();
          const std::int64_t index = countValue("materialIndex");
          if (static_cast<std::size_t>(index) >= materialCount)
            tok_.fail(t, "materialIndex " + std::to_string(index) + " is out of range: the object has " +
                             std::to_string(materialCount) + " material" + (materialCount == 1 ? "" : "s"));
          ps.materialIndices.push_back(index);
        }
        if (ps.hasTextureCoords) {
          const float s = field1("s");
          const float t = field1("t");
          ps.texCoords.push_back({s, t});
        }
      }
      if (ps.positions.size() > 0xFFFFFFF0u) tok_.fail(peek(), "more than 4 billion vertices in one poly_set");
      ps.polygonStart.push_back(static_cast<std::uint32_t>(ps.positions.size()));
      const Tokenizer::Token close = tok_.next();
      if (close.quoted || close.text != "}")
        tok_.fail(close, "expected '}' after " + std::to_string(k) + " vertices (numVertices " + std::to_string(k) +
                             "), found " + shown(close));
    }
    const Tokenizer::Token close = peek();
    if (!close.quoted && close.text == "poly")
      tok_.fail(close, "more poly blocks than numPolys " + std::to_string(polys));
    return ps;
  }

  Tokenizer::Token peek() const {
    Tokenizer copy = tok_;
    return copy.next();
  }
  bool peekIs(std::string_view word) const {
    const Tokenizer::Token t = peek();
    return !t.quoted && t.text == word;
  }
  std::int64_t countValue(std::string_view field) {
    const Tokenizer::Token t = tok_.next();
    std::int64_t v = 0;
    const auto [p, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
    if (t.quoted || t.text.empty() || p != t.text.data() + t.text.size() || ec != std::errc())
      tok_.fail(t, "expected a whole number for " + std::string(field) + ", found " + shown(t));
    if (v < 0) tok_.fail(t, std::string(field) + " is negative: " + shown(t));
    return v;
  }

  Tokenizer tok_;
  bool v21_;  // version 2.1: numMaterials, materialBinding and hasTextureCoords are present
};

}  // namespace

Scene parseAscii(std::string_view body, const std::string& name, int firstLine, bool v21) {
  return Parser(body, name, firstLine, v21).parse();
}

}  // namespace zbuf::composer_detail
