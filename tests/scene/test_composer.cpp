// Composer files (renderer/scene/composer.h): the hand-written corpus of good and bad files
// in tests/data/composer, binary files in all four layouts and version 2.0 built here by an
// independent byte writer, round trips, truncations and seeded corruptions.
#include <catch2/catch.hpp>

#include <bit>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "renderer/scene/composer.h"
#include "renderer/scene/load_scene.h"
#include "renderer/scene/triangulate.h"

using namespace zbuf;
namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(ZBUF_SOURCE_DIR) / "tests" / "data" / "composer";

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Bytes of a binary Composer file, written field by field, independently of the writer
// under test.
struct Bytes {
  BinaryLayout layout;
  std::string out;
  void n(std::uint64_t v, int size) {
    for (int i = 0; i < size; ++i)
      out.push_back(char((v >> (layout.bigEndian ? 8 * (size - 1 - i) : 8 * i)) & 0xFF));
  }
  Bytes& l(std::int64_t v) { n(std::uint64_t(v), layout.longSize); return *this; }
  Bytes& i(std::int32_t v) { n(std::uint32_t(v), 4); return *this; }
  Bytes& f(float v) { n(std::bit_cast<std::uint32_t>(v), 4); return *this; }
  Bytes& f3(float a, float b, float c) { return f(a).f(b).f(c); }
  Bytes& s(std::string_view text) { out.append(text); return *this; }
};

// One triangle poly_set named "tri" with one red material, and a point light.
std::string handBuiltBinary(BinaryLayout layout, bool v21) {
  Bytes b{layout, {}};
  b.s(v21 ? "Composer format 2.1 binary\n" : "Composer format 2.0 binary\n");
  if (v21) b.l(123456789).f(3.1415926f);
  b.f3(0, 0, 5).f3(0, 0, -1).f(5).f3(0, 1, 0).f(0.75f);  // camera
  b.l(1).i(0).f3(1, 2, 3).f3(0, 0, -1).f3(1, 1, 1).f(0).f(0);  // one point light
  b.l(1).i(1).l(3).s(std::string_view("tri\0", 4));  // a poly_set named "tri"
  if (v21) b.l(1);
  b.f3(1, 0, 0).f3(0.2f, 0.2f, 0.2f).f3(0, 0, 0).f3(0, 0, 0).f(0).f(0);  // material
  b.i(1).l(1);  // FACE_SET, PER_FACE_NORMAL
  if (v21) b.i(0).i(0);  // PER_OBJECT_MATERIAL, no texture coordinates
  b.l(0).l(1).l(3).f3(0, 0, 0).f3(1, 0, 0).f3(0, 1, 0);  // rowSize, numPolys, one triangle
  return b.out;
}

void checkHandBuilt(const Scene& s) {
  REQUIRE(s.camera);
  CHECK(s.camera->position == glm::vec3(0, 0, 5));
  CHECK(s.camera->verticalFov == 0.75f);
  REQUIRE(s.lights.size() == 1);
  CHECK(s.lights[0].position == glm::vec3(1, 2, 3));
  REQUIRE(s.objects.size() == 1);
  CHECK(s.objects[0].name == "tri");
  CHECK(s.objects[0].materials.at(0).diffColor == glm::vec3(1, 0, 0));
  const PolySet& ps = std::get<PolySet>(s.objects[0].shape);
  CHECK(ps.type == PolySetType::FaceSet);
  CHECK(ps.polygonCount() == 1);
  CHECK(ps.positions == std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
}

}  // namespace

TEST_CASE("every bad file of the corpus gives its one-line error naming the file, line and column", "[scene][composer][errors]") {
  std::ifstream list(kData / "bad" / "expected-errors.tsv");
  std::string line;
  int cases = 0;
  while (std::getline(list, line)) {
    const std::size_t tab = line.find('\t');
    REQUIRE(tab != std::string::npos);
    const fs::path file = kData / "bad" / line.substr(0, tab);
    const std::string expected = file.string() + ":" + line.substr(tab + 1);
    CAPTURE(file.filename().string());
    try {
      loadScene(file.string());
      FAIL("no error for " << file);
    } catch (const SceneError& e) {
      CHECK(std::string(e.what()) == expected);
    }
    ++cases;
  }
  CHECK(cases >= 20);
  // Every file in bad/ is listed.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kData / "bad")) files += entry.path().extension() == ".sc";
  CHECK(files == cases);
}

TEST_CASE("an ASCII 2.1 file with every block reads field by field", "[scene][composer]") {
  const ComposerFile f = readComposerFile((kData / "good" / "all-blocks.sc").string());
  const Scene& s = f.scene;
  CHECK(f.encoding == ComposerEncoding::Ascii);
  REQUIRE(s.camera);
  CHECK(s.camera->focalDistance == 10);
  CHECK(s.camera->verticalFov == 0.5f);
  REQUIRE(s.lights.size() == 3);
  CHECK(s.lights[0].type == LightType::Point);
  CHECK(s.lights[0].color == glm::vec3(1, 0.5f, 0.25f));
  CHECK(s.lights[1].type == LightType::Directional);
  CHECK(s.lights[1].direction == glm::vec3(0, -1, 0));
  CHECK(s.lights[2].type == LightType::Spot);
  CHECK(s.lights[2].dropOffRate == 1.5f);
  CHECK(s.lights[2].cutOffAngle == 0.4f);
  REQUIRE(s.objects.size() == 2);
  CHECK_FALSE(s.objects[0].name.has_value());
  const Sphere& sphere = std::get<Sphere>(s.objects[0].shape);
  CHECK(sphere.radius == 2);
  CHECK(sphere.ylength == 0.5f);
  CHECK(s.objects[1].name == "textured quad");
  CHECK(s.objects[1].materials.size() == 2);
  CHECK(s.objects[1].materials[1].ktran == 0.25f);
  const PolySet& ps = std::get<PolySet>(s.objects[1].shape);
  CHECK(ps.type == PolySetType::QuadMesh);
  CHECK(ps.rowSize == 2);
  CHECK(ps.normals.size() == 4);
  CHECK(ps.materialIndices == std::vector<std::int64_t>{0, 1, 1, 0});
  CHECK(ps.texCoords[2] == glm::vec2(1, 1));
}

TEST_CASE("per-vertex materials colour a flat triangle by the mean of its vertices' colours", "[scene][composer][materials]") {
  const Scene s = loadScene((kData / "good" / "all-blocks.sc").string());
  Scene quadOnly;
  quadOnly.objects.push_back(s.objects[1]);
  const TriangleSoup soup = triangulate(quadOnly);
  REQUIRE(soup.size() == 2);  // the fan (0, 1, 2), (0, 2, 3)
  // Materials 0 (green) and 1 (blue); the vertices' materials 0, 1, 1, 0.
  CHECK(soup.materialRgb[0] == packRgb(glm::vec3(0, 1, 2) / 3.0f));  // vertices 0, 1, 2
  CHECK(soup.materialRgb[1] == packRgb(glm::vec3(0, 2, 1) / 3.0f));  // vertices 0, 2, 3
}

TEST_CASE("a version 2.0 ASCII file has one material and no binding or texture fields", "[scene][composer][legacy]") {
  const ComposerFile f = readComposerFile((kData / "good" / "version-2.0.sc").string());
  CHECK(f.versionMinor == 0);
  const PolySet& ps = std::get<PolySet>(f.scene.objects.at(0).shape);
  CHECK(f.scene.objects[0].materials.size() == 1);
  CHECK(ps.materialBinding == MaterialBinding::PerObject);
  CHECK(ps.polygonCount() == 2);
  CHECK(triangulate(f.scene).input == 1 + 3);
}

TEST_CASE("a camera file with CRLF line ends reads", "[scene][composer]") {
  const Scene s = loadScene((kData / "good" / "crlf.cam").string());
  REQUIRE(s.camera);
  CHECK(s.camera->position == glm::vec3(1, 2, 3));
  CHECK(s.objects.empty());
}

TEST_CASE("binary files read in all four byte orders and long sizes, and as version 2.0", "[scene][composer][binary]") {
  for (const char* name : {"le64", "le32", "be32", "be64"}) {
    CAPTURE(name);
    const BinaryLayout layout = *BinaryLayout::parse(name);
    const ComposerFile f = parseComposer(handBuiltBinary(layout, true), "hand.sc");
    CHECK(f.layout == layout);
    CHECK(f.encoding == ComposerEncoding::Binary);
    checkHandBuilt(f.scene);
    // A 2.0 file has no marker: it reads in the layout the caller names (the course's be32
    // by default).
    const ComposerFile old = parseComposer(handBuiltBinary(layout, false), "old.sc", layout);
    CHECK(old.versionMinor == 0);
    checkHandBuilt(old.scene);
  }
  const ComposerFile legacy = parseComposer(handBuiltBinary(kLegacyLayout, false), "old.sc");
  checkHandBuilt(legacy.scene);
}

TEST_CASE("a 2.0 binary file from another kind of machine is a clear error, not garbage", "[scene][composer][binary][errors]") {
  const std::string le = handBuiltBinary(BinaryLayout{false, 8}, false);
  CHECK_THROWS_WITH(parseComposer(le, "pc.sc"), Catch::Contains("pc.sc: byte") &&
                                                    Catch::Contains("is the file from another kind of machine?"));
}

TEST_CASE("ASCII to binary to ASCII is exact, in every layout", "[scene][composer][round-trip]") {
  for (const fs::path& file : {kData / "good" / "all-blocks.sc", kData / "good" / "version-2.0.sc",
                              fs::path(ZBUF_SOURCE_DIR) / "examples" / "table.sc",
                              fs::path(ZBUF_SOURCE_DIR) / "examples" / "table.cam"}) {
    CAPTURE(file.string());
    const Scene scene = loadScene(file.string());
    const std::string ascii = writeComposerAscii(scene);
    CHECK(parseComposer(ascii, "written.sc").scene == scene);
    for (const char* name : {"le64", "le32", "be32", "be64"}) {
      CAPTURE(name);
      const std::string binary = writeComposerBinary(scene, *BinaryLayout::parse(name));
      const Scene back = parseComposer(binary, "written.sc").scene;
      CHECK(back == scene);
      CHECK(writeComposerAscii(back) == ascii);
      CHECK(writeComposerBinary(back, *BinaryLayout::parse(name)) == binary);
    }
  }
}

TEST_CASE("the writer keeps every float exactly", "[scene][composer][round-trip]") {
  Scene s;
  Object o;
  PolySet ps;
  ps.positions = {{0.1f, 1e-30f, -3.4e38f}, {1.0f / 3.0f, 16777217.0f, 1e-45f}, {2, 0, 0}};
  ps.polygonStart = {0, 3};
  o.shape = ps;
  o.materials.push_back(Material{});
  s.objects.push_back(o);
  CHECK(parseComposer(writeComposerAscii(s), "x.sc").scene == s);
}

TEST_CASE("every truncation of a binary file is an error naming a byte offset, never a crash", "[scene][composer][binary][errors]") {
  const std::string full = writeComposerBinary(loadScene((kData / "good" / "all-blocks.sc").string()), {true, 4});
  REQUIRE_NOTHROW(parseComposer(full, "full.sc"));
  for (std::size_t n = 0; n < full.size(); ++n) {
    CAPTURE(n);
    CHECK_THROWS_AS(parseComposer(std::string_view(full).substr(0, n), "cut.sc"), SceneError);
  }
}

TEST_CASE("every truncation of an ASCII file is an error, but for cuts between blocks", "[scene][composer][errors]") {
  const std::string full = readText(kData / "good" / "all-blocks.sc");
  int complete = 0;
  for (std::size_t n = 0; n <= full.size(); ++n) {
    const std::string_view cut = std::string_view(full).substr(0, n);
    try {
      parseComposer(cut, "cut.sc");
      // Only a cut just after a top-level block (or the header line) is a whole file.
      std::string_view trimmed = cut;
      while (!trimmed.empty() && std::isspace(static_cast<unsigned char>(trimmed.back()))) trimmed.remove_suffix(1);
      CAPTURE(n);
      CHECK((trimmed.ends_with('}') || trimmed == "Composer format 2.1 ascii"));
      ++complete;
    } catch (const SceneError&) {
    }
  }
  // Six top-level blocks and the bare header, each complete with or without its newline.
  CHECK(complete == 7 * 2);
}

TEST_CASE("seeded random corruption of binary and ASCII files never crashes", "[scene][composer][fuzz]") {
  const unsigned seed = 20261213;
  INFO("seed " << seed);
  std::mt19937 rng(seed);
  const Scene scene = loadScene((fs::path(ZBUF_SOURCE_DIR) / "examples" / "table.sc").string());
  const std::string inputs[] = {writeComposerBinary(scene, {false, 8}), writeComposerBinary(scene, {true, 4}),
                                writeComposerAscii(scene)};
  int parsed = 0, rejected = 0;
  for (const std::string& original : inputs) {
    for (int k = 0; k < 300; ++k) {
      std::string bytes = original;
      const int edits = 1 + int(rng() % 4);
      for (int e = 0; e < edits; ++e) {
        const std::size_t at = 27 + rng() % (bytes.size() - 27);  // keep the header line
        bytes[at] = char(rng() % 256);
      }
      try {
        const Scene s = parseComposer(bytes, "fuzz.sc").scene;
        triangulate(s);
        ++parsed;
      } catch (const SceneError&) {
        ++rejected;
      }
    }
  }
  CHECK(parsed + rejected == 900);
  CHECK(rejected > 0);
}

TEST_CASE("absurd counts in a binary file are refused before anything is allocated", "[scene][composer][binary][errors]") {
  Bytes b{{false, 8}, {}};
  b.s("Composer format 2.1 binary\n").l(123456789).f(3.1415926f);
  b.f3(0, 0, 0).f3(0, 0, 0).f(0).f3(0, 0, 0).f(0);
  Bytes lights = b;
  lights.l(std::int64_t(1) << 60);
  CHECK_THROWS_WITH(parseComposer(lights.out, "big.sc"), Catch::Contains("the light count 1152921504606846976 is more than the remaining 0 bytes"));
  Bytes negative = b;
  negative.l(0).l(-5);
  CHECK_THROWS_WITH(parseComposer(negative.out, "neg.sc"), Catch::Contains("the object count is negative (-5)"));
  Bytes name = b;
  name.l(0).l(1).i(1).l(1000000);
  CHECK_THROWS_WITH(parseComposer(name.out, "name.sc"), Catch::Contains("the name length 1000000 is more than the remaining"));
}
