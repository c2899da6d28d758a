// The import sandbox (scene/assimp_sandbox.h): Assimp runs in zbuf-import, a process of its
// own started fresh, never in a fork of the calling process; a file that makes it loop is
// stopped by its processor-time limit; without the helper a forked child still imports.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <optional>
#include <thread>
#include <vector>

#include "renderer/scene/assimp_sandbox.h"
#include "renderer/scene/gltf_hierarchy.h"
#include "renderer/scene/load_scene.h"
#include "renderer/scene/scene_graph.h"

namespace fs = std::filesystem;
using namespace zbuf;

namespace {

const std::string kSource = ZBUF_SOURCE_DIR;

// The programs this process has started that are still running, by their executables' names.
std::vector<std::string> childExecutables() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/proc", ec)) {
    std::ifstream stat(entry.path() / "stat");
    std::string pid, comm, state;
    long ppid = 0;
    if (!(stat >> pid >> comm >> state >> ppid) || ppid != long(::getpid())) continue;
    names.push_back(fs::read_symlink(entry.path() / "exe", ec).filename().string());
  }
  return names;
}

// Sets an environment variable for one scope.
struct ScopedEnv {
  std::string name;
  std::optional<std::string> old;
  ScopedEnv(std::string n, const char* value) : name(std::move(n)) {
    if (const char* o = std::getenv(name.c_str())) old = o;
    ::setenv(name.c_str(), value, 1);
  }
  ~ScopedEnv() { old ? ::setenv(name.c_str(), old->c_str(), 1) : ::unsetenv(name.c_str()); }
};

}  // namespace

TEST_CASE("the build tree's programs find the import helper beside the modules", "[scene][assimp][sandbox]") {
  const std::string helper = importHelperPath();
  REQUIRE(!helper.empty());
  CHECK(fs::path(helper).filename() == "zbuf-import");
  const SceneGraph graph = parseSceneGraph(importInSandbox(kSource + "/examples/arm.gltf"), "arm.gltf");
  CHECK(graph.nodes.size() == 8);
  CHECK(graph.nodes.front().name == "arm");
}

TEST_CASE("a file that makes Assimp loop is stopped by the helper's processor-time limit", "[scene][assimp][sandbox]") {
  // A PLY found by fuzz_assimp that keeps Assimp 5.2 busy until it is stopped (the fuzz input's
  // first byte picks the extension; the file is the rest).
  std::ifstream input(kSource + "/tests/fuzz/crashes/assimp/ply-import-loops.ply", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(input)), std::istreambuf_iterator<char>());
  REQUIRE(bytes.size() > 1);
  const std::string path = (fs::temp_directory_path() / ("zbuf-loops-" + std::to_string(::getpid()) + ".ply")).string();
  std::ofstream(path, std::ios::binary) << bytes.substr(1);
  std::atomic<bool> done = false;
  std::string message;
  std::thread importer([&] {
    try {
      importInSandbox(path);
    } catch (const SceneError& e) {
      message = e.what();
    }
    done = true;
  });
  // While it runs, the importing process is the helper: a fresh program, not a fork of this
  // one (which would carry this test's executable name).
  // Between posix_spawn's clone and its exec the child still shows this executable, so a child
  // seen as this test is looked at again until it has exec'ed or the import ends; a bare fork
  // would stay this test's executable throughout.
  const std::string self = fs::read_symlink("/proc/self/exe").filename().string();
  std::vector<std::string> children;
  for (int i = 0; i < 100 && !done; ++i) {
    children = childExecutables();
    if (!children.empty() && children != std::vector<std::string>{self}) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  importer.join();
  fs::remove(path);
  CAPTURE(children);
  REQUIRE(children.size() == 1);
  CHECK(children[0] == "zbuf-import");
  CHECK(message == path + ": the importer used more than " + std::to_string(importCpuSeconds(bytes.size() - 1)) +
                       " s of processor time (does the file make Assimp loop?)");
}

TEST_CASE("without its helper a program still imports, in a forked child", "[scene][assimp][sandbox]") {
  const ScopedEnv noModules("ZBUF_MODULE_DIR", "/nonexistent");
  CHECK(importHelperPath().empty());
  const SceneGraph graph = parseSceneGraph(importInSandbox(kSource + "/examples/arm.gltf"), "arm.gltf");
  CHECK(graph.nodes.size() == 8);
  // The forked child's caps hold too.
  const std::string bad = kSource + "/tests/fuzz/crashes/assimp/assimp-segfault-1.x";
  try {
    importInSandbox(bad);
    SUCCEED("Assimp read it after all");
  } catch (const SceneError& e) {
    CHECK(std::string(e.what()).starts_with(bad + ": "));
  }
}

TEST_CASE("the helper run by hand says what it is and exits 2", "[scene][assimp][sandbox]") {
  const std::string helper = importHelperPath();
  REQUIRE(!helper.empty());
  for (const std::string args : {"", " 100 10", " lots 10 x.obj", " 100 0 x.obj"}) {
    CAPTURE(args);
    const int status = std::system((helper + args + " 2>/dev/null").c_str());
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 2);
  }
  // A file it cannot read comes back as an error report, not a crash.
  std::FILE* out = ::popen((helper + " 600000000 10 /nonexistent.obj").c_str(), "r");
  REQUIRE(out);
  char buf[256] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, out);
  const int status = ::pclose(out);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  REQUIRE(n > 1);
  CHECK(buf[0] == 'E');
  CHECK(std::string(buf + 1).starts_with("/nonexistent.obj"));
}
