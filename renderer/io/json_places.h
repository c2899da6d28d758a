// Stage: io. A JSON document's text in; the line and column where each of its values starts
// out, addressed by JSON pointer ("/objects/2/translate/0/frame"), so that a reader can say
// "keys.json:14:21: frame must be a number" for the value it rejects. nlohmann's parser
// keeps no positions; this scans text the parser has already accepted.
#pragma once

#include <cstddef>
#include <map>
#include <string>

namespace zbuf {

// "FILE:LINE:COL" of a byte offset in a file's text (columns count bytes, from 1).
std::string textPlace(const std::string& file, const std::string& text, std::size_t offset);

class JsonPlaces {
 public:
  // `text` must be valid JSON (parse it first); the file name prefixes every place.
  JsonPlaces(std::string file, std::string text);

  // "FILE:LINE:COL" of the value at `pointer`, or of its nearest enclosing value that was
  // found; "FILE" alone when none was.
  std::string at(const std::string& pointer) const;
  // The same, but of the key when `pointer` names an object's member: where a reader points
  // at a field that should not be there, or whose value is of the wrong kind.
  std::string keyAt(const std::string& pointer) const;
  const std::string& file() const { return file_; }

 private:
  std::size_t scanValue(std::size_t i, const std::string& pointer);
  std::size_t skipSpace(std::size_t i) const;
  std::size_t skipString(std::size_t i) const;  // i at the opening quote; returns past the closing one

  std::string placeOf(std::size_t offset) const { return textPlace(file_, text_, offset); }

  std::string file_, text_;
  std::map<std::string, std::size_t> offsets_, keyOffsets_;
};

// A JSON pointer's reference token: "~" as "~0", "/" as "~1".
std::string jsonPointerToken(const std::string& key);

}  // namespace zbuf
