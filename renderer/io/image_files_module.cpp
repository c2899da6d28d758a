// Stage: output. libzbuf-pngexr.so's entry table (image_io_module.h), over image_files.h.
#include <cstdio>
#include <exception>

#include "renderer/io/image_files.h"

namespace zbuf::files {
namespace {

ReadOutcome read(const std::string& path, bool bytesOnly, StoredImage& image, std::string& message) {
  unsigned char head[8] = {};
  std::size_t got = 0;
  if (std::FILE* file = std::fopen(path.c_str(), "rb")) {
    got = std::fread(head, 1, sizeof head, file);
    std::fclose(file);
  }
  try {
    if (isPng(head, got)) return readPng(path, image, message);
    if (isExr(head, got)) return bytesOnly ? ReadOutcome::Declined : readExr(path, head, image, message);
  } catch (const std::exception& e) {  // std::bad_alloc, mostly
    message = path + ": " + e.what();
    return ReadOutcome::Failed;
  }
  return ReadOutcome::Declined;
}

// What the writers throw (std::bad_alloc, mostly) turned into the message.
template <typename Write>
std::string guarded(const std::string& path, Write&& write) {
  try {
    return write();
  } catch (const std::exception& e) {
    return path + ": " + e.what();
  }
}

const PngExrModule kModule = {
    [](const std::string& path, int w, int h, const std::vector<std::uint8_t>& rgb, const std::string& dateTime) {
      return guarded(path, [&] { return writePng(path, w, h, rgb, dateTime); });
    },
    [](const std::string& path, int w, int h, const std::vector<float>& depth, const std::string& dateTime) {
      return guarded(path, [&] { return writeExrDepth(path, w, h, depth, dateTime); });
    },
    read,
};

}  // namespace
}  // namespace zbuf::files

extern "C" __attribute__((visibility("default"))) const zbuf::PngExrModule* zbuf_pngexr_module_v1() {
  return &zbuf::files::kModule;
}
