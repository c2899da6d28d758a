// `zbuf animate` and the blur options of `zbuf render`, run as a user runs them.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include "renderer/io/image_io.h"
#include "tests/support/run_zbuf.h"

using zbuf::test::outDir;
using zbuf::test::runZbuf;
namespace fs = std::filesystem;

namespace {

const std::string kTable = std::string(ZBUF_SOURCE_DIR) + "/examples/table.sc";
const std::string kKeys = std::string(ZBUF_SOURCE_DIR) + "/examples/table-animation.json";

std::string bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string readText(const fs::path& file) { return bytes(file); }

fs::path freshDir(const std::string& name) {
  const fs::path dir = outDir() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST_CASE("zbuf animate writes every frame of the range, one line per frame when not on a terminal", "[cli][animate]") {
  const fs::path dir = freshDir("animate-all");
  const fs::path log = dir / "out.txt";
  const auto r = runZbuf("animate '" + kTable + "' '" + kKeys + "' --size 80x60 --frames 3..6 -o '" +
                             (dir / "f-%03d.png").string() + "'",
                         log.string());
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  for (int f = 3; f <= 6; ++f) CHECK(fs::exists(dir / ("f-00" + std::to_string(f) + ".png")));
  CHECK_FALSE(fs::exists(dir / "f-002.png"));
  CHECK_FALSE(fs::exists(dir / "f-007.png"));
  const std::string out = readText(log);
  CHECK(out.find("frame 3: " + (dir / "f-003.png").string() + " (1 pass, ") != std::string::npos);
  CHECK(out.find("4 frames (3..6) in ") != std::string::npos);
}

TEST_CASE("a frame renders to the same bytes in any shard, with any thread count, and as zbuf render draws it",
          "[cli][animate][shard]") {
  const fs::path whole = freshDir("animate-whole"), shards = freshDir("animate-shards");
  const std::string common = "animate '" + kTable + "' '" + kKeys + "' --size 96x72 --samples 4 --shutter 0.5 --frames 10..17";
  REQUIRE(runZbuf(common + " -o '" + (whole / "f-%04d.png").string() + "' -q").status == 0);
  for (const char* shard : {"1/3", "2/3", "3/3"})
    REQUIRE(runZbuf(common + " --shard " + shard + " --threads 2 -o '" + (shards / "f-%04d.png").string() + "' -q").status == 0);
  for (int f = 10; f <= 17; ++f) {
    CAPTURE(f);
    const std::string name = "f-00" + std::to_string(f) + ".png";
    REQUIRE(fs::exists(shards / name));
    CHECK(bytes(whole / name) == bytes(shards / name));
  }
  // Shards are contiguous and cover the range once: 10..11, 12..14, 15..17.
  const fs::path one = freshDir("animate-one-shard");
  REQUIRE(runZbuf(common + " --shard 2/3 -o '" + (one / "f-%04d.png").string() + "' -q").status == 0);
  CHECK(std::distance(fs::directory_iterator(one), fs::directory_iterator{}) == 3);
  CHECK(fs::exists(one / "f-0012.png"));
  CHECK(fs::exists(one / "f-0014.png"));
  // zbuf render --keys --frame draws the same picture.
  const fs::path still = one / "render-13.png";
  REQUIRE(runZbuf("render '" + kTable + "' --keys '" + kKeys + "' --frame 13 --size 96x72 --samples 4 --shutter 0.5 -q -o '" +
                  still.string() + "'")
              .status == 0);
  CHECK(bytes(still) == bytes(whole / "f-0013.png"));
}

TEST_CASE("zbuf animate --gif writes one animated GIF of every frame", "[cli][animate][gif]") {
  const fs::path dir = freshDir("animate-gif");
  const auto r = runZbuf("animate '" + kTable + "' '" + kKeys + "' --size 64x48 --frames 0..9 --fps 12 -q -o '" +
                         (dir / "f-%d.png").string() + "' --gif '" + (dir / "a.gif").string() + "'");
  REQUIRE(r.status == 0);
  // OpenImageIO reads the GIF back: ten subimages of the canvas size.
  const std::string info = dir / "info.txt";
  REQUIRE(std::system(("oiiotool --info '" + (dir / "a.gif").string() + "' > '" + info + "'").c_str()) == 0);
  std::string compact = readText(info);
  std::erase(compact, ' ');
  CHECK(compact.find("64x48,") != std::string::npos);
  CHECK(readText(info).find("(10 subimages)") != std::string::npos);
}

TEST_CASE("the frames of a sharded run make with --gif-from-frames the GIF one run makes, and a missing frame is named",
          "[cli][animate][gif][shard]") {
  const fs::path dir = freshDir("animate-gif-shards");
  const std::string common = "animate '" + kTable + "' '" + kKeys + "' --size 64x48 --frames 0..9 --fps 12 -q";
  REQUIRE(runZbuf(common + " -o '" + (dir / "one-%d.png").string() + "' --gif '" + (dir / "one.gif").string() + "'")
              .status == 0);
  for (const char* shard : {"1/3", "2/3", "3/3"})
    REQUIRE(runZbuf(common + " --shard " + shard + " -o '" + (dir / "part-%d.png").string() + "'").status == 0);
  const std::string assemble = common + " -o '" + (dir / "part-%d.png").string() + "' --gif-from-frames --gif '" +
                               (dir / "parts.gif").string() + "'";
  REQUIRE(runZbuf(assemble).status == 0);
  CHECK(bytes(dir / "parts.gif") == bytes(dir / "one.gif"));
  // A shard that did not finish left frames out: the GIF is refused, naming the first missing.
  fs::remove(dir / "part-7.png");
  const auto missing = runZbuf(assemble);
  CHECK(missing.status == 2);
  CHECK(missing.err == "zbuf: " + (dir / "part-7.png").string() +
                           ": not there: frame 7 of 0..9 was not drawn (a shard that did not finish?)\n");
}

TEST_CASE("zbuf animate refuses what it cannot do before rendering anything", "[cli][animate][errors]") {
  const std::string base = "animate '" + kTable + "' '" + kKeys + "' --size 32x24 -o '" + (outDir() / "x-%d.png").string() + "'";
  auto err = [&](const std::string& extra) {
    const auto r = runZbuf(base + " " + extra);
    CHECK(r.status == 2);
    return r.err;
  };
  CHECK(err("--frames 5") == "zbuf: --frames: expected A..B such as 1..48, found '5'\n");
  CHECK(err("--frames 9..2") == "zbuf: --frames: the first frame 9 comes after the last 2\n");
  CHECK(err("--shard 4/3") == "zbuf: --shard: expected 1 <= K <= N, found '4/3'\n");
  CHECK(err("--shard 1/2 --gif x.gif") ==
        "zbuf: --gif: a GIF needs every frame; make it from one unsharded run (or from the frames afterwards, with "
        "--gif-from-frames)\n");
  CHECK(err("--frame 3") == "zbuf: --frame: zbuf animate renders --frames A..B\n");
  const auto noNumber = runZbuf("animate '" + kTable + "' '" + kKeys + "' -o '" + (outDir() / "x.png").string() + "'");
  CHECK(noNumber.status == 2);
  CHECK(noNumber.err.find("expected one frame number conversion such as %04d") != std::string::npos);
}

TEST_CASE("a bad keyframe file stops zbuf animate and zbuf render with its place, exit 2", "[cli][animate][errors]") {
  const fs::path bad = outDir() / "bad-keys.json";
  std::ofstream(bad) << "{\"zbuf-keys\": 1,\n  \"objects\": [{\"object\": \"teapot\", \"spin\": [{\"frame\": 0, \"value\": 9}]}]}\n";
  const auto a = runZbuf("animate '" + kTable + "' '" + bad.string() + "' -o '" + (outDir() / "y-%d.png").string() + "'");
  CHECK(a.status == 2);
  CHECK(a.err == "zbuf: " + bad.string() +
                     ":2:26: object 'teapot' is not in the scene (its objects: floor, cube, tetrahedron, ell, egg)\n");
  const auto r = runZbuf("render '" + kTable + "' --keys '" + bad.string() + "'");
  CHECK(r.status == 2);
  CHECK(r.err == a.err);
  const auto missing = runZbuf("render '" + kTable + "' --keys /nonexistent.json");
  CHECK(missing.status == 2);
  CHECK(missing.err == "zbuf: /nonexistent.json: cannot be read\n");
}

TEST_CASE("zbuf render --json lists every pass's lens point, time and matrices", "[cli][blur][json]") {
  const fs::path json = outDir() / "blur.json";
  REQUIRE(runZbuf("render '" + kTable + "' --size 64x48 --samples 4 --dof 0.2,9 --motion 'egg:move=0,1,0' -q --json '" +
                  json.string() + "'")
              .status == 0);
  const std::string text = readText(json);
  CHECK(text.find("\"dof\"") != std::string::npos);
  CHECK(text.find("\"aperture\": 0.2") != std::string::npos);
  CHECK(text.find("\"shutter\": 1.0") != std::string::npos);
  CHECK(text.find("\"lens_offset\"") != std::string::npos);
  std::size_t passes = 0;
  for (std::size_t at = text.find("\"sample_offset\""); at != std::string::npos; at = text.find("\"sample_offset\"", at + 1))
    ++passes;
  CHECK(passes == 4);
}

TEST_CASE("zbuf render refuses --shutter and --frame with nothing that moves, and --motion with --keys", "[cli][blur][errors]") {
  auto err = [&](const std::string& extra) {
    const auto r = runZbuf("render '" + kTable + "' " + extra);
    CHECK(r.status == 2);
    return r.err;
  };
  CHECK(err("--shutter 0.5") == "zbuf: --shutter: needs something that moves (--motion or --keys)\n");
  CHECK(err("--motion egg:spin=3 --keys '" + kKeys + "'") == "zbuf: --motion and --keys: give one or the other\n");
  CHECK(err("--motion egg:spin=3 --shutter -1") ==
        "zbuf: --shutter: the shutter must be open 0 frames or more (it is -1)\n");
  CHECK(err("--dof 0.1,-2") == "zbuf: --dof: the focus distance must be positive (it is -2)\n");
}
