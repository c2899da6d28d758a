// Stage: scene (used by every stage that reports). Bytes from a file in, text that is safe
// to print on a terminal out: a control character from a hostile file must not reach the
// user's terminal as itself (an escape sequence can rewrite the screen or the title).
#pragma once

#include <string>
#include <string_view>

namespace zbuf {

// Every byte below 0x20 and 0x7f as an escape (\t, \n, \r, or \xHH), and so every byte that
// is not part of well-formed UTF-8, and the C1 controls U+0080..U+009F; everything else, UTF-8
// included, as is. The result is valid UTF-8 with no control character: safe for a terminal,
// and for JSON and XML once their own characters are escaped.
std::string printable(std::string_view bytes);

// Appends `\xHH` (two lower-case hex digits) for the byte: the one escape of printable() and
// of the ASCII Composer writer's names.
void appendHexEscape(std::string& out, unsigned char byte);

}  // namespace zbuf
