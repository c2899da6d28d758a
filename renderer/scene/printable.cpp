// Stage: scene. See printable.h.
#include "renderer/scene/printable.h"

namespace zbuf {

void appendHexEscape(std::string& out, unsigned char byte) {
  static const char* hex = "0123456789abcdef";
  out += "\\x";
  out.push_back(hex[byte >> 4]);
  out.push_back(hex[byte & 15]);
}

std::string printable(std::string_view bytes) {
  std::string out;
  out.reserve(bytes.size());
  for (const char ch : bytes) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c != 0x7f) {
      out.push_back(ch);
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else {
      appendHexEscape(out, c);
    }
  }
  return out;
}

}  // namespace zbuf
