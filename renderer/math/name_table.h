// Stage: none (below every stage). One table of names per enum: parse, to-string, the
// "expected ..." list of an error message and a command line's help and checks all read it,
// so that a new value is named in one place and no list can drift from what is accepted.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace zbuf {

template <class Enum>
struct NamedValue {
  std::string_view name;
  Enum value;
};

template <class Enum, std::size_t N>
struct NameTable {
  std::array<NamedValue<Enum>, N> entries;

  constexpr std::optional<Enum> parse(std::string_view name) const {
    for (const NamedValue<Enum>& e : entries)
      if (e.name == name) return e.value;
    return std::nullopt;
  }
  // The first name of `value` (a table may give one value two names; the first is the one written).
  constexpr std::string_view name(Enum value) const {
    for (const NamedValue<Enum>& e : entries)
      if (e.value == value) return e.name;
    return entries[0].name;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const NamedValue<Enum>& e : entries) out.emplace_back(e.name);
    return out;
  }
  // "a, b or c": the list an error message or a help text gives.
  std::string list(std::string_view lastJoin = " or ") const {
    std::string out;
    for (std::size_t i = 0; i < N; ++i) {
      if (i) out += i + 1 == N ? lastJoin : std::string_view(", ");
      out += entries[i].name;
    }
    return out;
  }
  // "--colors: expected random, id, material or shaded, found 'x'".
  std::string expected(std::string_view what, std::string_view found) const {
    return std::string(what) + ": expected " + list() + ", found '" + std::string(found) + "'";
  }
};

}  // namespace zbuf
