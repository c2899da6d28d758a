// Bounded work on any input (issue 15): files read only as far as their header and the size
// limit allow, pipes read once, every expansion checked against the triangle budget before
// it is allocated, ear clipping in O(n^2), names that survive an ASCII round trip, and
// control bytes from a file escaped in messages.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "renderer/scene/composer.h"
#include "renderer/scene/generators.h"
#include "renderer/scene/load_scene.h"
#include "renderer/scene/printable.h"
#include "renderer/scene/scene_file.h"
#include "renderer/scene/triangulate.h"

namespace fs = std::filesystem;
using namespace zbuf;

namespace {

fs::path scratch() {
  const fs::path dir = fs::temp_directory_path() / ("zbuf-limits-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

void writeFile(const fs::path& path, std::string_view bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

// A file of `size` bytes that starts with `head` and costs no disk (a hole after the head).
void writeSparse(const fs::path& path, std::string_view head, off_t size) {
  writeFile(path, head);
  REQUIRE(::truncate(path.c_str(), size) == 0);
}

const std::string kAsciiHeader = "Composer format 2.1 ascii\n";

}  // namespace

TEST_CASE("a 2 GB file is refused by its size before it is read", "[scene][limits][file]") {
  const fs::path sc = scratch() / "huge.sc";
  writeSparse(sc, kAsciiHeader, off_t(2) << 30);
  CHECK_THROWS_WITH(loadScene(sc.string()), Catch::Contains("huge.sc: the file is 2048 MiB, larger than a scene file may be") &&
                                                Catch::Contains("--max-file-mb"));
  // The same through readComposerFile, which `zbuf info` and the harness use.
  CHECK_THROWS_WITH(readComposerFile(sc.string()), Catch::Contains("larger than a scene file may be"));
  fs::remove(sc);
}

TEST_CASE("a 2 GB file without a Composer header is refused by its first bytes", "[scene][limits][file]") {
  const fs::path sc = scratch() / "zeros.sc";
  writeSparse(sc, "", off_t(2) << 30);
  CHECK_THROWS_WITH(loadScene(sc.string()), Catch::Contains("zeros.sc:1:1: expected the header") &&
                                                Catch::Contains("\\x00\\x00"));
  fs::remove(sc);
}

TEST_CASE("a scene that is a link to /dev/zero is refused by its header, not read until memory runs out",
          "[scene][limits][file]") {
  const fs::path dir = scratch();
  const fs::path sc = dir / "zero.sc", other = dir / "zero.obj";
  fs::remove(sc), fs::remove(other);
  fs::create_symlink("/dev/zero", sc);
  fs::create_symlink("/dev/zero", other);
  CHECK_THROWS_WITH(loadScene(sc.string()), Catch::Contains("zero.sc:1:1: expected the header"));
  LoadOptions withMeshes;
  withMeshes.foreignMeshes = [](const std::string&) -> Scene { FAIL("a device reached the mesh loader"); return {}; };
  CHECK_THROWS_WITH(loadScene(other.string(), withMeshes), Catch::Contains("regular files only"));
  fs::remove(sc), fs::remove(other);
}

TEST_CASE("a file exactly at the limit is read and one byte more is refused", "[scene][limits][file]") {
  const fs::path sc = scratch() / "limit.sc";
  std::string bytes = kAsciiHeader + "point_light { position 0 0 0 color 1 1 1 }\n";
  bytes.resize(std::size_t(1) << 20, ' ');
  writeFile(sc, bytes);
  LoadOptions options;
  options.maxFileBytes = std::uint64_t(1) << 20;
  CHECK(loadScene(sc.string(), options).lights.size() == 1);
  bytes.push_back(' ');
  writeFile(sc, bytes);
  CHECK_THROWS_WITH(loadScene(sc.string(), options), Catch::Contains("limit.sc: the file is 1 MiB, larger than"));
  fs::remove(sc);
}

TEST_CASE("a scene through a pipe is read once, and a pipe that never ends stops at the limit",
          "[scene][limits][file][pipe]") {
  std::signal(SIGPIPE, SIG_IGN);
  const fs::path fifo = scratch() / "scene.fifo";
  fs::remove(fifo);
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const std::string scene = writeComposerAscii(generateScene("grid:2x2"));
  std::thread writer([&] {
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    if (fd >= 0) {
      (void)!::write(fd, scene.data(), scene.size());
      ::close(fd);
    }
  });
  const Scene read = loadScene(fifo.string());
  writer.join();
  REQUIRE(read.objects.size() == 1);
  CHECK(std::get<PolySet>(read.objects[0].shape).positions.size() == 24);

  std::atomic<bool> stop = false;
  std::thread endless([&] {
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    if (fd < 0) return;
    std::string chunk = kAsciiHeader;
    chunk.resize(1 << 16, ' ');
    while (!stop && ::write(fd, chunk.data(), chunk.size()) > 0) chunk.assign(1 << 16, ' ');
    ::close(fd);
  });
  LoadOptions options;
  options.maxFileBytes = std::uint64_t(4) << 20;
  CHECK_THROWS_WITH(loadScene(fifo.string(), options), Catch::Contains("more than 4 MiB"));
  stop = true;
  endless.join();
  fs::remove(fifo);
}

TEST_CASE("every expansion is checked against the triangle budget before it is allocated", "[scene][limits][budget]") {
  // 100000 x 100000 would be 2e10 triangles: refused from the count, not by std::bad_alloc.
  Scene one;
  one.objects.push_back(Object{std::nullopt, {Material{}}, Sphere{}});
  CHECK(triangleCount(one, {100000, 100000}) == 2ull * 100000 * 99999);
  CHECK_THROWS_WITH(triangulate(one, {100000, 100000}),
                    Catch::Contains("makes 19999800000 triangles, more than the budget of 10000000") &&
                        Catch::Contains("--sphere-res"));
  // 13,000 spheres at 32x16 are 12.5 million triangles from a small file.
  Scene many;
  for (int i = 0; i < 13000; ++i) many.objects.push_back(Object{std::nullopt, {Material{}}, Sphere{}});
  CHECK_THROWS_WITH(triangulate(many), Catch::Contains("13000 spheres make 12480000 at 32x16"));
  TessellationOptions raised;
  raised.maxTriangles = 13'000'000;
  CHECK(triangleCount(many, raised) == 12'480'000);
  // Generators: the count they ask for, checked before the first triangle.
  CHECK_THROWS_WITH(generateScene("random:10000001"), Catch::Contains("--max-triangles"));
  CHECK_THROWS_WITH(generateScene("sphere:100000x100000"), Catch::Contains("more than the budget"));
  CHECK_THROWS_WITH(generateScene("grid:3000x3000", 1000), Catch::Contains("makes 18000000 triangles"));
  CHECK(triangulate(generateScene("random:20", 20)).input == 20);
}

namespace {

// The rule of docs/triangle-order.md as it reads: after every cut, scan again from the first
// remaining vertex; test every remaining vertex for emptiness. O(n^3); the reference that the
// O(n^2) ear clipper must agree with on simple polygons.
std::vector<std::uint32_t> restartingEarClip(const std::vector<glm::dvec2>& p) {
  auto cross = [](const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<std::uint32_t> remaining(p.size()), out;
  for (std::uint32_t i = 0; i < p.size(); ++i) remaining[i] = i;
  while (remaining.size() > 3) {
    const std::size_t m = remaining.size();
    bool cut = false;
    for (std::size_t i = 0; i < m && !cut; ++i) {
      const std::uint32_t a = remaining[(i + m - 1) % m], b = remaining[i], c = remaining[(i + 1) % m];
      if (cross(p[a], p[b], p[c]) <= 0) continue;
      bool empty = true;
      for (std::uint32_t r : remaining)
        if (r != a && r != b && r != c && cross(p[a], p[b], p[r]) >= 0 && cross(p[b], p[c], p[r]) >= 0 &&
            cross(p[c], p[a], p[r]) >= 0)
          empty = false;
      if (!empty) continue;
      out.insert(out.end(), {a, b, c});
      remaining.erase(remaining.begin() + std::ptrdiff_t(i));
      cut = true;
    }
    if (!cut) break;
  }
  for (std::size_t j = 1; j + 1 < remaining.size(); ++j) out.insert(out.end(), {remaining[0], remaining[j], remaining[j + 1]});
  return out;
}

}  // namespace

TEST_CASE("ear clipping cuts the same triangles as rescanning from the first vertex, on random simple polygons",
          "[scene][triangulate][ear-clipping]") {
  const unsigned seed = GENERATE(1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u);
  INFO("seed " << seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> radius(0.2, 1.0), jitter(0.0, 1.0);
  int compared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    // Star-shaped about the origin, so simple: angles in increasing order, random radii.
    const int n = 4 + int(rng() % 60);
    std::vector<glm::vec3> poly;
    std::vector<glm::dvec2> flat;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * std::numbers::pi * (i + 0.9 * jitter(rng)) / n, r = radius(rng);
      // Float first, as the scene holds it, so both clippers see the same points.
      poly.push_back(glm::vec3(float(r * std::cos(a)), float(r * std::sin(a)), 0.0f));
      flat.push_back({double(poly.back().x), double(poly.back().y)});
    }
    bool convex = true;
    for (int i = 0; i < n; ++i) {
      const glm::dvec2 &o = flat[i], &a = flat[(i + 1) % n], &b = flat[(i + 2) % n];
      convex = convex && (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x) >= 0;
    }
    if (convex) continue;  // a convex polygon is the fan, not ear-clipped
    INFO("trial " << trial << ", " << n << " vertices");
    CHECK(triangulatePolygon(poly) == restartingEarClip(flat));
    ++compared;
  }
  CHECK(compared > 150);
}

TEST_CASE("a crafted 20,000-vertex comb is ear-clipped into k - 2 triangles in O(n^2)", "[scene][triangulate][ear-clipping]") {
  // Teeth along x, every other vertex reflex: the restarting scan needs ~n^3 / 4 = 2e12
  // tests for this (hours); the heap of ears needs ~n^2.
  std::vector<glm::vec3> comb;
  const int teeth = 9999;
  for (int i = 0; i < teeth; ++i) {
    comb.push_back({float(2 * i), 0.0f, 0.0f});
    comb.push_back({float(2 * i + 1), 1.0f + float(i % 7), 0.0f});
  }
  comb.push_back({float(2 * teeth), -1.0f, 0.0f});
  comb.push_back({0.0f, -1.0f, 0.0f});
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<std::uint32_t> tris = triangulatePolygon(comb);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  WARN("20,000-vertex comb: " << seconds << " s");  // printed, never asserted (machines are noisy)
  CHECK(tris.size() == 3 * (comb.size() - 2));
}

TEST_CASE("an object name with any byte value reads back the same after an ASCII round trip",
          "[scene][composer][names]") {
  Scene scene;
  for (int b = 0; b < 256; ++b) {
    Object o = generateScene("grid:1x1").objects[0];
    o.name = std::string("n") + char(b) + "\\" + char(b) + "\"";
    scene.objects.push_back(o);
  }
  std::string all;
  for (int b = 0; b < 256; ++b) all.push_back(char(b));
  Object every = generateScene("grid:1x1").objects[0];
  every.name = all;
  scene.objects.push_back(every);
  const std::string text = writeComposerAscii(scene);
  const Scene back = parseComposer(text, "names.sc").scene;
  REQUIRE(back.objects.size() == scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    INFO("object " << i);
    CHECK(back.objects[i].name == scene.objects[i].name);
  }
  // Binary keeps names as bytes already.
  const Scene binary = parseComposer(writeComposerBinary(scene), "names.sc").scene;
  CHECK(binary.objects.back().name == all);
  // An older file's backslash that is no escape stays a backslash.
  const Scene old = parseComposer(kAsciiHeader + "poly_set { name \"C:\\temp\\a\" numMaterials 0 type POLYSET_FACE_SET "
                                                  "normType PER_FACE_NORMAL materialBinding PER_OBJECT_MATERIAL "
                                                  "hasTextureCoords FALSE rowSize 0 numPolys 0 }\n",
                                  "old.sc").scene;
  CHECK(old.objects.at(0).name == std::string("C:\\temp\\a"));
}

TEST_CASE("control bytes from a file are escaped in messages", "[scene][limits][messages]") {
  CHECK(printable("a\x1b[31mb\x07\t\n\x7f\xc3\xa9") == "a\\x1b[31mb\\x07\\t\\n\\x7f\xc3\xa9");
  // Bytes that are not UTF-8 (a lone continuation, a truncated sequence, an overlong '/', a
  // surrogate) and the C1 control CSI are escaped; well-formed UTF-8 stays.
  CHECK(printable("\x80|\xe2\x82|\xc0\xaf|\xed\xa0\x80|\xc2\x9b|\xe2\x82\xac\xf0\x9f\x98\x80") ==
        "\\x80|\\xe2\\x82|\\xc0\\xaf|\\xed\\xa0\\x80|\\xc2\\x9b|\xe2\x82\xac\xf0\x9f\x98\x80");
  const std::string bad = kAsciiHeader + "camera \x1b]0;pwned\x07 {\n";
  try {
    parseComposer(bad, "ctl.sc");
    FAIL("no error");
  } catch (const SceneError& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Catch::Contains("ctl.sc:2:8: expected '{', found '\\x1b]0;pwned\\x07'"));
    CHECK(what.find('\x1b') == std::string::npos);
    CHECK(what.find('\x07') == std::string::npos);
  }
  CHECK_THROWS_WITH(parseComposer("Composer format \x1b[2J\n", "h.sc"), Catch::Contains("found 'Composer format \\x1b[2J'"));
}

TEST_CASE("a value too large for 32-bit longs is refused by the writer, not truncated", "[scene][composer][writer]") {
  Scene scene = generateScene("grid:1x1");
  std::get<PolySet>(scene.objects[0].shape).rowSize = 3'000'000'000;
  CHECK_THROWS_WITH(writeComposerBinary(scene, {true, 4}),
                    Catch::Contains("rowSize 3000000000 does not fit in the 32-bit longs of be32"));
  const Scene back = parseComposer(writeComposerBinary(scene, {false, 8}), "wide.sc").scene;
  CHECK(std::get<PolySet>(back.objects[0].shape).rowSize == 3'000'000'000);
}
