// Stage: io. See data_dir.h.
#include "renderer/io/data_dir.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace zbuf {

std::string dataDirectory() {
  namespace fs = std::filesystem;
  auto holdsData = [](const fs::path& dir) {
    std::error_code ec;
    return fs::is_regular_file(dir / "examples" / "table.sc", ec);
  };
  if (const char* env = std::getenv("ZBUF_DATA_DIR"); env && *env) {
    if (!holdsData(env)) throw std::runtime_error(std::string("ZBUF_DATA_DIR=") + env + ": holds no examples/table.sc");
    return env;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path installed = ec ? fs::path() : exe.parent_path().parent_path() / "share" / "zbuf";
  if (!ec && holdsData(installed)) return installed.string();
  if (holdsData(ZBUF_SOURCE_DIR)) return ZBUF_SOURCE_DIR;
  throw std::runtime_error("zbuf's data (examples/, golden/) is in none of $ZBUF_DATA_DIR, " + installed.string() +
                           ", " + std::string(ZBUF_SOURCE_DIR) + ": reinstall zbuf or set ZBUF_DATA_DIR");
}

}  // namespace zbuf
