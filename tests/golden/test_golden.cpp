// Golden-image regression tests (golden/manifest.json): the renderer against the stored
// images (our regressions), llvmpipe against them (a changed Mesa), and the update workflow
// (candidates, masks, approval) on a copy of the folder.
#include <catch2/catch.hpp>

#include <filesystem>

#include <unistd.h>

#include "harness/golden.h"
#include "harness/suite.h"
#include "renderer/io/image_io.h"
#include "renderer/render/software_renderer.h"
#ifdef ZBUF_HAVE_REFERENCE
#include "reference/osmesa_reference.h"
#endif

namespace fs = std::filesystem;
using namespace zbuf;

namespace {

const std::string kGolden = std::string(ZBUF_SOURCE_DIR) + "/golden";
const CaseContext kContext{ZBUF_SOURCE_DIR};

RenderResult ours(const ConformanceCase& c) { return renderSoftware(c.soup, triangleColors(c.soup, c.colorMode), c.job); }

void requireAllPass(const std::vector<GoldenCheck>& checks) {
  REQUIRE(checks.size() >= 7);
  for (const GoldenCheck& g : checks) {
    CAPTURE(g.name, g.comparison.verdict);
    CHECK(g.comparison.passed);
  }
}

}  // namespace

TEST_CASE("the renderer draws every golden image within its tolerances", "[golden]") {
  requireAllPass(checkGoldens(kGolden, kContext, ours));
}

TEST_CASE("every golden entry names a known case and its images are where the manifest says", "[golden]") {
  for (const GoldenEntry& e : readGoldenManifest(kGolden).entries) {
    CAPTURE(e.name);
    CHECK_NOTHROW(makeBundledCase(e.name, kContext));
    CHECK(fs::exists(fs::path(kGolden) / e.colorFile()));
    CHECK(fs::exists(fs::path(kGolden) / e.depthFile()));
    CHECK(e.madeByRenderer.find("Mesa") != std::string::npos);
  }
}

#ifdef ZBUF_HAVE_REFERENCE
namespace {
RenderResult llvmpipe(const ConformanceCase& c) {
  return renderReference(c.soup, triangleColors(c.soup, c.colorMode), c.job, ReferenceDriver::Llvmpipe);
}
}  // namespace

TEST_CASE("llvmpipe still draws every golden image (a changed Mesa shows here)", "[golden][llvmpipe]") {
  requireAllPass(checkGoldens(kGolden, kContext, llvmpipe));
}

TEST_CASE("a changed golden gets a candidate and a mask, and approval restores it", "[golden][llvmpipe]") {
  const fs::path copy = fs::temp_directory_path() / ("zbuf-golden-test-" + std::to_string(::getpid()));
  fs::remove_all(copy);
  fs::copy(kGolden, copy, fs::copy_options::recursive);
  const GoldenEntry entry = readGoldenManifest(copy.string()).entries.front();
  // Damage one golden: black out its top rows.
  const std::string png = (copy / entry.colorFile()).string();
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgb = readRgb8(png, w, h);
  std::fill(rgb.begin(), rgb.begin() + std::size_t(w) * 3 * (h / 2), 0);
  writeRgb8(png, w, h, rgb);
  CHECK_FALSE(checkGoldens(copy.string(), kContext, ours).front().comparison.passed);

  const std::string renderer = llvmpipe(makeBundledCase(entry.name, kContext)).renderer;
  const std::vector<std::string> written = writeGoldenCandidates(copy.string(), kContext, llvmpipe, renderer, "llvmpipe");
  REQUIRE(written.size() == 1);
  CHECK(fs::exists(copy / (entry.name + ".unapproved.png")));
  CHECK(fs::exists(copy / (entry.name + ".unapproved-mask.png")));
  CHECK(approveGoldenCandidates(copy.string()).size() == 1);
  CHECK_FALSE(fs::exists(copy / (entry.name + ".unapproved.png")));
  requireAllPass(checkGoldens(copy.string(), kContext, ours));
  fs::remove_all(copy);
}
#endif
