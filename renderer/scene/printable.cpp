// Stage: scene. See printable.h.
#include "renderer/scene/printable.h"

#include <algorithm>

namespace zbuf {

void appendHexEscape(std::string& out, unsigned char byte) {
  static const char* hex = "0123456789abcdef";
  out += "\\x";
  out.push_back(hex[byte >> 4]);
  out.push_back(hex[byte & 15]);
}

namespace {

// The length of the well-formed UTF-8 sequence at the start of `s` (RFC 3629: no overlong
// form, no surrogate, nothing past U+10FFFF), or 0.
std::size_t utf8Length(std::string_view s) {
  const auto b = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
  const unsigned char c = b(0);
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xbf;  // the second byte's range
  if (c >= 0xc2 && c <= 0xdf) n = 2;
  else if (c >= 0xe0 && c <= 0xef) n = 3, lo = c == 0xe0 ? 0xa0 : 0x80, hi = c == 0xed ? 0x9f : 0xbf;
  else if (c >= 0xf0 && c <= 0xf4) n = 4, lo = c == 0xf0 ? 0x90 : 0x80, hi = c == 0xf4 ? 0x8f : 0xbf;
  else return 0;
  if (s.size() < n || b(1) < lo || b(1) > hi) return 0;
  for (std::size_t i = 2; i < n; ++i)
    if (b(i) < 0x80 || b(i) > 0xbf) return 0;
  return n;
}

}  // namespace

std::string printable(std::string_view bytes) {
  std::string out;
  out.reserve(bytes.size());
  for (std::size_t i = 0; i < bytes.size();) {
    const unsigned char c = static_cast<unsigned char>(bytes[i]);
    if (c >= 0x80) {
      const std::size_t n = utf8Length(bytes.substr(i));
      // U+0080..U+009F are controls too (0x9b is CSI on an 8-bit terminal).
      const bool c1 = n == 2 && c == 0xc2 && static_cast<unsigned char>(bytes[i + 1]) < 0xa0;
      if (n == 0 || c1) {
        for (std::size_t k = 0; k < std::max<std::size_t>(n, 1); ++k) appendHexEscape(out, static_cast<unsigned char>(bytes[i + k]));
        i += std::max<std::size_t>(n, 1);
      } else {
        out.append(bytes.substr(i, n));
        i += n;
      }
      continue;
    }
    ++i;
    if (c >= 0x20 && c != 0x7f) out.push_back(char(c));
    else if (c == '\t') out += "\\t";
    else if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else appendHexEscape(out, c);
  }
  return out;
}

}  // namespace zbuf
