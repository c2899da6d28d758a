// Stage: scene. Composer scene (.sc) and camera (.cam) files, as the course's scene_io
// library (1995) wrote them, version 2.1 and older, ASCII and binary, to and from the scene
// model. Every malformed file is a SceneError naming the file and the place: "file:line:col:"
// for ASCII, "file: byte N:" for binary. Nothing is allocated from a count in the file
// before the bytes that the count promises are there. Format notes: docs/composer-format.md.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "renderer/scene/limits.h"
#include "renderer/scene/scene_file.h"
#include "renderer/scene/scene.h"

namespace zbuf {

// How a binary file's writer stored its longs: byte order and size.
struct BinaryLayout {
  bool bigEndian = false;
  int longSize = 8;

  bool operator==(const BinaryLayout&) const = default;
  static std::optional<BinaryLayout> parse(std::string_view name);  // be32, le32, be64, le64
  std::string name() const;
};

// The course machines (32-bit big-endian SGIs): how a 2.0 binary file without the
// byte-order marker is read unless the caller says otherwise.
constexpr BinaryLayout kLegacyLayout{true, 4};

enum class ComposerEncoding { Ascii, Binary };

struct ComposerFile {
  Scene scene;
  int versionMajor = 2, versionMinor = 1;
  ComposerEncoding encoding = ComposerEncoding::Ascii;
  BinaryLayout layout;  // binary only: what was detected (or assumed)
};

// The header line: "Composer format MAJOR.MINOR ascii|binary". Throws SceneError
// ("name:1:1: expected the header ...") for anything else or a version newer than 2.1.
struct ComposerHeader {
  int versionMajor = 2, versionMinor = 1;
  ComposerEncoding encoding = ComposerEncoding::Ascii;
  std::size_t bodyStart = 0;  // the offset of the line after the header
};
ComposerHeader parseComposerHeader(std::string_view bytes, const std::string& name);

// True when the bytes start with "Composer format".
bool isComposerData(std::string_view bytes);

// `name` is used in messages. legacyLayout applies to binary files older than 2.1.
ComposerFile parseComposer(std::string_view bytes, const std::string& name,
                           BinaryLayout legacyLayout = kLegacyLayout);
// An opened file (scene_file.h): the header checked from its head before the rest is read.
ComposerFile readComposerFile(SceneFile& file, BinaryLayout legacyLayout = kLegacyLayout);
// Opens `path` and reads at most maxBytes of it, as above.
ComposerFile readComposerFile(const std::string& path, BinaryLayout legacyLayout = kLegacyLayout,
                              std::uint64_t maxBytes = kDefaultMaxFileBytes);

// Version 2.1. ASCII numbers are the shortest text that reads back as the same float.
std::string writeComposerAscii(const Scene& scene);
// Throws SceneError when a value does not fit the layout's longs (a 32-bit layout).
std::string writeComposerBinary(const Scene& scene, BinaryLayout layout = {false, 8});

}  // namespace zbuf
