// Stage: output. The entry tables of image_io.h's two modules, as the forwarders in
// image_io.cpp call them: libzbuf-pngexr.so (PNG through libpng, EXR through OpenEXR: the
// files zbuf writes and the plain ones it reads, image_files_*.cpp) and libzbuf-imageio.so
// (OpenImageIO, for every other format and file: image_io_oiio.cpp). Every entry returns an
// empty string on success or the ImageError's message, so that no exception crosses a
// module's edge.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "renderer/io/image_io.h"

namespace zbuf {

struct ImageIoModule {
  std::string (*writeRgb8)(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb);
  std::string (*writeDepth)(const std::string& path, int width, int height, const std::vector<float>& depth);
  std::string (*writeAnimation)(const std::string& path, int width, int height,
                                const std::vector<std::vector<std::uint8_t>>& frames, double fps);
  std::string (*writeDrawn)(const std::string& path, int width, int height, const std::vector<float>& rgb,
                            const std::vector<Stroke>& strokes);
  std::string (*readImage)(const std::string& path, Image& image);
  std::string (*readRgb8)(const std::string& path, int& width, int& height, std::vector<std::uint8_t>& rgb);
  std::string (*readDepth)(const std::string& path, int& width, int& height, std::vector<float>& depth);
};

// A file's samples as stored: 8-bit PNG samples in `bytes`, EXR samples as float in `floats`;
// channels per pixel, top row first.
struct StoredImage {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> bytes;
  std::vector<float> floats;
};

enum class ReadOutcome {
  Read,
  Failed,    // the message says why
  Declined,  // not a PNG or EXR file zbuf reads itself: OpenImageIO's to read
};

struct PngExrModule {
  // dateTime: "YYYY:MM:DD HH:MM:SS" or "" (output_time.h), stored as OpenImageIO stores it.
  std::string (*writePng)(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb,
                          const std::string& dateTime);
  std::string (*writeExrDepth)(const std::string& path, int width, int height, const std::vector<float>& depth,
                               const std::string& dateTime);
  // Declined for a file it cannot open, one that is neither PNG nor EXR by its first bytes,
  // and one holding what OpenImageIO converts (a PNG of 16 bits or with alpha, an EXR of
  // several channels, integer samples, subsampled, deep or multi-part), so that every file
  // reads as OpenImageIO reads it. bytesOnly: every EXR declined too, unread (a caller that
  // wants bytes leaves the conversion of floats to OpenImageIO).
  ReadOutcome (*read)(const std::string& path, bool bytesOnly, StoredImage& image, std::string& message);
};

inline constexpr const char* kPngExrModuleFile = "libzbuf-pngexr.so";
inline constexpr const char* kPngExrModuleEntry = "zbuf_pngexr_module_v1";  // const PngExrModule* ()

inline constexpr const char* kImageIoModuleFile = "libzbuf-imageio.so";
inline constexpr const char* kImageIoModuleEntry = "zbuf_imageio_module_v1";  // const ImageIoModule* ()

}  // namespace zbuf

extern "C" const zbuf::ImageIoModule* zbuf_imageio_module_v1();
extern "C" const zbuf::PngExrModule* zbuf_pngexr_module_v1();
