// The comparison. See compare.h. The triangle geometry here is computed on its own, in
// double from the contract's float32 window positions, not by the software rasterizer, so
// that a rasterizer bug cannot hide itself in the classification.
#include "harness/compare.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>

#include "renderer/pipeline/clip_triangle.h"
#include "renderer/pipeline/frustum_rule.h"
#include "renderer/pipeline/vertex_transform.h"
#include "renderer/pipeline/viewport.h"

namespace zbuf {
namespace {

// A triangle as the window sees it: its three vertices, or in mode clip the convex polygon
// left after clipping (contract 4.3), whose outline is where its coverage can differ.
struct TriangleGeometry {
  bool drawable = false;  // passed the frustum rule (or clipping left something)
  int n = 3;
  glm::dvec3 p[kMaxClippedVertices];  // raster space: x right, y down, z window depth
  double slope = 0;       // max(|dz/dx|, |dz/dy|) of its plane, window z per pixel
  bool front = false;     // the way it faces: positive signed area in raster space
  glm::dvec2 centre{0};   // its centroid, to tell which side of an edge it lies on
};

// glPolygonOffset's m of the triangle's plane (a clipped polygon lies in it: any three of its
// vertices give it); 0 for a triangle of no area, which covers no pixel centre.
double depthSlope(const TriangleGeometry& t) {
  const glm::dvec3 a = t.p[1] - t.p[0], b = t.p[2] - t.p[0];
  const double area = a.x * b.y - a.y * b.x;
  if (area == 0 || !std::isfinite(area)) return 0;
  const double dzdx = (a.z * b.y - b.z * a.y) / area, dzdy = (a.x * b.z - b.x * a.z) / area;
  return std::max(std::abs(dzdx), std::abs(dzdy));
}

// Mode clip: the polygon Mesa's clipper leaves, from the contract's own arithmetic.
void clipGeometry(const TriangleSoup& soup, const glm::mat4& clipFromWorld, const RasterFromNdc& viewport,
                  std::size_t t, TriangleGeometry& out) {
  glm::vec4 c[3];
  glm::vec3 r[3];
  std::uint8_t masks[3];
  for (int v = 0; v < 3; ++v) {
    c[v] = transformToClip(clipFromWorld, soup.positions[3 * t + v]);
    masks[v] = clipMask(c[v]);
    r[v] = rasterFromClip(viewport, c[v]);
  }
  ClippedPolygon poly;
  switch (clipTriangle(c, r, masks, viewport, poly)) {
    case ClipOutcome::Outside: out.drawable = false; return;
    case ClipOutcome::Inside:
      out.n = 3;
      for (int v = 0; v < 3; ++v) out.p[v] = glm::dvec3(r[v]);
      break;
    case ClipOutcome::Clipped:
      out.n = std::min(poly.count, kMaxClippedVertices);
      for (int v = 0; v < out.n; ++v) out.p[v] = glm::dvec3(poly.pRaster[v]);
      break;
  }
  out.drawable = out.n >= 3;
  for (int v = 0; v < out.n; ++v)
    out.drawable = out.drawable && std::isfinite(out.p[v].x) && std::isfinite(out.p[v].y) && std::isfinite(out.p[v].z);
}

// Soup triangle t as the window sees it under the geometry's job.
// `drawn`: the triangles where the geometry's pass draws them (passSoup).
TriangleGeometry geometryOf(const CompareGeometry& g, const TriangleSoup& drawn, const glm::mat4& clipFromWorld,
                            const RasterFromNdc& viewport, std::size_t t) {
  TriangleGeometry out;
  if (g.job.frustumMode == FrustumMode::Clip) {
    clipGeometry(drawn, clipFromWorld, viewport, t, out);
    return out;
  }
  std::uint8_t code = 0;
  for (int v = 0; v < 3; ++v) {
    const glm::vec4 c = transformToClip(clipFromWorld, drawn.positions[3 * t + v]);
    code |= outcode(c);
    out.p[v] = glm::dvec3(rasterFromClip(viewport, c));
  }
  out.drawable = code == 0;
  return out;
}

double segmentDistance(glm::dvec2 q, glm::dvec2 a, glm::dvec2 b);
double cross(glm::dvec2 o, glm::dvec2 a, glm::dvec2 b);
bool covers(const TriangleGeometry& t, glm::dvec2 q);

// Twice the signed area of the outline: its sign is the way it faces.
double signedArea(const TriangleGeometry& t) {
  double a = 0;
  for (int i = 0; i < t.n; ++i) a += cross(glm::dvec2(0), glm::dvec2(t.p[i]), glm::dvec2(t.p[(i + 1) % t.n]));
  return a;
}

glm::dvec2 centroid(const TriangleGeometry& t) {
  glm::dvec2 c(0);
  for (int i = 0; i < t.n; ++i) c += glm::dvec2(t.p[i]);
  return c / double(t.n);
}

// An undirected edge by its two raster end points, exactly as computed.
using EdgeKey = std::array<double, 4>;
EdgeKey edgeKey(const glm::dvec3& a, const glm::dvec3& b) {
  const bool first = a.x < b.x || (a.x == b.x && a.y < b.y);
  return first ? EdgeKey{a.x, a.y, b.x, b.y} : EdgeKey{b.x, b.y, a.x, a.y};
}

class GeometryIndex {
 public:
  explicit GeometryIndex(const CompareGeometry& g) : g_(g) {
    const glm::mat4 clipFromWorld = clipFromWorldFloat(g.job.clipFromEye, g.job.eyeFromWorld);
    const RasterFromNdc viewport = RasterFromNdc::forCanvas(g.job.width, g.job.height);
    const std::shared_ptr<const TriangleSoup> drawn = passSoup(g.job, *g.soup);
    tris_.resize(g.soup->size());
    for (std::size_t t = 0; t < g.soup->size(); ++t) {
      tris_[t] = geometryOf(g, *drawn, clipFromWorld, viewport, t);
      TriangleGeometry& tri = tris_[t];
      tri.slope = depthSlope(tri);
      tri.front = signedArea(tri) > 0;
      tri.centre = centroid(tri);
      if (!tri.drawable) continue;
      for (int i = 0; i < tri.n; ++i) edges_[edgeKey(tri.p[i], tri.p[(i + 1) % tri.n])].push_back(std::uint32_t(t));
    }
  }

  // The triangle that shares with `t` an edge passing within `zone` pixels of q, when q is
  // inside the two: every edge of either that passes that near is shared with a triangle on its
  // other side facing the same way (so not culled where `t` is drawn), and q is in one of
  // them. OpenGL then draws q with exactly one of them. Null where q is near an outline, where
  // the fill rule may leave it to no one (a top edge, a vertex on one).
  const TriangleGeometry* sharedNeighbour(const TriangleGeometry& t, glm::dvec2 q, double zone) const {
    const TriangleGeometry* neighbour = nullptr;
    // False when an outline (an edge with nothing across it) passes near q.
    auto nearEdgesShared = [&](const TriangleGeometry& tri) {
      for (int i = 0; i < tri.n; ++i) {
        const glm::dvec3 &a = tri.p[i], &b = tri.p[(i + 1) % tri.n];
        if (segmentDistance(q, glm::dvec2(a), glm::dvec2(b)) > zone) continue;
        const TriangleGeometry* across = acrossEdge(tri, a, b);
        if (!across) return false;
        if (!neighbour) neighbour = across;
      }
      return true;
    };
    if (!nearEdgesShared(t) || !neighbour || !nearEdgesShared(*neighbour)) return nullptr;
    return covers(t, q) || covers(*neighbour, q) ? neighbour : nullptr;
  }

  // The geometry of the triangle a colour names, or null for the background or a colour
  // that names no triangle of the scene.
  const TriangleGeometry* lookup(std::uint32_t colour, std::optional<std::uint32_t>& index) const {
    index = triangleOfColor(g_.colorMode, colour);
    if (!index) return nullptr;
    const auto it = std::lower_bound(g_.soup->index.begin(), g_.soup->index.end(), *index);
    if (it == g_.soup->index.end() || *it != *index) return nullptr;
    const TriangleGeometry& t = tris_[std::size_t(it - g_.soup->index.begin())];
    return t.drawable ? &t : nullptr;
  }

  // The colour names a triangle of the scene, drawable or not (one the contract drops: outside
  // under the handout's rule, back-facing, degenerate).
  bool inScene(std::uint32_t colour) const {
    const std::optional<std::uint32_t> index = triangleOfColor(g_.colorMode, colour);
    return index && std::binary_search(g_.soup->index.begin(), g_.soup->index.end(), *index);
  }

 private:
  // The triangle on the other side of `t`'s edge a-b, facing the same way, or null.
  const TriangleGeometry* acrossEdge(const TriangleGeometry& t, const glm::dvec3& a, const glm::dvec3& b) const {
    const auto it = edges_.find(edgeKey(a, b));
    if (it == edges_.end()) return nullptr;
    const double side = cross(glm::dvec2(a), glm::dvec2(b), t.centre);
    for (std::uint32_t u : it->second) {
      const TriangleGeometry& other = tris_[u];
      if (&other == &t || other.front != t.front) continue;
      if (side * cross(glm::dvec2(a), glm::dvec2(b), other.centre) < 0) return &other;
    }
    return nullptr;
  }

  const CompareGeometry& g_;
  std::vector<TriangleGeometry> tris_;
  std::map<EdgeKey, std::vector<std::uint32_t>> edges_;  // the drawable outlines' edges
};

// The same three (or n) window vertices, in any order: one plane, decided by the depth
// function (GL_LESS keeps the first drawn), never a tie.
bool sameVertices(const TriangleGeometry& a, const TriangleGeometry& b) {
  if (a.n != b.n) return false;
  for (int i = 0; i < a.n; ++i) {
    bool found = false;
    for (int j = 0; j < b.n && !found; ++j) found = a.p[i] == b.p[j];
    if (!found) return false;
  }
  return true;
}

double segmentDistance(glm::dvec2 q, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double len2 = ab.x * ab.x + ab.y * ab.y;
  const double t = len2 > 0 ? std::clamp(((q.x - a.x) * ab.x + (q.y - a.y) * ab.y) / len2, 0.0, 1.0) : 0.0;
  const glm::dvec2 d = q - (a + t * ab);
  return std::sqrt(d.x * d.x + d.y * d.y);
}

// Pixels from the centre to the triangle's nearest edge.
double edgeDistance(const TriangleGeometry& t, glm::dvec2 q) {
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < t.n; ++i)
    d = std::min(d, segmentDistance(q, glm::dvec2(t.p[i]), glm::dvec2(t.p[(i + 1) % t.n])));
  return d;
}

double cross(glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// Inside the convex outline, whichever way it winds.
bool covers(const TriangleGeometry& t, glm::dvec2 q) {
  bool allPos = true, allNeg = true;
  for (int i = 0; i < t.n; ++i) {
    const double e = cross(t.p[i], t.p[(i + 1) % t.n], q);
    allPos = allPos && e >= 0;
    allNeg = allNeg && e <= 0;
  }
  return allPos || allNeg;
}

// Window depth of the triangle's plane at q (barycentric, in double).
// (A clipped polygon lies in its triangle's plane, and window z is affine in window x and y
// over a plane, so any three of its vertices give that plane.)
double depthAt(const TriangleGeometry& t, glm::dvec2 q) {
  const double area = cross(t.p[0], t.p[1], t.p[2]);
  if (area == 0) return t.p[0].z;
  const double b0 = cross(t.p[1], t.p[2], q) / area, b1 = cross(t.p[2], t.p[0], q) / area;
  return b0 * t.p[0].z + b1 * t.p[1].z + (1 - b0 - b1) * t.p[2].z;
}

std::uint32_t rgbAt(const RenderResult& r, std::size_t i) {
  return std::uint32_t(r.rgb[3 * i]) << 16 | std::uint32_t(r.rgb[3 * i + 1]) << 8 | r.rgb[3 * i + 2];
}

bool neighbourHas(const RenderResult& r, int x, int y, std::uint32_t colour) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = x + dx, ny = y + dy;
      if (nx < 0 || ny < 0 || nx >= r.width || ny >= r.height) continue;
      if (rgbAt(r, std::size_t(ny) * r.width + nx) == colour) return true;
    }
  return false;
}

}  // namespace

std::string depthAllowanceText(const Tolerances& t) {
  std::ostringstream s;
  const double steps = t.depthTolerance * double(kZ24Max) + t.depthSteps;
  if (!std::isfinite(steps)) return "any depth";
  s << std::llround(steps) << " steps";
  if (t.depthSlope > 0) s << " + " << t.depthSlope << " x slope";
  return s.str();
}

const char* toString(PixelClass c) {
  switch (c) {
    case PixelClass::Match: return "match";
    case PixelClass::Edge: return "edge";
    case PixelClass::Tie: return "tie";
    case PixelClass::Missing: return "missing";
    case PixelClass::Extra: return "extra";
    case PixelClass::Wrong: return "wrong";
    case PixelClass::Depth: return "depth";
    case PixelClass::Gap: return "gap";
  }
  return "?";
}

bool isRealError(PixelClass c) {
  return c == PixelClass::Missing || c == PixelClass::Extra || c == PixelClass::Wrong || c == PixelClass::Depth ||
         c == PixelClass::Gap;
}

std::uint32_t maskColor(PixelClass c, bool covered) {
  switch (c) {
    case PixelClass::Match: return covered ? 0x404040 : 0x000000;
    case PixelClass::Edge: return 0x3070FF;
    case PixelClass::Tie: return 0x20C040;
    case PixelClass::Missing: return 0xFF2020;
    case PixelClass::Extra: return 0xFF20FF;
    case PixelClass::Wrong: return 0xFF9000;
    case PixelClass::Depth: return 0xFFFF00;
    case PixelClass::Gap: return 0xFFFFFF;
  }
  return 0;
}

std::vector<glm::dvec2> triangleOutline(const CompareGeometry& g, std::uint32_t sceneTriangle) {
  const auto it = std::lower_bound(g.soup->index.begin(), g.soup->index.end(), sceneTriangle);
  if (it == g.soup->index.end() || *it != sceneTriangle) return {};
  const glm::mat4 clipFromWorld = clipFromWorldFloat(g.job.clipFromEye, g.job.eyeFromWorld);
  const TriangleGeometry t = geometryOf(g, *passSoup(g.job, *g.soup), clipFromWorld,
                                        RasterFromNdc::forCanvas(g.job.width, g.job.height),
                                        std::size_t(it - g.soup->index.begin()));
  std::vector<glm::dvec2> out;
  if (t.drawable)
    for (int v = 0; v < t.n; ++v) out.push_back(glm::dvec2(t.p[v]));
  return out;
}

// Pixel i counted in its class, and painted in the mask.
static void record(Comparison& c, std::size_t i, PixelClass k, bool covered) {
  switch (k) {
    case PixelClass::Match: ++c.matching; break;
    case PixelClass::Edge: ++c.edge; break;
    case PixelClass::Tie: ++c.tie; break;
    case PixelClass::Missing: ++c.missing; break;
    case PixelClass::Extra: ++c.extra; break;
    case PixelClass::Wrong: ++c.wrong; break;
    case PixelClass::Depth: ++c.depth; break;
    case PixelClass::Gap: ++c.gap; break;
  }
  const std::uint32_t m = maskColor(k, covered);
  c.mask[3 * i] = std::uint8_t(m >> 16), c.mask[3 * i + 1] = std::uint8_t(m >> 8), c.mask[3 * i + 2] = std::uint8_t(m);
}

// The verdict from the classes' counts and the bar.
static void decide(Comparison& c, const Tolerances& tol) {
  const std::size_t n = c.pixels;
  const std::uint64_t failures = c.classified ? c.realErrors() : c.failingPixels;
  const double allowed = std::max(double(tol.allowedFailures), tol.failPercent / 100.0 * double(n));
  std::ostringstream why;
  if (double(failures) > allowed) {
    why << failures << (c.classified ? " real errors" : " failing pixels") << " (allowed " << allowed << ")";
  } else if (double(failures + c.depth) > allowed) {
    // The allowance is shared, as before depth was a class of its own.
    why << "depth off by up to " << std::llround(c.depthOffSteps) << " z24 steps at " << c.depth << " pixels (allowed "
        << depthAllowanceText(tol) << ")";
  } else if (c.maxChannelDifference > tol.hardFail) {
    why << "a channel differs by " << c.maxChannelDifference << " (hard fail " << tol.hardFail << ")";
  } else if (c.gap > tol.maxGap) {
    why << c.gap << " gap pixels: centres inside two triangles that share an edge, drawn by neither (allowed "
        << tol.maxGap << ")";
  } else if (c.edge > tol.maxEdge) {
    why << c.edge << " edge pixels differ (allowed " << tol.maxEdge << ")";
  } else if (c.tie > tol.maxTie) {
    why << c.tie << " depth-tie pixels differ (allowed " << tol.maxTie << ")";
  }
  c.passed = why.str().empty();
  if (c.passed) {
    why << "pass: " << c.realErrors() << " real errors, " << c.edge << " edge, " << c.tie << " tie";
    if (c.depth) why << ", " << c.depth << " depth";
    if (c.gap) why << ", " << c.gap << " gap";
  }
  c.verdict = why.str();
}

Comparison compare(const RenderResult& a, const RenderResult& b, const Tolerances& tol, const CompareGeometry* geometry) {
  Comparison c;
  c.width = a.width;
  c.height = a.height;
  if (a.width != b.width || a.height != b.height) {
    c.verdict = "the images differ in size: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " and " +
                std::to_string(b.width) + "x" + std::to_string(b.height);
    return c;
  }
  const std::size_t n = std::size_t(a.width) * a.height;
  c.pixels = n;
  c.mask.assign(n * 3, 0);
  c.classes.assign(n, PixelClass::Match);
  std::optional<GeometryIndex> index;
  if (geometry && geometry->soup) index.emplace(*geometry);
  c.classified = index.has_value();
  const double flatTolerance = tol.depthTolerance + tol.depthSteps / double(kZ24Max);
  // The depth allowed under a triangle (flatTolerance without geometry).
  auto depthAllowed = [&](const TriangleGeometry* t) {
    return flatTolerance + (t && tol.depthSlope > 0 ? tol.depthSlope * t->slope : 0.0);
  };
  double squaredError = 0, depthErrorSum = 0;
  std::uint64_t depthSamples = 0;
  std::vector<PixelReport> reports;
  for (std::size_t i = 0; i < n; ++i) {
    const int x = int(i % std::size_t(a.width)), y = int(i / std::size_t(a.width));
    const std::uint32_t ca = rgbAt(a, i), cb = rgbAt(b, i);
    double channelDiff = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = std::abs(double(a.rgb[3 * i + k]) - double(b.rgb[3 * i + k]));
      channelDiff = std::max(channelDiff, d);
      squaredError += d * d;
    }
    c.maxChannelDifference = std::max(c.maxChannelDifference, channelDiff);
    if (channelDiff > tol.failThreshold) ++c.failingPixels;
    const float da = a.depth.empty() ? 1.0f : a.depth[i], db = b.depth.empty() ? 1.0f : b.depth[i];
    const bool covered = ca != 0 || cb != 0;
    c.covered += covered;
    PixelReport r{x, y, PixelClass::Match, ca, cb, {}, {}, da, db, 0};
    if (ca == cb) {
      if (ca != 0 && !a.depth.empty() && !b.depth.empty()) {
        const double e = std::abs(double(da) - double(db));
        c.maxDepthError = std::max(c.maxDepthError, e);
        depthErrorSum += e;
        ++depthSamples;
        const TriangleGeometry* t = index && tol.depthSlope > 0 ? index->lookup(ca, r.triangleA) : nullptr;
        if (e > depthAllowed(t)) {
          r.kind = PixelClass::Depth;
          c.depthOffSteps = std::max(c.depthOffSteps, e * double(kZ24Max));
        }
      }
    } else if (index) {
      const glm::dvec2 q(x + 0.5, y + 0.5);
      const TriangleGeometry* ta = index->lookup(ca, r.triangleA);
      const TriangleGeometry* tb = index->lookup(cb, r.triangleB);
      double dist = std::numeric_limits<double>::infinity();
      if (ta) dist = std::min(dist, edgeDistance(*ta, q));
      if (tb) dist = std::min(dist, edgeDistance(*tb, q));
      r.edgeDistance = dist * kSubpixelOne;
      const bool unknownColour = (ca != 0 && !ta) || (cb != 0 && !tb);
      // Near an edge that the reference's triangle shares with a neighbour, the centre is
      // inside the two: the one to draw it is either of them (an edge pixel), but background
      // or a third triangle whose own edges are not near is a gap, a real error.
      const double zone = tol.edgeSubpixels / kSubpixelOne;
      const TriangleGeometry* neighbour =
          tb && r.edgeDistance <= tol.edgeSubpixels ? index->sharedNeighbour(*tb, q, zone) : nullptr;
      const bool gap = neighbour && ta != neighbour && (!ta || edgeDistance(*ta, q) > zone);
      if (unknownColour) {
        // A triangle the contract drops, drawn on the background, is an extra one; over another
        // triangle, or a colour that names no triangle at all, it is a wrong one.
        r.kind = ca != 0 && cb == 0 && !ta && index->inScene(ca) ? PixelClass::Extra : PixelClass::Wrong;
      } else if (gap) {
        r.kind = PixelClass::Gap;
      } else if (r.edgeDistance <= tol.edgeSubpixels) {
        r.kind = PixelClass::Edge;
      } else if (ta && tb && sameVertices(*ta, *tb)) {
        r.kind = PixelClass::Wrong;
      } else if (ta && tb && covers(*ta, q) && covers(*tb, q) &&
                 std::abs(depthAt(*ta, q) - depthAt(*tb, q)) <=
                     std::max(2.0 / double(kZ24Max), std::max(depthAllowed(ta), depthAllowed(tb)))) {
        // Depths that close may come out in either order under the bar's depth allowance.
        r.kind = PixelClass::Tie;
      } else {
        r.kind = ca == 0 ? PixelClass::Missing : cb == 0 ? PixelClass::Extra : PixelClass::Wrong;
      }
    } else {
      // Without geometry: a boundary that moved by at most one pixel is an edge difference.
      if ((ca != 0 && neighbourHas(b, x, y, ca)) || (cb != 0 && neighbourHas(a, x, y, cb)))
        r.kind = PixelClass::Edge;
      else
        r.kind = ca == 0 ? PixelClass::Missing : cb == 0 ? PixelClass::Extra : PixelClass::Wrong;
    }
    c.classes[i] = r.kind;
    record(c, i, r.kind, covered);
    if (r.kind != PixelClass::Match && reports.size() < 4096) reports.push_back(r);
  }
  c.meanDepthError = depthSamples ? depthErrorSum / double(depthSamples) : 0;
  const double mse = squaredError / double(3 * std::max<std::size_t>(n, 1));
  c.psnr = mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
  // The worst: real errors first, then depth error, then edge distance (farthest first).
  std::stable_sort(reports.begin(), reports.end(), [](const PixelReport& p, const PixelReport& q) {
    if (isRealError(p.kind) != isRealError(q.kind)) return isRealError(p.kind);
    const double ep = std::abs(double(p.depthA) - p.depthB), eq = std::abs(double(q.depthA) - q.depthB);
    if (p.kind == PixelClass::Depth && q.kind == PixelClass::Depth) return ep > eq;
    return p.edgeDistance > q.edgeDistance;
  });
  reports.resize(std::min<std::size_t>(reports.size(), 20));
  c.worst = std::move(reports);

  decide(c, tol);
  return c;
}

SmoothComparison compareSmooth(const RenderResult& smoothA, const RenderResult& smoothB, const RenderResult& idA,
                               const RenderResult& idB, const Tolerances& tol, const CompareGeometry& idGeometry) {
  SmoothComparison s;
  Comparison& c = s.comparison;
  c = compare(idA, idB, tol, &idGeometry);
  if (c.width == 0 || smoothA.width != c.width || smoothA.height != c.height || smoothB.width != c.width ||
      smoothB.height != c.height) {
    c.passed = false;
    c.verdict = "the smooth and Id pictures differ in size";
    return s;
  }
  std::uint64_t beyond = 0;
  double largest = 0;
  for (std::size_t i = 0; i < c.pixels; ++i) {
    const std::uint32_t ta = rgbAt(idA, i);
    if (ta == 0 || ta != rgbAt(idB, i)) continue;
    double d = 0;
    for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(double(smoothA.rgb[3 * i + k]) - double(smoothB.rgb[3 * i + k])));
    largest = std::max(largest, d);
    ++s.colourDifferences[std::min<std::size_t>(3, std::size_t(d))];
    if (d <= tol.colorTolerance) continue;
    ++beyond;
    if (c.classes[i] == PixelClass::Match) {
      --c.matching, ++c.wrong;
      c.classes[i] = PixelClass::Wrong;
      const std::uint32_t m = maskColor(PixelClass::Wrong, true);
      c.mask[3 * i] = std::uint8_t(m >> 16), c.mask[3 * i + 1] = std::uint8_t(m >> 8), c.mask[3 * i + 2] = std::uint8_t(m);
    }
  }
  c.maxChannelDifference = largest;
  std::ostringstream why;
  why << "; smooth colours: " << s.colourDifferences[0] + s.colourDifferences[1] + s.colourDifferences[2] +
                                     s.colourDifferences[3]
      << " pixels inside triangles, " << s.colourDifferences[1] << " differ by 1, "
      << s.colourDifferences[2] + s.colourDifferences[3] << " by more (allowed " << tol.colorTolerance << ")";
  if (beyond > 0 && c.realErrors() > tol.allowedFailures && c.passed) {
    c.passed = false;
    c.verdict = std::to_string(beyond) + " pixels inside triangles differ in colour by more than " +
                std::to_string(int(tol.colorTolerance)) + " (largest " + std::to_string(int(largest)) + ")";
  }
  c.verdict += why.str();
  return s;
}

Comparison compareAverages(const RenderResult& a, const RenderResult& b, const Tolerances& tol,
                           const CompareGeometry& geometry) {
  // Another sample pattern moves a pass's sample by up to a pixel and the mean of the passes'
  // depths by a fraction of one: half a pixel of depth slope more.
  Tolerances averaged = tol;
  averaged.depthSlope += 0.5;
  Comparison c = compare(a, b, averaged, &geometry);
  if (c.pixels == 0) return c;
  const int w = b.width, h = b.height;
  auto uniformIn = [&](const RenderResult& r, int x, int y) {  // the 3 x 3 neighbourhood holds one colour
    const std::uint32_t centre = rgbAt(r, std::size_t(y) * std::size_t(w) + std::size_t(x));
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        if (rgbAt(r, std::size_t(ny) * std::size_t(w) + std::size_t(nx)) != centre) return false;
      }
    return true;
  };
  auto uniform = [&](int x, int y) { return uniformIn(a, x, y) && uniformIn(b, x, y); };
  c.matching = c.edge = c.tie = c.missing = c.extra = c.wrong = c.depth = c.gap = 0;
  for (std::size_t i = 0; i < c.classes.size(); ++i) {
    PixelClass& k = c.classes[i];
    const int x = int(i % std::size_t(w)), y = int(i / std::size_t(w));
    // Where either picture's samples did not all land on one triangle (or all miss), a blend of
    // colours, and of depths, depends on where the samples were: an edge pixel, whatever the
    // two show (two blends can even name the same triangle: ids 41 and 43 average to 42). A
    // triangle smaller than a pixel is such a blend in one of them.
    if (k != PixelClass::Match && !uniform(x, y)) k = PixelClass::Edge;
    record(c, i, k, rgbAt(a, i) != 0 || rgbAt(b, i) != 0);
  }
  // The worst pixels again, from the classes as they are now: real errors, then depth.
  c.worst.clear();
  for (std::size_t i = 0; i < c.classes.size() && c.worst.size() < 4096; ++i) {
    const PixelClass k = c.classes[i];
    if (k == PixelClass::Match || k == PixelClass::Edge) continue;
    PixelReport r{int(i % std::size_t(w)), int(i / std::size_t(w)), k, rgbAt(a, i), rgbAt(b, i), {}, {},
                  a.depth.empty() ? 1.0f : a.depth[i], b.depth.empty() ? 1.0f : b.depth[i], -1};
    r.triangleA = triangleOfColor(geometry.colorMode, r.colorA);
    r.triangleB = triangleOfColor(geometry.colorMode, r.colorB);
    c.worst.push_back(r);
  }
  std::stable_sort(c.worst.begin(), c.worst.end(), [](const PixelReport& p, const PixelReport& q) {
    if (isRealError(p.kind) != isRealError(q.kind)) return isRealError(p.kind);
    return std::abs(double(p.depthA) - p.depthB) > std::abs(double(q.depthA) - q.depthB);
  });
  c.worst.resize(std::min<std::size_t>(c.worst.size(), 20));
  decide(c, tol);
  return c;
}

}  // namespace zbuf
