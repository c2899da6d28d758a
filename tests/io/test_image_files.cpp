// PNG and EXR through libpng and OpenEXR (renderer/io/image_files_*.cpp) against OpenImageIO,
// which zbuf used for them before and still uses for everything else: the files zbuf writes
// are the bytes OpenImageIO writes, and every file zbuf reads itself reads to the samples
// OpenImageIO reads (the rest it hands to OpenImageIO). Inputs of every PNG colour type, bit
// depth and interlace, and EXRs of half, float, offset windows and tiles, are made here with
// libpng and OpenEXR directly.
#include <catch2/catch.hpp>

#include <png.h>
#include <zlib.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfTiledOutputFile.h>
#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include "renderer/io/image_io.h"

namespace {

std::filesystem::path outDir() {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("zbuf-image-files-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

std::string file(const std::string& name) { return (outDir() / name).string(); }

std::vector<char> bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// What OpenImageIO's own writer makes of the picture zbuf writes, with the time stamp zbuf's
// old OpenImageIO path gave it (image_io_oiio.cpp).
void writeWithOiio(const std::string& path, const OIIO::ImageSpec& given, const void* pixels, const char* dateTime) {
  OIIO::ImageSpec spec = given;
  spec.attribute("DateTime", dateTime);
  auto out = OIIO::ImageOutput::create(path);
  REQUIRE(out);
  REQUIRE(out->open(path, spec));
  REQUIRE(out->write_image(spec.format, pixels));
  REQUIRE(out->close());
}

struct OiioRead {
  int width = 0, height = 0, channels = 0;
  std::vector<float> floats;
  std::vector<std::uint8_t> bytes;
};

OiioRead readWithOiio(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  REQUIRE(in);
  OiioRead r;
  r.width = in->spec().width;
  r.height = in->spec().height;
  r.channels = in->spec().nchannels;
  r.floats.resize(std::size_t(r.width) * r.height * r.channels);
  REQUIRE(in->read_image(0, 0, 0, r.channels, OIIO::TypeDesc::FLOAT, r.floats.data()));
  r.bytes.resize(r.floats.size());
  REQUIRE(in->read_image(0, 0, 0, r.channels, OIIO::TypeDesc::UINT8, r.bytes.data()));
  return r;
}

// Bit for bit: a float that differs in its last bit is a different depth.
bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// zbuf's three readers of a file against OpenImageIO's reading of it.
void checkReadsAsOiio(const std::string& path) {
  const OiioRead want = readWithOiio(path);
  const zbuf::Image image = zbuf::readImage(path);
  CHECK(image.width == want.width);
  CHECK(image.height == want.height);
  CHECK(image.channels == want.channels);
  CHECK(sameBits(image.pixels, want.floats));
  int w = 0, h = 0;
  const std::vector<float> depth = zbuf::readDepth(path, w, h);
  std::vector<float> firstChannel;
  for (std::size_t i = 0; i < want.floats.size(); i += std::size_t(want.channels)) firstChannel.push_back(want.floats[i]);
  CHECK(w == want.width);
  CHECK(h == want.height);
  CHECK(sameBits(depth, firstChannel));
  const std::vector<std::uint8_t> rgb = zbuf::readRgb8(path, w, h);
  std::vector<std::uint8_t> wantRgb;
  for (std::size_t i = 0; i < want.bytes.size(); i += std::size_t(want.channels))
    for (int c = 0; c < 3; ++c) wantRgb.push_back(want.bytes[i + std::size_t(std::min(c, want.channels - 1))]);
  CHECK(rgb == wantRgb);
}

struct PngShape {
  int colorType, bitDepth;
  bool interlaced = false, transparency = false, linearGamma = false;
};

// libpng's calls, apart from the C++ objects its longjmp could skip.
bool writeRows(png_structp png, png_infop info, std::FILE* f, int width, int height, const PngShape& shape,
               const std::vector<png_color>& palette, png_bytepp rows) {
  static png_byte alphas[4] = {0, 64, 128, 200};
  static png_color_16 transparentGrey{0, 0, 0, 0, 1};
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, f);
  png_set_IHDR(png, info, width, height, shape.bitDepth, shape.colorType,
               shape.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (shape.colorType == PNG_COLOR_TYPE_PALETTE) png_set_PLTE(png, info, palette.data(), int(palette.size()));
  if (shape.transparency)
    png_set_tRNS(png, info, alphas, shape.colorType == PNG_COLOR_TYPE_PALETTE ? 4 : 0, &transparentGrey);
  if (shape.linearGamma) png_set_gAMA(png, info, 1.0);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

// A PNG of the given shape through libpng, with seeded random samples.
void writePngShape(const std::string& path, int width, int height, const PngShape& shape, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  REQUIRE(f);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  REQUIRE(info);
  int channels = 1;
  if (shape.colorType == PNG_COLOR_TYPE_RGB) channels = 3;
  if (shape.colorType == PNG_COLOR_TYPE_RGB_ALPHA) channels = 4;
  if (shape.colorType == PNG_COLOR_TYPE_GRAY_ALPHA) channels = 2;
  const std::size_t rowBytes = (std::size_t(width) * channels * shape.bitDepth + 7) / 8;
  std::vector<png_byte> pixels(rowBytes * height);
  for (png_byte& b : pixels) b = png_byte(random());
  std::vector<png_bytep> rows(height);
  for (int y = 0; y < height; ++y) rows[y] = pixels.data() + rowBytes * y;
  std::vector<png_color> palette(std::size_t(1) << std::min(shape.bitDepth, 8));
  for (png_color& c : palette) c = {png_byte(random()), png_byte(random()), png_byte(random())};
  const bool written = writeRows(png, info, f, width, height, shape, palette, rows.data());
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
  REQUIRE(written);
}

}  // namespace

TEST_CASE("zbuf's PNG and EXR files are the bytes OpenImageIO writes for the same picture, stamped or not",
          "[io][image-files][determinism]") {
  const std::uint32_t seed = 20261224;
  CAPTURE(seed);
  std::mt19937 random(seed);
  for (const auto& [width, height] : {std::pair{1, 1}, std::pair{400, 300}, std::pair{17, 1031}}) {
    CAPTURE(width, height);
    std::vector<std::uint8_t> rgb(std::size_t(width) * height * 3);
    for (std::uint8_t& v : rgb) v = std::uint8_t(random() % 7 ? random() % 4 : random());  // runs, as pictures have
    std::vector<float> depth(std::size_t(width) * height);
    for (float& z : depth) z = std::uniform_real_distribution<float>(0, 1)(random);
    OIIO::ImageSpec colourSpec(width, height, 3, OIIO::TypeDesc::UINT8);
    OIIO::ImageSpec depthSpec(width, height, 1, OIIO::TypeDesc::FLOAT);
    depthSpec.channelnames = {"Z"};
    depthSpec.z_channel = 0;
    for (const char* epoch : {"", "1700000000"}) {
      CAPTURE(epoch);
      ::setenv("SOURCE_DATE_EPOCH", epoch, 1);
      const char* stamp = *epoch ? "2023:11:14 22:13:20" : "";
      zbuf::writeRgb8(file("zbuf.png"), width, height, rgb);
      writeWithOiio(file("oiio.png"), colourSpec, rgb.data(), stamp);
      CHECK(bytesOf(file("zbuf.png")) == bytesOf(file("oiio.png")));
      zbuf::writeDepth(file("zbuf.exr"), width, height, depth);
      writeWithOiio(file("oiio.exr"), depthSpec, depth.data(), stamp);
      CHECK(bytesOf(file("zbuf.exr")) == bytesOf(file("oiio.exr")));
    }
    ::unsetenv("SOURCE_DATE_EPOCH");
  }
}

TEST_CASE("a PNG of any colour type, bit depth and interlace reads as OpenImageIO reads it", "[io][image-files]") {
  const std::uint32_t seed = 7;
  CAPTURE(seed);
  const std::vector<PngShape> shapes = {
      {PNG_COLOR_TYPE_GRAY, 1},    {PNG_COLOR_TYPE_GRAY, 2},
      {PNG_COLOR_TYPE_GRAY, 4},    {PNG_COLOR_TYPE_GRAY, 8},
      {PNG_COLOR_TYPE_GRAY, 16},   {PNG_COLOR_TYPE_RGB, 8},
      {PNG_COLOR_TYPE_RGB, 16},    {PNG_COLOR_TYPE_PALETTE, 4},
      {PNG_COLOR_TYPE_PALETTE, 8}, {PNG_COLOR_TYPE_GRAY_ALPHA, 8},
      {PNG_COLOR_TYPE_RGB_ALPHA, 8}, {PNG_COLOR_TYPE_RGB_ALPHA, 16},
      {PNG_COLOR_TYPE_RGB, 8, true},  // Adam7
      {PNG_COLOR_TYPE_PALETTE, 8, false, true},  // tRNS: alpha, OpenImageIO's to read
      {PNG_COLOR_TYPE_GRAY, 8, false, true},
      {PNG_COLOR_TYPE_RGB, 8, false, false, true},  // gAMA 1.0: samples as stored
  };
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const PngShape& s = shapes[i];
    CAPTURE(s.colorType, s.bitDepth, s.interlaced, s.transparency, s.linearGamma);
    const std::string path = file("shape-" + std::to_string(i) + ".png");
    writePngShape(path, 37, 23, s, seed + std::uint32_t(i));
    checkReadsAsOiio(path);
  }
}

TEST_CASE("an EXR of half or float samples, an offset window or tiles reads as OpenImageIO reads it",
          "[io][image-files]") {
  const int width = 29, height = 19;
  std::mt19937 random(11);
  std::vector<float> samples(std::size_t(width) * height * 3);
  for (float& v : samples) v = std::uniform_real_distribution<float>(-2, 2)(random);
  struct Case {
    const char* name;
    Imf::PixelType type;
    int originX, originY;
    bool tiled;
    int channels;
  };
  for (const Case& c : {Case{"float", Imf::FLOAT, 0, 0, false, 1}, Case{"half", Imf::HALF, 0, 0, false, 1},
                        Case{"offset", Imf::FLOAT, -5, 7, false, 1}, Case{"tiled", Imf::HALF, 0, 0, true, 1},
                        Case{"rgb", Imf::FLOAT, 0, 0, false, 3}, Case{"uint", Imf::UINT, 0, 0, false, 1}}) {
    CAPTURE(c.name);
    const std::string path = file(std::string("case-") + c.name + ".exr");
    const Imath::Box2i window({c.originX, c.originY}, {c.originX + width - 1, c.originY + height - 1});
    Imf::Header header(window, window);
    const char* names[3] = {"B", "G", "R"};
    const char* only = "Y";
    std::vector<std::uint32_t> uints(samples.size());
    for (std::size_t i = 0; i < uints.size(); ++i) uints[i] = std::uint32_t(std::abs(samples[i]) * 1000);
    std::vector<half> halves(samples.begin(), samples.end());
    Imf::FrameBuffer frame;
    for (int k = 0; k < c.channels; ++k) {
      const char* name = c.channels == 1 ? only : names[k];
      header.channels().insert(name, Imf::Channel(c.type));
      char* base = c.type == Imf::HALF ? reinterpret_cast<char*>(halves.data() + k)
                   : c.type == Imf::UINT ? reinterpret_cast<char*>(uints.data() + k)
                                         : reinterpret_cast<char*>(samples.data() + k);
      const std::size_t size = c.type == Imf::HALF ? sizeof(half) : 4;
      frame.insert(name, Imf::Slice::Make(c.type, base, window, size * c.channels, size * c.channels * width));
    }
    if (c.tiled) {
      header.setTileDescription(Imf::TileDescription(8, 8));
      Imf::TiledOutputFile out(path.c_str(), header);
      out.setFrameBuffer(frame);
      out.writeTiles(0, out.numXTiles() - 1, 0, out.numYTiles() - 1);
    } else {
      Imf::OutputFile out(path.c_str(), header);
      out.setFrameBuffer(frame);
      out.writePixels(height);
    }
    checkReadsAsOiio(path);
  }
}

TEST_CASE("a PNG or EXR that is cut short, corrupt, absurdly large or not there is an error naming the file",
          "[io][image-files][errors]") {
  std::vector<std::uint8_t> rgb(40 * 30 * 3, 90);
  zbuf::writeRgb8(file("whole.png"), 40, 30, rgb);
  zbuf::writeDepth(file("whole.exr"), 40, 30, std::vector<float>(40 * 30, 0.5f));
  const auto cut = [](const std::string& from, const std::string& to, std::size_t keep) {
    std::vector<char> bytes = bytesOf(from);
    REQUIRE(bytes.size() > keep);
    std::ofstream(to, std::ios::binary).write(bytes.data(), std::streamsize(keep));
  };
  cut(file("whole.png"), file("short.png"), bytesOf(file("whole.png")).size() - 20);
  cut(file("whole.exr"), file("short.exr"), bytesOf(file("whole.exr")).size() - 20);
  {
    // A valid-looking header that claims 1,000,000 x 1,000,000 pixels (libpng's own limit).
    std::vector<std::uint8_t> ihdr = {'I', 'H', 'D', 'R', 0, 0x0f, 0x42, 0x40, 0, 0x0f, 0x42, 0x40, 8, 2, 0, 0, 0};
    const uLong crc = crc32(0, ihdr.data(), uInt(ihdr.size()));
    std::ofstream huge(file("huge.png"), std::ios::binary);
    const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    const unsigned char length[4] = {0, 0, 0, 13};
    const unsigned char crcBytes[4] = {std::uint8_t(crc >> 24), std::uint8_t(crc >> 16), std::uint8_t(crc >> 8),
                                       std::uint8_t(crc)};
    huge.write(reinterpret_cast<const char*>(signature), 8);
    huge.write(reinterpret_cast<const char*>(length), 4);
    huge.write(reinterpret_cast<const char*>(ihdr.data()), std::streamsize(ihdr.size()));
    huge.write(reinterpret_cast<const char*>(crcBytes), 4);
  }
  for (const char* name : {"short.png", "short.exr", "huge.png", "absent.png", "absent.exr"}) {
    CAPTURE(name);
    const std::string path = file(name);
    int w = 0, h = 0;
    try {
      zbuf::readRgb8(path, w, h);
      FAIL("read without an error");
    } catch (const zbuf::ImageError& e) {
      CHECK(std::string(e.what()).find(path) != std::string::npos);
    }
    CHECK_THROWS_AS(zbuf::readDepth(path, w, h), zbuf::ImageError);
  }
  // A folder that is not there: nothing written, and the message names the file.
  for (const char* name : {"no-such-folder/a.png", "no-such-folder/a.exr"}) {
    const std::string path = file(name);
    try {
      if (std::string(name).ends_with(".png")) zbuf::writeRgb8(path, 40, 30, rgb);
      else zbuf::writeDepth(path, 40, 30, std::vector<float>(40 * 30));
      FAIL("wrote without an error");
    } catch (const zbuf::ImageError& e) {
      CHECK(std::string(e.what()).find(path) != std::string::npos);
    }
  }
  CHECK_THROWS_AS(zbuf::writeRgb8(file("wrong.png"), 40, 30, std::vector<std::uint8_t>(7)), zbuf::ImageError);
}
