// Stage: output. The time an image file is stamped with: none unless SOURCE_DATE_EPOCH
// (reproducible-builds.org) gives one, so that two renders of one scene write the same bytes
// (OpenImageIO's EXR writer would stamp the wall-clock time into a spec without DateTime).
// Shared by both image modules (image_io_oiio.cpp, image_files_module.cpp).
#pragma once

#include <cstdlib>
#include <ctime>
#include <string>

namespace zbuf {

// "YYYY:MM:DD HH:MM:SS" in UTC (the DateTime form of TIFF and OpenImageIO), or "".
inline std::string outputDateTime() {
  const char* epoch = std::getenv("SOURCE_DATE_EPOCH");
  char text[32] = "";
  if (epoch && *epoch) {
    char* end = nullptr;
    const long long seconds = std::strtoll(epoch, &end, 10);
    const std::time_t t = static_cast<std::time_t>(seconds);
    std::tm utc{};
    if (*end == '\0' && seconds >= 0 && ::gmtime_r(&t, &utc)) std::strftime(text, sizeof text, "%Y:%m:%d %H:%M:%S", &utc);
  }
  return text;
}

}  // namespace zbuf
