// The close-up of a mismatched pixel. See neighbourhood.h. Lines are drawn with OpenImageIO's
// render_line (image_io.h: writeDrawn) after clipping each segment to the panel, since an
// outline may reach far past the canvas (a clipped huge triangle's does not, a discarded
// one's is never asked for).
#include "harness/neighbourhood.h"

#include <algorithm>
#include <cmath>

#include "renderer/io/image_io.h"

namespace zbuf {
namespace {

constexpr int kSide = (2 * kNeighbourhoodRadius + 1) * kNeighbourhoodZoom;
constexpr int kGap = 6;

// Liang-Barsky: the part of segment a-b inside [lo, hi]^2, or false.
bool clipSegment(glm::dvec2& a, glm::dvec2& b, double lo, double hi) {
  double t0 = 0, t1 = 1;
  const glm::dvec2 d = b - a;
  const double p[4] = {-d.x, d.x, -d.y, d.y}, q[4] = {a.x - lo, hi - a.x, a.y - lo, hi - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, r);
    else t1 = std::min(t1, r);
    if (t0 > t1) return false;
  }
  const glm::dvec2 a0 = a;
  a = a0 + t0 * d;
  b = a0 + t1 * d;
  return true;
}

}  // namespace

void writeNeighbourhood(const std::string& path, int width, int height, const std::vector<std::uint8_t>& ours,
                        const std::vector<std::uint8_t>& theirs, const std::vector<std::uint8_t>& mask, int x, int y,
                        const std::vector<Outline>& outlines) {
  const int outWidth = 3 * kSide + 2 * kGap;
  std::vector<float> out(std::size_t(outWidth) * kSide * 3, 0.35f);
  std::vector<Stroke> strokes;
  const std::vector<std::uint8_t>* panels[3] = {&ours, &theirs, &mask};
  const int x0 = x - kNeighbourhoodRadius, y0 = y - kNeighbourhoodRadius;
  for (int k = 0; k < 3; ++k) {
    const int left = k * (kSide + kGap);
    const std::vector<std::uint8_t>& rgb = *panels[k];
    for (int py = 0; py < kSide; ++py)
      for (int px = 0; px < kSide; ++px) {
        const int sx = x0 + px / kNeighbourhoodZoom, sy = y0 + py / kNeighbourhoodZoom;
        float c[3] = {0.1f, 0.1f, 0.1f};  // beyond the canvas
        if (sx >= 0 && sy >= 0 && sx < width && sy < height && rgb.size() >= std::size_t(width) * height * 3)
          for (int ch = 0; ch < 3; ++ch) c[ch] = rgb[3 * (std::size_t(sy) * width + sx) + ch] / 255.0f;
        for (int ch = 0; ch < 3; ++ch) out[3 * (std::size_t(py) * outWidth + std::size_t(left + px)) + ch] = c[ch];
      }
    // The pixel in question, framed.
    const int fx = left + kNeighbourhoodRadius * kNeighbourhoodZoom, fy = kNeighbourhoodRadius * kNeighbourhoodZoom;
    strokes.push_back({Stroke::Kind::Box, fx, fy, fx + kNeighbourhoodZoom - 1, fy + kNeighbourhoodZoom - 1, {1, 1, 0}});
    for (const Outline& o : outlines) {
      for (std::size_t i = 0; i < o.points.size(); ++i) {
        // Raster position to panel pixels: pixel (x0, y0)'s corner is the panel's origin.
        auto toPanel = [&](glm::dvec2 p) { return (p - glm::dvec2(x0, y0)) * double(kNeighbourhoodZoom); };
        glm::dvec2 a = toPanel(o.points[i]), b = toPanel(o.points[(i + 1) % o.points.size()]);
        if (!clipSegment(a, b, 0, kSide - 1)) continue;
        strokes.push_back({Stroke::Kind::Line, left + int(std::lround(a.x)), int(std::lround(a.y)),
                           left + int(std::lround(b.x)), int(std::lround(b.y)), {o.rgb[0], o.rgb[1], o.rgb[2]}});
      }
    }
  }
  writeDrawn(path, outWidth, kSide, out, strokes);
}

}  // namespace zbuf
