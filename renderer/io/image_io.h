// Stage: output. Images to and from files, any format OpenImageIO knows, chosen by the file's
// extension. Colour is RGB8, depth a single float channel "Z"; both top row first, as files
// store them. PNG colour and EXR depth are written, and plain PNG and EXR files read, through
// libpng and OpenEXR (libzbuf-pngexr.so), to the same bytes and samples as OpenImageIO;
// everything else goes through OpenImageIO (libzbuf-imageio.so). Each module is loaded at its
// first call (image_io_module.h); a module that cannot be loaded is an ImageError too.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace zbuf {

struct ImageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;  // channels per pixel, top row first, 8-bit values as 0..1
};

void writeRgb8(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb);
void writeDepth(const std::string& path, int width, int height, const std::vector<float>& depth);

// An animated image (GIF: any extension OpenImageIO writes as a movie): frames of RGB8 of
// one size, shown `fps` frames a second, looping for ever. Throws ImageError naming the file.
void writeAnimation(const std::string& path, int width, int height, const std::vector<std::vector<std::uint8_t>>& frames,
                    double fps);

// A line or a box outline (corners inclusive), in pixels, to draw over a picture.
struct Stroke {
  enum class Kind { Line, Box } kind = Kind::Line;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float rgb[3] = {1, 1, 1};
};

// A float RGB picture (0..1, top row first) with the strokes drawn over it in order
// (OpenImageIO's render_line and render_box), written as 8-bit RGB.
void writeDrawn(const std::string& path, int width, int height, const std::vector<float>& rgb,
                const std::vector<Stroke>& strokes);

// Throws ImageError naming the file.
Image readImage(const std::string& path);
// RGB8 of an 8-bit image file (the first three channels; grey is repeated).
std::vector<std::uint8_t> readRgb8(const std::string& path, int& width, int& height);
// The first channel as float, for a depth file (window z as writeDepth stores it).
std::vector<float> readDepth(const std::string& path, int& width, int& height);

}  // namespace zbuf
