// Unit tests of the triangle colours (contract section 5).
#include <catch2/catch.hpp>

#include <vector>

#include "renderer/scene/triangle_colors.h"

using namespace zbuf;

TEST_CASE("mix24 is a bijection on 24 bits, so every triangle's colour is unique and never black", "[scene][colors]") {
  std::vector<bool> seen(1u << 24, false);
  for (std::uint32_t i = 0; i < (1u << 24); ++i) {
    const std::uint32_t c = mix24(i);
    REQUIRE(c < (1u << 24));
    REQUIRE_FALSE(seen[c]);
    seen[c] = true;
  }
  CHECK(mix24(0) == 0);  // so index + 1 >= 1 never maps to black
}

TEST_CASE("mix24 follows the contract's four steps", "[scene][colors]") {
  std::uint32_t x = 1;
  x = (x * 0x9E3779u) & 0xFFFFFF;
  x ^= x >> 12;
  x = (x * 0x5BD1E9u) & 0xFFFFFF;
  x ^= x >> 11;
  CHECK(mix24(1) == x);
  CHECK(triangleColor(ColorMode::Random, 0, 0) == x);
}

TEST_CASE("a pixel's colour names its triangle in random and id modes", "[scene][colors]") {
  for (std::uint32_t i : {0u, 1u, 2u, 99u, 123456u, 16777214u}) {
    CAPTURE(i);
    CHECK(triangleOfColor(ColorMode::Random, triangleColor(ColorMode::Random, i, 0)) == i);
    CHECK(triangleOfColor(ColorMode::Id, triangleColor(ColorMode::Id, i, 0)) == i);
  }
  CHECK(triangleColor(ColorMode::Id, 0, 0) == 1);
  CHECK(triangleColor(ColorMode::Id, 0x1234, 0) == 0x1235);
  CHECK_FALSE(triangleOfColor(ColorMode::Random, 0).has_value());
}

TEST_CASE("material colours stay within 8 of the diffuse colour, clamped", "[scene][colors]") {
  for (std::uint32_t i = 0; i < 1000; ++i) {
    const std::uint32_t c = triangleColor(ColorMode::Material, i, 0x806040);
    CHECK(std::abs(int(c >> 16) - 0x80) <= 8);
    CHECK(std::abs(int((c >> 8) & 0xFF) - 0x60) <= 8);
    CHECK(std::abs(int(c & 0xFF) - 0x40) <= 8);
    const std::uint32_t white = triangleColor(ColorMode::Material, i, 0xFFFFFF);
    CHECK((white >> 16) <= 255);
  }
  CHECK(parseColorMode("material") == ColorMode::Material);
  CHECK_FALSE(parseColorMode("blue").has_value());
}
