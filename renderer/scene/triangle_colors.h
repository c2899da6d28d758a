// Stage: scene. Triangle index (and material colour) in, the 24-bit flat colour of
// contract section 5 out. Shared by the software renderer and the OpenGL reference, so a
// pixel's colour names the same triangle in both.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "renderer/math/name_table.h"
#include "renderer/scene/triangle_soup.h"

namespace zbuf {

enum class ColorMode { Random, Id, Material, Shaded };
inline constexpr NameTable<ColorMode, 4> kColorModeNames{{{{"random", ColorMode::Random},
                                                           {"id", ColorMode::Id},
                                                           {"material", ColorMode::Material},
                                                           {"shaded", ColorMode::Shaded}}}};
constexpr std::optional<ColorMode> parseColorMode(std::string_view name) { return kColorModeNames.parse(name); }
constexpr std::string_view toString(ColorMode mode) { return kColorModeNames.name(mode); }

// x = x * 0x9E3779; x ^= x >> 12; x = x * 0x5BD1E9; x ^= x >> 11, all mod 2^24.
// Every step is invertible, so distinct inputs give distinct colours.
constexpr std::uint32_t mix24(std::uint32_t x) {
  x &= 0xFFFFFF;
  x = (x * 0x9E3779u) & 0xFFFFFF;
  x ^= x >> 12;
  x = (x * 0x5BD1E9u) & 0xFFFFFF;
  x ^= x >> 11;
  return x;
}

namespace detail {
// Multiplicative inverse mod 2^24 of an odd multiplier (Newton's iteration).
constexpr std::uint32_t inverseMod24(std::uint32_t a) {
  std::uint32_t x = a;  // correct to 3 bits for odd a
  for (int i = 0; i < 5; ++i) x = (x * (2 - a * x)) & 0xFFFFFF;
  return x;
}
// Undoes x ^= x >> s on 24 bits.
constexpr std::uint32_t unxorshift(std::uint32_t y, int s) {
  std::uint32_t x = y;
  for (int i = 0; i < 24 / s + 1; ++i) x = y ^ (x >> s);
  return x & 0xFFFFFF;
}
}  // namespace detail

// The inverse of mix24, so that a tool can say which triangle a pixel shows. Inline, as
// triangleOfColor below: the viewer names the triangle of every pixel of every frame.
constexpr std::uint32_t unmix24(std::uint32_t colour) {
  constexpr std::uint32_t inv1 = detail::inverseMod24(0x9E3779u), inv2 = detail::inverseMod24(0x5BD1E9u);
  static_assert(((0x9E3779u * inv1) & 0xFFFFFF) == 1 && ((0x5BD1E9u * inv2) & 0xFFFFFF) == 1);
  std::uint32_t x = detail::unxorshift(colour & 0xFFFFFF, 11);
  x = (x * inv2) & 0xFFFFFF;
  x = detail::unxorshift(x, 12);
  return (x * inv1) & 0xFFFFFF;
}
static_assert(unmix24(mix24(12345)) == 12345);

// The colour of scene triangle `index`. Material mode: each channel of the diffuse colour
// moved by ((m >> 8c) & 15) - 8, m = mix24(index + 1), clamped to [0, 255]: a small, fixed
// perturbation, so adjacent triangles of one material stay distinguishable.
std::uint32_t triangleColor(ColorMode mode, std::uint32_t index, std::uint32_t materialRgb);

// Random and Id colours name their triangle; Material and Shaded ones do not.
constexpr bool colorsNameTriangles(ColorMode mode) { return mode == ColorMode::Random || mode == ColorMode::Id; }

// The triangle a colour names in Random or Id mode, or nullopt for the background.
constexpr std::optional<std::uint32_t> triangleOfColor(ColorMode mode, std::uint32_t colour) {
  colour &= 0xFFFFFF;
  if (colour == 0 || !colorsNameTriangles(mode)) return std::nullopt;
  return (mode == ColorMode::Id ? colour : unmix24(colour)) - 1;
}

// Shaded mode: the material's diffuse colour lit by one directional light, flat per triangle
// (Lambert): each channel round(c * (kShadedAmbient + (1 - kShadedAmbient) max(0, n . -l))),
// n the unit normal of the front face (counter-clockwise), l the light's unit direction, in
// double. Like every mode a flat colour per triangle, computed once before drawing, so the
// OpenGL reference draws the same colours.
constexpr double kShadedAmbient = 0.25;
std::uint32_t shadedColor(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, std::uint32_t materialRgb,
                          const glm::vec3& lightDirection);

// The light the shaded mode uses when neither an option nor the scene gives one.
inline constexpr glm::vec3 kDefaultLightDirection{0.4f, -0.5f, -0.77f};

// light: overrides the scene's light (soup.lightDirection) in shaded mode.
std::vector<std::uint32_t> triangleColors(const TriangleSoup& soup, ColorMode mode,
                                          const std::optional<glm::vec3>& light = std::nullopt);

// Flat: one colour per triangle (the contract's). Smooth (Gouraud, `--shading smooth`): a
// colour per vertex, interpolated across the triangle perspective-correct as OpenGL's
// GL_SMOOTH (raster/rasterize_smooth.h).
enum class Shading { Flat, Smooth };
inline constexpr NameTable<Shading, 2> kShadingNames{{{{"flat", Shading::Flat}, {"smooth", Shading::Smooth}}}};
constexpr std::optional<Shading> parseShading(std::string_view name) { return kShadingNames.parse(name); }
constexpr std::string_view toString(Shading shading) { return kShadingNames.name(shading); }

// Three colours per triangle, its vertices' in order, for smooth shading. Random and Id: the
// triangle's colour on all three (a pixel still names its triangle). Material: each vertex's
// material colour (soup.vertexRgb, else the triangle's), unperturbed, so that a vertex shared by
// triangles has one colour. Shaded: that colour lit as shadedColor is, with the vertex's normal
// (soup.vertexNormals; without them, the mean of the normals of the faces that meet at
// the vertex, or the face's own across a crease of more than 60 degrees).
std::vector<std::uint32_t> vertexColors(const TriangleSoup& soup, ColorMode mode,
                                        const std::optional<glm::vec3>& light = std::nullopt);

// What a renderer draws with: triangleColors when flat, vertexColors when smooth.
std::vector<std::uint32_t> renderColors(const TriangleSoup& soup, ColorMode mode, Shading shading,
                                        const std::optional<glm::vec3>& light = std::nullopt);

}  // namespace zbuf
