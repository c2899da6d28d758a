// Stage: io. See atomic_file.h.
#include "renderer/io/atomic_file.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace zbuf {

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  // A hidden name in the target's folder: rename is atomic only within one file system.
  const fs::path staged = target.parent_path() / (".zbuf-save-" + target.filename().string());
  std::error_code ec;
  {
    std::ofstream out(staged, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    out.close();
    if (!out) {
      fs::remove(staged, ec);
      throw std::runtime_error(path + ": cannot write");
    }
  }
  fs::rename(staged, target, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(staged, ec);
    throw std::runtime_error(path + ": cannot write (" + why + ")");
  }
}

}  // namespace zbuf
