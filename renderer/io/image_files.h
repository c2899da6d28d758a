// Stage: output. Inside libzbuf-pngexr.so (image_io_module.h): PNG through libpng
// (image_files_png.cpp) and EXR through OpenEXR (image_files_exr.cpp), writing what
// OpenImageIO wrote for zbuf (the same chunks, attributes and compression) and reading the
// files whose samples OpenImageIO hands over unconverted. Why not OpenImageIO itself: loading
// it maps hundreds of shared objects, which cost every command that touches an image far
// more than its drawing (scripts/startup-time).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "renderer/io/image_io_module.h"

namespace zbuf::files {

// The most samples a file may hold for zbuf to read it (a bad header must not exhaust memory).
inline constexpr std::uint64_t kMaxSamples = std::uint64_t(1) << 30;

std::string writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb,
                     const std::string& dateTime);
std::string writeExrDepth(const std::string& path, int width, int height, const std::vector<float>& depth,
                          const std::string& dateTime);

bool isPng(const unsigned char* head, std::size_t size);
bool isExr(const unsigned char* head, std::size_t size);
ReadOutcome readPng(const std::string& path, StoredImage& image, std::string& message);
// head: the file's first 8 bytes (isExr's), whose version field says deep or multi-part.
ReadOutcome readExr(const std::string& path, const unsigned char head[8], StoredImage& image, std::string& message);

}  // namespace zbuf::files
