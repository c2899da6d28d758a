// Stage: output. libzbuf-imageio.so: image_io.h's work through OpenImageIO, behind the table
// of image_io_module.h (the programs load it at their first image; see module_loader.h).
#include <algorithm>
#include <cmath>
#include <memory>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include "renderer/io/image_io_module.h"
#include "renderer/io/output_time.h"

// A namespace of its own: the forwarders of image_io.h have these names in zbuf.
namespace zbuf::oiio {
namespace {

// Outputs carry no time unless SOURCE_DATE_EPOCH gives one (output_time.h).
void stampTime(OIIO::ImageSpec& spec) { spec.attribute("DateTime", outputDateTime()); }

void write(const std::string& path, OIIO::ImageSpec spec, const void* data) {
  stampTime(spec);
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
  if (!out) throw ImageError(path + ": cannot write this kind of image (" + OIIO::geterror() + ")");
  if (!out->open(path, spec)) throw ImageError(path + ": " + out->geterror());
  if (!out->write_image(spec.format, data)) throw ImageError(path + ": " + out->geterror());
  if (!out->close()) throw ImageError(path + ": " + out->geterror());
}

void writeRgb8(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb) {
  write(path, OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::UINT8), rgb.data());
}

void writeDepth(const std::string& path, int width, int height, const std::vector<float>& depth) {
  OIIO::ImageSpec spec(width, height, 1, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"Z"};
  spec.z_channel = 0;
  write(path, spec, depth.data());
}

void writeAnimation(const std::string& path, int width, int height,
                    const std::vector<std::vector<std::uint8_t>>& frames, double fps) {
  if (frames.empty()) throw ImageError(path + ": no frames to write");
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
  if (!out) throw ImageError(path + ": cannot write this kind of image (" + OIIO::geterror() + ")");
  if (!out->supports("multiimage")) throw ImageError(path + ": this format holds one picture, not an animation (use .gif)");
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  stampTime(spec);
  // GIF keeps frame delays in hundredths of a second: the rate as a fraction over 100.
  const int rate[2] = {int(std::lround(fps * 100)), 100};
  spec.attribute("FramesPerSecond", OIIO::TypeRational, rate);
  spec.attribute("oiio:Movie", 1);
  spec.attribute("gif:LoopCount", 0);
  const std::vector<OIIO::ImageSpec> specs(frames.size(), spec);
  if (!out->open(path, int(specs.size()), specs.data())) throw ImageError(path + ": " + out->geterror());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (i > 0 && !out->open(path, spec, OIIO::ImageOutput::AppendSubimage)) throw ImageError(path + ": " + out->geterror());
    if (!out->write_image(OIIO::TypeDesc::UINT8, frames[i].data())) throw ImageError(path + ": " + out->geterror());
  }
  if (!out->close()) throw ImageError(path + ": " + out->geterror());
}

Image readImage(const std::string& path) {
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
  if (!in) throw ImageError(path + ": cannot read (" + OIIO::geterror() + ")");
  const OIIO::ImageSpec& spec = in->spec();
  Image img;
  img.width = spec.width;
  img.height = spec.height;
  img.channels = spec.nchannels;
  img.pixels.resize(std::size_t(img.width) * img.height * img.channels);
  if (!in->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::FLOAT, img.pixels.data()))
    throw ImageError(path + ": " + in->geterror());
  return img;
}

std::vector<float> readDepth(const std::string& path, int& width, int& height) {
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
  if (!in) throw ImageError(path + ": cannot read (" + OIIO::geterror() + ")");
  width = in->spec().width;
  height = in->spec().height;
  std::vector<float> depth(std::size_t(width) * height);
  if (!in->read_image(0, 0, 0, 1, OIIO::TypeDesc::FLOAT, depth.data())) throw ImageError(path + ": " + in->geterror());
  return depth;
}

std::vector<std::uint8_t> readRgb8(const std::string& path, int& width, int& height) {
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
  if (!in) throw ImageError(path + ": cannot read (" + OIIO::geterror() + ")");
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width;
  height = spec.height;
  const int nc = spec.nchannels;
  std::vector<std::uint8_t> all(std::size_t(width) * height * nc);
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::UINT8, all.data()))
    throw ImageError(path + ": " + in->geterror());
  std::vector<std::uint8_t> rgb(std::size_t(width) * height * 3);
  for (std::size_t i = 0; i < std::size_t(width) * height; ++i)
    for (int c = 0; c < 3; ++c) rgb[3 * i + c] = all[i * nc + std::min(c, nc - 1)];
  return rgb;
}

void writeDrawn(const std::string& path, int width, int height, const std::vector<float>& rgb,
                const std::vector<Stroke>& strokes) {
  OIIO::ImageBuf out(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::UINT8));
  if (rgb.size() != std::size_t(width) * std::size_t(height) * 3) throw ImageError(path + ": wrong pixel count");
  out.set_pixels(out.roi(), OIIO::TypeDesc::FLOAT, rgb.data());
  for (const Stroke& s : strokes) {
    if (s.kind == Stroke::Kind::Box)
      OIIO::ImageBufAlgo::render_box(out, s.x0, s.y0, s.x1, s.y1, s.rgb);
    else
      OIIO::ImageBufAlgo::render_line(out, s.x0, s.y0, s.x1, s.y1, s.rgb);
  }
  if (!out.write(path)) throw ImageError(path + ": cannot write (" + out.geterror() + ")");
}

// Runs `work`, turning what it throws into the message the forwarder rethrows.
template <typename Work>
std::string guarded(Work&& work) {
  try {
    work();
    return {};
  } catch (const std::exception& e) {
    return e.what()[0] ? e.what() : "unknown error";
  } catch (...) {
    return "unknown error";
  }
}

// Qualified calls: an argument of a zbuf type would find the forwarders by ADL.
const ImageIoModule kModule = {
    [](const std::string& path, int w, int h, const std::vector<std::uint8_t>& rgb) {
      return guarded([&] { oiio::writeRgb8(path, w, h, rgb); });
    },
    [](const std::string& path, int w, int h, const std::vector<float>& depth) {
      return guarded([&] { oiio::writeDepth(path, w, h, depth); });
    },
    [](const std::string& path, int w, int h, const std::vector<std::vector<std::uint8_t>>& frames, double fps) {
      return guarded([&] { oiio::writeAnimation(path, w, h, frames, fps); });
    },
    [](const std::string& path, int w, int h, const std::vector<float>& rgb, const std::vector<Stroke>& strokes) {
      return guarded([&] { oiio::writeDrawn(path, w, h, rgb, strokes); });
    },
    [](const std::string& path, Image& image) { return guarded([&] { image = oiio::readImage(path); }); },
    [](const std::string& path, int& w, int& h, std::vector<std::uint8_t>& rgb) {
      return guarded([&] { rgb = oiio::readRgb8(path, w, h); });
    },
    [](const std::string& path, int& w, int& h, std::vector<float>& depth) {
      return guarded([&] { depth = oiio::readDepth(path, w, h); });
    },
};

}  // namespace
}  // namespace zbuf::oiio

extern "C" __attribute__((visibility("default"))) const zbuf::ImageIoModule* zbuf_imageio_module_v1() {
  return &zbuf::oiio::kModule;
}
