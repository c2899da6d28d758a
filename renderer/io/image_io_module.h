// Stage: output. The entry table of libzbuf-imageio.so, the OpenImageIO side of image_io.h
// (image_io_oiio.cpp), as the forwarders in image_io.cpp call it. Every entry returns an
// empty string on success or the ImageError's message, so that no exception crosses the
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

inline constexpr const char* kImageIoModuleFile = "libzbuf-imageio.so";
inline constexpr const char* kImageIoModuleEntry = "zbuf_imageio_module_v1";  // const ImageIoModule* ()

}  // namespace zbuf

extern "C" const zbuf::ImageIoModule* zbuf_imageio_module_v1();
