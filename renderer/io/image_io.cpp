// Stage: output. See image_io.h: the forwarders the programs link, which open the OpenImageIO
// module (image_io_module.h) at the first call and turn its messages back into ImageErrors.
#include "renderer/io/image_io.h"

#include <mutex>

#include "renderer/io/image_io_module.h"
#include "renderer/io/module_loader.h"

namespace zbuf {
namespace {

// The module's table, opened at the first call; `path` names the file in the error.
const ImageIoModule& module(const std::string& path) {
  static const ImageIoModule* table = nullptr;
  static std::string error;
  static std::once_flag once;
  std::call_once(once, [] {
#ifdef ZBUF_LINK_MODULES
    table = zbuf_imageio_module_v1();  // linked in (a sanitizer build)
#else
    try {
      using Entry = const ImageIoModule* (*)();
      table = reinterpret_cast<Entry>(moduleEntry(kImageIoModuleFile, kImageIoModuleEntry))();
    } catch (const ModuleError& e) {
      error = e.what();
    }
#endif
  });
  if (!table) throw ImageError(path + ": cannot read or write images: " + error);
  return *table;
}

void check(const std::string& error) {
  if (!error.empty()) throw ImageError(error);
}

}  // namespace

void writeRgb8(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb) {
  check(module(path).writeRgb8(path, width, height, rgb));
}

void writeDepth(const std::string& path, int width, int height, const std::vector<float>& depth) {
  check(module(path).writeDepth(path, width, height, depth));
}

void writeAnimation(const std::string& path, int width, int height,
                    const std::vector<std::vector<std::uint8_t>>& frames, double fps) {
  check(module(path).writeAnimation(path, width, height, frames, fps));
}

void writeDrawn(const std::string& path, int width, int height, const std::vector<float>& rgb,
                const std::vector<Stroke>& strokes) {
  check(module(path).writeDrawn(path, width, height, rgb, strokes));
}

Image readImage(const std::string& path) {
  Image image;
  check(module(path).readImage(path, image));
  return image;
}

std::vector<std::uint8_t> readRgb8(const std::string& path, int& width, int& height) {
  std::vector<std::uint8_t> rgb;
  check(module(path).readRgb8(path, width, height, rgb));
  return rgb;
}

std::vector<float> readDepth(const std::string& path, int& width, int& height) {
  std::vector<float> depth;
  check(module(path).readDepth(path, width, height, depth));
  return depth;
}

}  // namespace zbuf
