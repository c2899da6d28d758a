// Stage: output. See image_io.h: the forwarders the programs link. PNG colour and EXR depth,
// written and read, go to libzbuf-pngexr.so (libpng and OpenEXR, a few milliseconds to
// load); everything else, and every file that module declines, to libzbuf-imageio.so
// (OpenImageIO, hundreds of milliseconds to load). Each module is opened at its first call
// (image_io_module.h) and its messages turned back into ImageErrors.
#include "renderer/io/image_io.h"

#include <algorithm>
#include <cctype>
#include <mutex>
#include <optional>

#include "renderer/io/image_io_module.h"
#include "renderer/io/module_loader.h"
#include "renderer/io/output_time.h"

namespace zbuf {
namespace {

// A module's entry point where a sanitizer build links the modules in, else null: the
// module is opened and the entry found by its name.
#ifdef ZBUF_LINK_MODULES
#define ZBUF_LINKED_ENTRY(entry) (&entry)
#else
#define ZBUF_LINKED_ENTRY(entry) nullptr
#endif

// A module's table, opened at the first call; `path` names the file in the error.
template <typename Table>
const Table& openModule(const std::string& path, const char* file, const char* entry, const Table* (*linked)()) {
  static const Table* table = nullptr;
  static std::string error;
  static std::once_flag once;
  std::call_once(once, [&] {
    if (linked) {
      table = linked();
      return;
    }
    try {
      using Entry = const Table* (*)();
      table = reinterpret_cast<Entry>(moduleEntry(file, entry))();
    } catch (const ModuleError& e) {
      error = e.what();
    }
  });
  if (!table) throw ImageError(path + ": cannot read or write images: " + error);
  return *table;
}

const ImageIoModule& imageIo(const std::string& path) {
  return openModule<ImageIoModule>(path, kImageIoModuleFile, kImageIoModuleEntry,
                                   ZBUF_LINKED_ENTRY(zbuf_imageio_module_v1));
}

const PngExrModule& pngExr(const std::string& path) {
  return openModule<PngExrModule>(path, kPngExrModuleFile, kPngExrModuleEntry, ZBUF_LINKED_ENTRY(zbuf_pngexr_module_v1));
}

void check(const std::string& error) {
  if (!error.empty()) throw ImageError(error);
}

bool hasExtension(const std::string& path, const char* extension) {
  const std::size_t dot = path.find_last_of("./");
  if (dot == std::string::npos || path[dot] != '.') return false;
  std::string found = path.substr(dot + 1);
  std::transform(found.begin(), found.end(), found.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return found == extension;
}

// The file as libzbuf-pngexr.so reads it, or nothing when it leaves the file to OpenImageIO.
std::optional<StoredImage> readStored(const std::string& path, bool bytesOnly = false) {
  StoredImage image;
  std::string message;
  switch (pngExr(path).read(path, bytesOnly, image, message)) {
    case ReadOutcome::Read: return image;
    case ReadOutcome::Failed: throw ImageError(message);
    case ReadOutcome::Declined: break;
  }
  return std::nullopt;
}

// An 8-bit sample as OpenImageIO converts it to float.
float unitFloat(std::uint8_t v) { return float(v) * (1.0f / 255.0f); }

}  // namespace

void writeRgb8(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb) {
  if (hasExtension(path, "png")) return check(pngExr(path).writePng(path, width, height, rgb, outputDateTime()));
  check(imageIo(path).writeRgb8(path, width, height, rgb));
}

void writeDepth(const std::string& path, int width, int height, const std::vector<float>& depth) {
  if (hasExtension(path, "exr")) return check(pngExr(path).writeExrDepth(path, width, height, depth, outputDateTime()));
  check(imageIo(path).writeDepth(path, width, height, depth));
}

void writeAnimation(const std::string& path, int width, int height,
                    const std::vector<std::vector<std::uint8_t>>& frames, double fps) {
  check(imageIo(path).writeAnimation(path, width, height, frames, fps));
}

void writeDrawn(const std::string& path, int width, int height, const std::vector<float>& rgb,
                const std::vector<Stroke>& strokes) {
  check(imageIo(path).writeDrawn(path, width, height, rgb, strokes));
}

Image readImage(const std::string& path) {
  Image image;
  if (std::optional<StoredImage> stored = readStored(path)) {
    image.width = stored->width;
    image.height = stored->height;
    image.channels = stored->channels;
    if (stored->bytes.empty()) {
      image.pixels = std::move(stored->floats);
    } else {
      image.pixels.resize(stored->bytes.size());
      std::transform(stored->bytes.begin(), stored->bytes.end(), image.pixels.begin(), unitFloat);
    }
    return image;
  }
  check(imageIo(path).readImage(path, image));
  return image;
}

std::vector<std::uint8_t> readRgb8(const std::string& path, int& width, int& height) {
  std::vector<std::uint8_t> rgb;
  // An EXR's floats to bytes is OpenImageIO's conversion: that file goes to it.
  if (std::optional<StoredImage> stored = readStored(path, true)) {
    width = stored->width;
    height = stored->height;
    if (stored->channels == 3) return std::move(stored->bytes);
    rgb.resize(stored->bytes.size() * 3);
    for (std::size_t i = 0; i < stored->bytes.size(); ++i) std::fill_n(&rgb[3 * i], 3, stored->bytes[i]);
    return rgb;
  }
  check(imageIo(path).readRgb8(path, width, height, rgb));
  return rgb;
}

std::vector<float> readDepth(const std::string& path, int& width, int& height) {
  std::vector<float> depth;
  if (std::optional<StoredImage> stored = readStored(path)) {
    width = stored->width;
    height = stored->height;
    if (stored->bytes.empty() && stored->channels == 1) return std::move(stored->floats);
    depth.resize(std::size_t(width) * std::size_t(height));
    for (std::size_t i = 0; i < depth.size(); ++i) depth[i] = unitFloat(stored->bytes[i * std::size_t(stored->channels)]);
    return depth;
  }
  check(imageIo(path).readDepth(path, width, height, depth));
  return depth;
}

}  // namespace zbuf
