// Stage: scene. Internals shared by the Composer reader and writer files; not an API.
#pragma once

#include <string>
#include <string_view>

#include "renderer/scene/composer.h"

namespace zbuf::composer_detail {

// v21: the file is version 2.1 or later, so it has numMaterials, materialBinding and
// hasTextureCoords. firstLine is the line number of the body's first line.
Scene parseAscii(std::string_view body, const std::string& name, int firstLine, bool v21);

// offset is the body's offset in the file, for messages.
Scene parseBinary(std::string_view body, const std::string& name, std::size_t offset, bool v21,
                  BinaryLayout& layout);

constexpr std::int64_t kByteOrderMarker = 123456789;
// The largest rowSize either reader takes, so that what one accepts the other reads back
// (scene_io never used rowSize beyond quad meshes' row length).
constexpr std::int64_t kMaxRowSize = std::int64_t(1) << 40;
constexpr float kFloatMarker = 3.1415926f;

}  // namespace zbuf::composer_detail
