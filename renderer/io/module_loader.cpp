// Stage: io. See module_loader.h.
#include "renderer/io/module_loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <system_error>
#include <vector>

namespace zbuf {
namespace {

std::vector<std::filesystem::path> searchPath() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("ZBUF_MODULE_DIR"); env && *env) return {env};
  std::vector<fs::path> dirs;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / ZBUF_MODULE_INSTALL_SUBDIR);
  dirs.push_back(ZBUF_MODULE_BUILD_DIR);
  return dirs;
}

}  // namespace

std::string moduleDirectory(const std::string& fileName) {
  for (const std::filesystem::path& dir : searchPath()) {
    std::error_code ec;
    if (std::filesystem::exists(dir / fileName, ec)) return dir.lexically_normal().string();
  }
  return {};
}

void* moduleEntry(const std::string& fileName, const char* entryPoint) {
  static std::mutex mutex;
  static std::map<std::string, void*> opened;
  std::lock_guard lock(mutex);
  void*& handle = opened[fileName];
  std::string tried;
  if (!handle) {
    for (const std::filesystem::path& dir : searchPath()) {
      const std::filesystem::path file = dir / fileName;
      std::error_code ec;
      if (!std::filesystem::exists(file, ec)) {
        tried += (tried.empty() ? "" : ", ") + file.string() + " (absent)";
        continue;
      }
      handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (handle) break;
      const char* why = ::dlerror();
      throw ModuleError(file.string() + ": cannot be loaded: " + (why ? why : "unknown reason"));
    }
    if (!handle) throw ModuleError(fileName + " was not found: looked for " + tried + "; set ZBUF_MODULE_DIR or reinstall zbuf");
  }
  void* entry = ::dlsym(handle, entryPoint);
  if (!entry) throw ModuleError(fileName + ": has no " + entryPoint + " (a module from another zbuf version?)");
  return entry;
}

}  // namespace zbuf
