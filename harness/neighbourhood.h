// The harness's close-up of a mismatched pixel: the 15 x 15 pixels around it in zbuf's
// picture, the reference's and the difference mask, side by side and enlarged 12 times,
// with the outlines of the triangles either side names drawn over them, so that a single
// edge pixel can be seen, not only counted. In: the three RGB8 pictures (raster order), the
// pixel, the outlines (raster space); out: a PNG.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

namespace zbuf {

struct Outline {
  std::vector<glm::dvec2> points;  // a closed polygon, raster space (pixels, y down)
  float rgb[3] = {1, 1, 1};
};

constexpr int kNeighbourhoodRadius = 7;  // pixels each side of the centre
constexpr int kNeighbourhoodZoom = 12;   // screen pixels per image pixel

// Throws ImageError naming the file.
void writeNeighbourhood(const std::string& path, int width, int height, const std::vector<std::uint8_t>& ours,
                        const std::vector<std::uint8_t>& theirs, const std::vector<std::uint8_t>& mask, int x, int y,
                        const std::vector<Outline>& outlines);

}  // namespace zbuf
