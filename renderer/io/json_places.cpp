// Stage: io. See json_places.h.
#include "renderer/io/json_places.h"

#include <algorithm>

#include <nlohmann/json.hpp>

namespace zbuf {

std::string jsonPointerToken(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

std::string textPlace(const std::string& file, const std::string& text, std::size_t offset) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < std::min(offset, text.size()); ++i) {
    if (text[i] == '\n') ++line, col = 1;
    else ++col;
  }
  return file + ":" + std::to_string(line) + ":" + std::to_string(col);
}

JsonPlaces::JsonPlaces(std::string file, std::string text) : file_(std::move(file)), text_(std::move(text)) {
  // A byte-order mark is skipped by the parser, so it is skipped here too.
  std::size_t start = text_.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  scanValue(start, "");
}

std::size_t JsonPlaces::skipSpace(std::size_t i) const {
  while (i < text_.size() && (text_[i] == ' ' || text_[i] == '\t' || text_[i] == '\n' || text_[i] == '\r')) ++i;
  return i;
}

std::size_t JsonPlaces::skipString(std::size_t i) const {
  for (++i; i < text_.size() && text_[i] != '"'; ++i)
    if (text_[i] == '\\') ++i;
  return i + 1;
}

std::size_t JsonPlaces::scanValue(std::size_t i, const std::string& pointer) {
  i = skipSpace(i);
  if (i >= text_.size()) return i;
  offsets_.emplace(pointer, i);
  const char c = text_[i];
  if (c == '{' || c == '[') {
    const char close = c == '{' ? '}' : ']';
    std::size_t index = 0;
    i = skipSpace(i + 1);
    while (i < text_.size() && text_[i] != close) {
      std::string member;
      if (c == '{') {
        const std::size_t end = skipString(i);
        // The key as the parser reads it (escapes resolved), so pointers match its keys.
        member = pointer + "/" + jsonPointerToken(nlohmann::json::parse(text_.substr(i, end - i)).get<std::string>());
        keyOffsets_.emplace(member, i);
        i = skipSpace(end) + 1;  // past the colon
      } else {
        member = pointer + "/" + std::to_string(index++);
      }
      i = skipSpace(scanValue(i, member));
      if (i < text_.size() && text_[i] == ',') i = skipSpace(i + 1);
    }
    return i + 1;
  }
  if (c == '"') return skipString(i);
  while (i < text_.size() && std::string_view(",]} \t\r\n").find(text_[i]) == std::string_view::npos) ++i;
  return i;
}

std::string JsonPlaces::at(const std::string& pointer) const {
  std::string p = pointer;
  for (;;) {
    const auto it = offsets_.find(p);
    if (it != offsets_.end()) return placeOf(it->second);
    if (p.empty()) return file_;
    p.erase(p.rfind('/'));
  }
}

std::string JsonPlaces::keyAt(const std::string& pointer) const {
  const auto it = keyOffsets_.find(pointer);
  return it != keyOffsets_.end() ? placeOf(it->second) : at(pointer);
}

}  // namespace zbuf
