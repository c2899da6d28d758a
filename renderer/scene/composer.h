// Stage: scene. Composer scene (.sc) and camera (.cam) files, as the course's scene_io
// library (1995) wrote them, version 2.1 and older, ASCII and binary, to and from the scene
// model. Every malformed file is a SceneError naming the file and the place: "file:line:col:"
// for ASCII, "file: byte N:" for binary. Nothing is allocated from a count in the file
// before the bytes that the count promises are there. Format notes: docs/composer-format.md.
#pragma once

#include <optional>
#include <string>
#include <string_view>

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

// True when the bytes start with "Composer format".
bool isComposerData(std::string_view bytes);

// `name` is used in messages. legacyLayout applies to binary files older than 2.1.
ComposerFile parseComposer(std::string_view bytes, const std::string& name,
                           BinaryLayout legacyLayout = kLegacyLayout);
ComposerFile readComposerFile(const std::string& path, BinaryLayout legacyLayout = kLegacyLayout);

// Version 2.1. ASCII numbers are the shortest text that reads back as the same float.
std::string writeComposerAscii(const Scene& scene);
std::string writeComposerBinary(const Scene& scene, BinaryLayout layout = {false, 8});

}  // namespace zbuf
