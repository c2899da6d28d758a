// Stage: output. EXR files through OpenEXR (image_files.h): zbuf's depth as OpenImageIO wrote
// it (one FLOAT channel "Z", ZIP, the default header, a capDate), and one-channel files read.
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfVersion.h>

#include <exception>

#include "renderer/io/image_files.h"

namespace zbuf::files {

bool isExr(const unsigned char* head, std::size_t size) {
  return size >= 4 && head[0] == 0x76 && head[1] == 0x2f && head[2] == 0x31 && head[3] == 0x01;
}

std::string writeExrDepth(const std::string& path, int width, int height, const std::vector<float>& depth,
                          const std::string& dateTime) {
  if (width < 1 || height < 1) return path + ": cannot write a " + std::to_string(width) + " x " + std::to_string(height) + " EXR";
  if (depth.size() != std::size_t(width) * std::size_t(height)) return path + ": wrong pixel count";
  try {
    // Header(w, h): both windows the image, aspect 1, screen window (0, 0) 1, increasing y,
    // ZIP: what OpenImageIO writes for a plain spec.
    Imf::Header header(width, height);
    header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
    Imf::addCapDate(header, dateTime);
    Imf::OutputFile out(path.c_str(), header);
    Imf::FrameBuffer frame;
    frame.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(depth.data())), sizeof(float),
                                 sizeof(float) * std::size_t(width)));
    out.setFrameBuffer(frame);
    out.writePixels(height);
  } catch (const std::exception& e) {
    return path + ": " + e.what();
  }
  return {};
}

ReadOutcome readExr(const std::string& path, const unsigned char head[8], StoredImage& image, std::string& message) {
  // The version field, little-endian after the magic number.
  const int version = int(std::uint32_t(head[4]) | std::uint32_t(head[5]) << 8 | std::uint32_t(head[6]) << 16 |
                          std::uint32_t(head[7]) << 24);
  if (Imf::isNonImage(version) || Imf::isMultiPart(version)) return ReadOutcome::Declined;  // deep, multi-part
  try {
    Imf::InputFile in(path.c_str());
    const Imf::Header& header = in.header();
    const Imf::ChannelList& channels = header.channels();
    Imf::ChannelList::ConstIterator channel = channels.begin(), second = channel;
    // One channel of float or half (which converts exactly), not subsampled; anything else
    // OpenImageIO orders, converts or rejects in its own way.
    if (channel == channels.end() || ++second != channels.end()) return ReadOutcome::Declined;
    const Imf::Channel& c = channel.channel();
    if (c.type == Imf::UINT || c.xSampling != 1 || c.ySampling != 1) return ReadOutcome::Declined;
    const Imath::Box2i window = header.dataWindow();
    const long long width = 1LL + window.max.x - window.min.x, height = 1LL + window.max.y - window.min.y;
    if (width < 1 || height < 1) return ReadOutcome::Declined;
    if (std::uint64_t(width) * std::uint64_t(height) > kMaxSamples) {
      message = path + ": " + std::to_string(width) + " x " + std::to_string(height) + " pixels is more than zbuf reads";
      return ReadOutcome::Failed;
    }
    image.width = int(width);
    image.height = int(height);
    image.channels = 1;
    image.bytes.clear();
    image.floats.assign(std::size_t(width) * std::size_t(height), 0.0f);
    Imf::FrameBuffer frame;
    frame.insert(channel.name(), Imf::Slice::Make(Imf::FLOAT, image.floats.data(), window, sizeof(float),
                                                  sizeof(float) * std::size_t(width)));
    in.setFrameBuffer(frame);
    in.readPixels(window.min.y, window.max.y);
  } catch (const std::exception& e) {
    message = path + ": " + e.what();
    return ReadOutcome::Failed;
  }
  return ReadOutcome::Read;
}

}  // namespace zbuf::files
