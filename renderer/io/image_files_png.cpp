// Stage: output. PNG files through libpng (image_files.h). libpng reports errors by longjmp:
// the C++ objects live outside the calls that can jump, or are made before the setjmp.
#include <png.h>
#include <zlib.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>

#include "renderer/io/image_files.h"

namespace zbuf::files {
namespace {

struct PngErrors {
  char message[256] = "";
};

[[noreturn]] void onError(png_structp png, png_const_charp message) {
  auto* errors = static_cast<PngErrors*>(png_get_error_ptr(png));
  std::snprintf(errors->message, sizeof errors->message, "%s", message ? message : "libpng error");
  png_longjmp(png, 1);
}

// Warnings (an sRGB profile libpng thinks wrong, say) are no one's business on stderr: the
// file reads as it reads in OpenImageIO, which silences them too.
void onWarning(png_structp, png_const_charp) {}

std::string systemError(const std::string& path, const char* what) {
  return path + ": " + what + " (" + std::strerror(errno) + ")";
}

// The phases that call libpng, each with its own landing for libpng's longjmp and no C++
// object of its own that the jump could skip.
bool readHeader(png_structp png, png_infop info) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  // As OpenImageIO reads: fewer than 8 bits, palettes and transparency expanded, no gamma.
  png_set_expand(png);
  png_read_update_info(png, info);
  return true;
}

bool readRows(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

}  // namespace

bool isPng(const unsigned char* head, std::size_t size) { return size >= 8 && png_sig_cmp(head, 0, 8) == 0; }

std::string writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb,
                     const std::string& dateTime) {
  if (width < 1 || height < 1) return path + ": cannot write a " + std::to_string(width) + " x " + std::to_string(height) + " PNG";
  if (rgb.size() != std::size_t(width) * std::size_t(height) * 3) return path + ": wrong pixel count";
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) rows[std::size_t(y)] = const_cast<png_bytep>(rgb.data() + std::size_t(y) * width * 3);
  png_time stamp{};
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
  const bool stamped = !dateTime.empty() && std::sscanf(dateTime.c_str(), "%d:%d:%d %d:%d:%d", &year, &month, &day,
                                                        &hour, &minute, &second) == 6;
  if (stamped)
    stamp = {png_uint_16(year), png_byte(month), png_byte(day), png_byte(hour), png_byte(minute), png_byte(second)};

  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return systemError(path, "cannot open for writing");
  PngErrors errors;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &errors, onError, onWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    std::fclose(file);
    return path + ": out of memory for libpng";
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    return path + ": " + errors.message;
  }
  png_init_io(png, file);
  // OpenImageIO's settings for zbuf's pictures: level 6, the default strategy, libpng's
  // filters; an oFFs chunk for the origin; tIME only with a time to stamp.
  png_set_compression_level(png, 6);
  png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
  png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_oFFs(png, info, 0, 0, PNG_OFFSET_PIXEL);
  if (stamped) png_set_tIME(png, info, &stamp);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(file) != 0) return systemError(path, "cannot finish writing");
  return {};
}

ReadOutcome readPng(const std::string& path, StoredImage& image, std::string& message) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) return ReadOutcome::Declined;
  PngErrors errors;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &errors, onError, onWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  const auto finish = [&](ReadOutcome outcome) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(file);
    if (outcome == ReadOutcome::Failed) message = path + ": " + errors.message;
    return outcome;
  };
  if (!info) {
    std::snprintf(errors.message, sizeof errors.message, "out of memory for libpng");
    return finish(ReadOutcome::Failed);
  }
  png_init_io(png, file);
  if (!readHeader(png, info)) return finish(ReadOutcome::Failed);
  const png_uint_32 width = png_get_image_width(png, info), height = png_get_image_height(png, info);
  const int channels = png_get_channels(png, info);
  // 16 bits (OpenImageIO scales them) or alpha (it associates it): OpenImageIO's to read.
  if (png_get_bit_depth(png, info) != 8 || (channels != 1 && channels != 3)) return finish(ReadOutcome::Declined);
  if (std::uint64_t(width) * height * std::uint64_t(channels) > kMaxSamples) {
    std::snprintf(errors.message, sizeof errors.message, "%u x %u pixels is more than zbuf reads", unsigned(width),
                  unsigned(height));
    return finish(ReadOutcome::Failed);
  }
  image.width = int(width);
  image.height = int(height);
  image.channels = channels;
  image.bytes.assign(std::size_t(width) * height * std::size_t(channels), 0);
  image.floats.clear();
  std::vector<png_bytep> rows(height);
  for (png_uint_32 y = 0; y < height; ++y) rows[y] = image.bytes.data() + std::size_t(y) * width * std::size_t(channels);
  return finish(readRows(png, rows.data()) ? ReadOutcome::Read : ReadOutcome::Failed);
}

}  // namespace zbuf::files
