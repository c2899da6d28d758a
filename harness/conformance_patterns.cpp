// The conformance patterns: the hand-built scenes of the bundled suite (suites/bundled),
// generators named "pattern:NAME" that `zbuf render`, the suite and the viewer load like any
// other scene. Window-space patterns are meant for `--projection clip-space` on the canvas
// their table entry names: their coordinates are NDC, so vertices land exactly on pixel
// centres, on the 1/256 lattice and on the frustum planes. Eye-space patterns are built
// around the frustum of a view (d1 6, d2 6, fov 50 on their canvas) and taken back to world
// space. In: the name; out: a Scene of one object whose polygons are the triangles, in order,
// degenerate ones too (so that triangulate() counts them as the old soups did).
#include "harness/conformance_patterns.h"

#include <cmath>
#include <mutex>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "renderer/scene/generators.h"
#include "renderer/view/view.h"

namespace zbuf {
namespace {

// Triangles in the order they are added, as a scene: one polygon each.
struct TriangleList {
  PolySet polys;
  void add(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, std::uint32_t /*rgb*/) {
    polys.positions.insert(polys.positions.end(), {a, b, c});
    polys.polygonStart.push_back(std::uint32_t(polys.positions.size()));
  }
  Scene scene() const {
    Scene s;
    Object o;
    o.shape = polys;
    s.objects.push_back(std::move(o));
    return s;
  }
};

// Triangles placed in GL window coordinates (y up) of a width x height canvas.
struct WindowCase {
  int width, height;
  TriangleList soup;
  void add(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, double za = 0.5, double zb = 0.5, double zc = 0.5) {
    soup.add(ndc(a, za), ndc(b, zb), ndc(c, zc), 0);
  }
  glm::vec3 ndc(glm::dvec2 p, double z) const {
    return glm::vec3(float(2 * p.x / width - 1), float(2 * p.y / height - 1), float(2 * z - 1));
  }
};

double lattice(std::mt19937& rng, double lo, double hi) {  // a multiple of 1/256 in [lo, hi)
  const int steps = int((hi - lo) * 256);
  return lo + double(std::uniform_int_distribution<int>(0, steps - 1)(rng)) / 256;
}

// Random draws go one per statement: the order of a call's arguments is unspecified (gcc
// takes them right to left, clang left to right), so draws inside one call made different
// scenes per compiler. The order below is gcc's, which made the golden images and every
// number in docs/: the last coordinate first.
glm::dvec2 latticePair(std::mt19937& rng, double xlo, double xhi, double ylo, double yhi) {
  const double y = lattice(rng, ylo, yhi);
  const double x = lattice(rng, xlo, xhi);
  return {x, y};
}

glm::vec3 latticePoint(std::mt19937& rng, double xlo, double xhi, double ylo, double yhi, double zlo, double zhi) {
  const double z = lattice(rng, zlo, zhi);
  const double y = lattice(rng, ylo, yhi);
  const double x = lattice(rng, xlo, xhi);
  return {float(x), float(y), float(z)};
}

const glm::dvec2 kEight[8] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};

Scene tinyEdgePairs() {
  WindowCase w{160, 120, {}};
  std::mt19937 rng(11);
  int k = 0;
  for (int j = 4; j < 116; j += 4)
    for (int i = 4; i < 156; i += 4, ++k) {
      const glm::dvec2 centre(i + 0.5, j + 0.5);
      // The eight compass directions, then arbitrary ones on the 1/256 lattice.
      glm::dvec2 d = k % 2 == 0 ? kEight[(k / 2) % 8] * 0.75
                                : latticePair(rng, -1, 1, -1, 1);
      if (d == glm::dvec2(0)) d = {0.5, 0};
      const glm::dvec2 left(-d.y, d.x);
      w.add(centre - d, centre + d, centre + 0.4 * left);
      w.add(centre + d, centre - d, centre - 0.4 * left);
    }
  return w.soup.scene();
}

Scene vertexFans() {
  WindowCase w{200, 150, {}};
  std::mt19937 rng(12);
  for (int j = 8; j < 150; j += 16)
    for (int i = 8; i < 200; i += 16) {
      const glm::dvec2 centre(i + 0.5, j + 0.5);
      const int spokes = 5 + int(rng() % 6);
      const double phase = lattice(rng, 0, 1);
      std::vector<glm::dvec2> ring;
      for (int s = 0; s < spokes; ++s) {
        const double a = 2 * std::numbers::pi * (s + phase) / spokes;
        ring.push_back(centre + glm::round(glm::dvec2(std::cos(a), std::sin(a)) * 6.0 * 256.0) / 256.0);
      }
      for (int s = 0; s < spokes; ++s) w.add(centre, ring[s], ring[(s + 1) % spokes]);
    }
  return w.soup.scene();
}

Scene jitteredGrid(int width, int height, int n, unsigned seed) {
  WindowCase w{width, height, {}};
  std::mt19937 rng(seed);
  const double x0 = 3.25, y0 = 2.75, sx = (width - 6.5) / n, sy = (height - 5.5) / n;
  std::vector<glm::dvec2> v((n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      glm::dvec2 p(x0 + i * sx, y0 + j * sy);
      if (i > 0 && i < n && j > 0 && j < n) {
        // Two draws in one argument list would be made in an order C++ leaves open (gcc and
        // clang differ), so each build would jitter a different grid; y is drawn first.
        const int dy = int(rng() % 3) - 1;
        const int dx = int(rng() % 3) - 1;
        p = glm::round(p * 2.0) / 2.0 + glm::dvec2(dx, dy) * 0.5;
      }
      v[j * (n + 1) + i] = p;
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const glm::dvec2 a = v[j * (n + 1) + i], b = v[j * (n + 1) + i + 1], c = v[(j + 1) * (n + 1) + i + 1],
                       d = v[(j + 1) * (n + 1) + i];
      const double z = 0.2 + 0.6 * double(rng() % 1000) / 1000;
      if ((i + j) % 2) {
        w.add(a, b, c, z, z, z), w.add(a, c, d, z, z, z);
      } else {
        w.add(a, b, d, z, z, z), w.add(b, c, d, z, z, z);
      }
    }
  return w.soup.scene();
}

Scene strips() {
  WindowCase w{256, 192, {}};
  for (int s = 0; s < 12; ++s) {
    const double y = 6.5 + s * 15, h = 1 + s % 5;  // strips through pixel centres, 1 to 5 px tall
    for (int k = 0; k < 40; ++k) {
      const glm::dvec2 a(4.5 + k * 6, y), b(4.5 + (k + 1) * 6, y), c(4.5 + k * 6 + 3, y + h),
          d(4.5 + (k + 1) * 6 + 3, y + h);
      w.add(a, b, c), w.add(b, d, c);
    }
  }
  return w.soup.scene();
}

Scene slivers() {
  WindowCase w{400, 300, {}};
  std::mt19937 rng(14);
  for (int k = 0; k < 300; ++k) {
    const glm::dvec2 a = latticePair(rng, 2, 398, 2, 298), b = latticePair(rng, 2, 398, 2, 298);
    const glm::dvec2 dir = b - a;
    const double len = std::sqrt(dir.x * dir.x + dir.y * dir.y);
    if (len < 1) continue;
    const glm::dvec2 n(-dir.y / len, dir.x / len);
    const double width = 0.05 + 0.9 * double(rng() % 100) / 100;  // under a pixel
    const glm::dvec2 c = glm::round((0.5 * (a + b) + n * width) * 256.0) / 256.0;
    const double z = double(rng() % 1000) / 1000 * 0.9 + 0.05;
    w.add(a, b, c, z, 1 - z, 0.5);
  }
  return w.soup.scene();
}

Scene zeroArea3d() {
  WindowCase w{128, 128, {}};
  std::mt19937 rng(21);
  for (int k = 0; k < 400; ++k) {
    const glm::dvec2 a = latticePair(rng, 2, 126, 2, 126), b = latticePair(rng, 2, 126, 2, 126);
    switch (k % 4) {
      case 0: w.add(a, a, a); break;                          // a point
      case 1: w.add(a, b, b); break;                          // a repeated vertex
      case 2: w.add(a, b, 0.5 * (a + b)); break;              // collinear
      default: w.add(a, b, a + glm::dvec2(3, 7), 0.3, 0.6, 0.4); break;  // a real one
    }
  }
  return w.soup.scene();
}

Scene edgeOn() {
  // Triangles in planes through the observer project onto lines; nearly edge-on ones to
  // slivers. The observer is at world z = d1 = 5 (no rotation).
  TriangleList soup;
  std::mt19937 rng(22);
  const glm::vec3 eye(0, 0, 5);
  for (int k = 0; k < 300; ++k) {
    const glm::vec3 a = latticePoint(rng, -1, 1, -1, 1, -1, 1);
    const glm::vec3 b = latticePoint(rng, -1, 1, -1, 1, -1, 1);
    const float t = 0.25f + 0.5f * float(rng() % 100) / 100;
    glm::vec3 c = a + t * (eye - a);  // on the line from a to the eye: the plane holds the eye
    if (k % 3 == 0) c += glm::vec3(1e-3f, 0, 0);  // nearly edge-on
    soup.add(a, b, c, 0);
  }
  return soup.scene();
}

Scene subpixel() {
  WindowCase w{100, 100, {}};
  std::mt19937 rng(23);
  for (int k = 0; k < 600; ++k) {
    const glm::dvec2 a = latticePair(rng, 2, 98, 2, 98);
    const double s = k % 2 ? 1.0 / 1024 : 0.3 + double(rng() % 60) / 100;  // below a sub-pixel, or under a pixel
    w.add(a, a + glm::dvec2(s, 0), a + glm::dvec2(0, s));
  }
  return w.soup.scene();
}

Scene onPlanesClip() {
  // Identity matrices: the frustum planes are x, y, z = -1 and +1. Each triangle has one
  // vertex on, just inside or just outside one plane.
  TriangleList c;
  const float steps[] = {0.0f, 1e-6f, -1e-6f, 1e-3f, -1e-3f, 0.25f};
  int k = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (float side : {-1.0f, 1.0f})
      for (float s : steps) {
        const float u = -0.8f + 0.09f * float(k % 18), vv = -0.8f + 0.3f * float(k / 18);
        glm::vec3 a(u, vv, 0.1f), b(u + 0.08f, vv, 0.1f), p(u + 0.04f, vv + 0.2f, -0.1f);
        p[axis] = side * (1.0f - s);
        if (axis == 0 && side > 0) b.x = std::min(b.x, 0.9f);
        c.add(a, b, p, 0);
        c.add(b, a, p - glm::vec3(0, 0, 0.05f), 0);  // its back, drawn too
        ++k;
      }
  // Triangles straddling the planes (discarded whole in mode discard).
  c.add({-1.5f, -0.2f, 0}, {0.2f, -0.2f, 0}, {0, 0.3f, 0}, 0);
  c.add({-0.2f, 0.9f, 0}, {0.2f, 0.9f, 0}, {0, 1.2f, 0}, 0);
  c.add({-0.3f, -0.3f, -2}, {0.3f, -0.3f, 0}, {0, 0.3f, 0}, 0);
  return c.scene();
}

Scene perspectivePlanes() {
  // Vertices placed on the six planes of a perspective frustum in eye space, then taken
  // back to world space; and triangles reaching behind the observer.
  ViewParams v;
  v.width = 500, v.height = 375, v.d1 = 6, v.d2 = 6, v.fov = 50;
  const ViewMatrices m = makeViewMatrices(v, std::nullopt);
  const glm::dmat4 worldFromEye = glm::inverse(m.eyeFromWorld);
  const Frustum& f = m.frustum;
  TriangleList soup;
  auto world = [&](glm::dvec3 eye) { return glm::vec3(worldFromEye * glm::dvec4(eye, 1)); };
  const double eps[] = {0, 1e-5, -1e-5, 1e-2, -1e-2};
  int k = 0;
  for (int plane = 0; plane < 6; ++plane)
    for (double e : eps) {
      const double z = -(f.zNear + (f.zFar - f.zNear) * (0.3 + 0.05 * (k % 7)));
      const double sx = -z / f.zNear * f.right, sy = -z / f.zNear * f.top;
      glm::dvec3 on;
      switch (plane) {
        case 0: on = {-sx * (1 - e), 0.1 * sy, z}; break;
        case 1: on = {sx * (1 - e), -0.1 * sy, z}; break;
        case 2: on = {0.2 * sx, -sy * (1 - e), z}; break;
        case 3: on = {-0.2 * sx, sy * (1 - e), z}; break;
        case 4: on = {0.05 * sx * (k % 5), 0.05 * sy, -f.zNear * (1 + e)}; break;
        default: on = {-0.05 * sx * (k % 5), -0.05 * sy, -f.zFar * (1 - e)}; break;
      }
      const glm::dvec3 inner = glm::dvec3(on.x * 0.6, on.y * 0.6, (on.z - f.zNear - f.zFar) / 2 * 0.6 + on.z * 0.4);
      soup.add(world(on), world(inner + glm::dvec3(0.3, 0, 0)), world(inner + glm::dvec3(0, 0.3, 0)), 0);
      soup.add(world(on), world(inner + glm::dvec3(0, 0.3, 0)), world(inner + glm::dvec3(0.3, 0, 0)), 0);
      ++k;
    }
  soup.add(world({-0.5, -0.5, -7}), world({0.5, -0.5, -7}), world({0, 0.5, 1}), 0);   // behind the observer
  soup.add(world({-0.5, -0.5, -7}), world({0.5, -0.5, -7}), world({0, 0.5, 0}), 0);   // in the observer's plane
  soup.add(world({-0.4, -0.4, -5}), world({0.4, -0.4, -5}), world({0, 0.4, -5}), 0);  // well inside
  return soup.scene();
}

Scene interpenetrating() {
  WindowCase w{300, 300, {}};
  std::mt19937 rng(31);
  for (int k = 0; k < 200; ++k) {
    const glm::dvec2 c = latticePair(rng, 30, 270, 30, 270);
    auto corner = [&] { return c + latticePair(rng, -30, 30, -30, 30); };
    const double z0 = double(rng() % 1000) / 1000;
    w.add(corner(), corner(), corner(), z0, 1 - z0, 0.5);
  }
  return w.soup.scene();
}

Scene coplanarTies() {
  WindowCase w{200, 200, {}};
  std::mt19937 rng(32);
  for (int k = 0; k < 60; ++k) {
    const glm::dvec2 a = latticePair(rng, 5, 195, 5, 195);
    const glm::dvec2 b = a + latticePair(rng, 5, 40, -5, 5), c = a + latticePair(rng, -5, 5, 5, 40);
    const double z = double(rng() % 1000) / 1000;
    w.add(a, b, c, z, z + 0.01, z);
    w.add(a, b, c, z, z + 0.01, z);  // the same triangle again: the first drawn wins
    w.add(a + glm::dvec2(3, 3), b + glm::dvec2(3, 3), c, z, z + 0.01, z);  // overlapping, nearly coplanar
  }
  return w.soup.scene();
}

Scene nearFar() {
  WindowCase w{320, 200, {}};
  std::mt19937 rng(33);
  for (int k = 0; k < 300; ++k) {
    const glm::dvec2 a = latticePair(rng, 2, 300, 2, 180);
    const double s = lattice(rng, 4, 20);
    const double z = k % 2 ? 1e-6 * double(rng() % 100) + 1e-7 : 1 - 1e-6 * double(rng() % 100) - 1e-7;
    w.add(a, a + glm::dvec2(s, 0), a + glm::dvec2(0, s), z, z, z);
  }
  return w.soup.scene();
}

Scene tinyD2() {
  TriangleList soup;
  std::mt19937 rng(34);
  for (int k = 0; k < 500; ++k) {
    const glm::vec3 c = latticePoint(rng, -1.2, 1.2, -0.9, 0.9, -0.004, 0.004);
    soup.add(c, c + glm::vec3(0.2f, 0.02f, 0.001f), c + glm::vec3(0.05f, 0.2f, -0.001f), 0);
  }
  return soup.scene();
}

// Triangles built in eye space around a perspective frustum (d1 = 6, d2 = 6, fov 50) and
// taken back to world space. `make(rng, frustum, add)` adds them with eye-space vertices.
template <typename Make>
Scene eyeSpaceCase(int w, int h, unsigned seed, Make&& make) {
  ViewParams v;
  v.width = w, v.height = h, v.d1 = 6, v.d2 = 6, v.fov = 50;
  const ViewMatrices m = makeViewMatrices(v, std::nullopt);
  const glm::dmat4 worldFromEye = glm::inverse(m.eyeFromWorld);
  TriangleList soup;
  auto add = [&](glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    auto world = [&](glm::dvec3 e) { return glm::vec3(worldFromEye * glm::dvec4(e, 1)); };
    // Both windings, so that whichever way a piece faces, one of the two is drawn.
    soup.add(world(a), world(b), world(c), 0);
    soup.add(world(a), world(c), world(b), 0);
  };
  std::mt19937 rng(seed);
  make(rng, m.frustum, add);
  return soup.scene();
}

// A point at depth fraction u (0 near, 1 far) and NDC position (nx, ny) of the frustum.
glm::dvec3 inFrustum(const Frustum& f, double nx, double ny, double u) {
  const double z = f.zNear + (f.zFar - f.zNear) * u;
  return {nx * f.right * z / f.zNear, ny * f.top * z / f.zNear, -z};
}

Scene clipSinglePlanes() {
  // Per plane, triangles with one or two vertices beyond it (by up to half the frustum) and
  // the rest well inside: each crosses that plane alone.
  return eyeSpaceCase(400, 300, 71, [](std::mt19937& rng, const Frustum& f, auto& add) {
    std::uniform_real_distribution<double> u(0, 1);
    for (int plane = 0; plane < 6; ++plane)
      for (int k = 0; k < 12; ++k) {
        const double in = 0.6 * (u(rng) - 0.5);
        auto inside = [&] {
          const double depth = 0.3 + 0.4 * u(rng);
          const double ny = 0.6 * (u(rng) - 0.5);
          const double nx = in + 0.3 * (u(rng) - 0.5);
          return inFrustum(f, nx, ny, depth);
        };
        auto two = [&](double scale) {  // (second, first): the draws in gcc's order
          const double second = scale * (u(rng) - 0.5);
          const double first = scale * (u(rng) - 0.5);
          return std::pair{first, second};
        };
        const double out = 1 + 0.5 * u(rng);
        glm::dvec3 beyond;
        switch (plane) {
          case 0: beyond = inFrustum(f, -out, 0.5 * (u(rng) - 0.5), 0.5); break;
          case 1: beyond = inFrustum(f, out, 0.5 * (u(rng) - 0.5), 0.5); break;
          case 2: beyond = inFrustum(f, 0.5 * (u(rng) - 0.5), -out, 0.5); break;
          case 3: beyond = inFrustum(f, 0.5 * (u(rng) - 0.5), out, 0.5); break;
          case 4: {
            const double depth = -0.5 * u(rng) - 0.01;
            const auto [nx, ny] = two(0.4);
            beyond = inFrustum(f, nx, ny, depth);
            break;
          }
          default: {
            const double depth = 1.01 + 0.5 * u(rng);
            const auto [nx, ny] = two(0.4);
            beyond = inFrustum(f, nx, ny, depth);
            break;
          }
        }
        const glm::dvec3 third = inside();
        const glm::dvec3 second = k % 2 ? inside() : beyond + glm::dvec3(0.3 * (u(rng) - 0.5), 0.3, 0);
        add(beyond, second, third);
      }
  });
}

Scene clipPlanePairs() {
  // Triangles over the frustum's corners and edges: beyond two or three planes at once.
  return eyeSpaceCase(400, 300, 72, [](std::mt19937& rng, const Frustum& f, auto& add) {
    std::uniform_real_distribution<double> u(0, 1);
    for (int k = 0; k < 80; ++k) {
      const double sx = k % 2 ? 1 : -1, sy = (k / 2) % 2 ? 1 : -1;
      const double depth = (k / 4) % 3 == 0 ? -0.3 * u(rng) : (k / 4) % 3 == 1 ? 1.2 + 0.3 * u(rng) : 0.5;
      const double cy = sy * (1.1 + 0.4 * u(rng));
      const double cx = sx * (1.1 + 0.4 * u(rng));
      const glm::dvec3 corner = inFrustum(f, cx, cy, depth);
      const double z3 = 0.2 + 0.6 * u(rng);
      const double y3 = 0.8 * sy * u(rng);
      const double z2 = 0.2 + 0.6 * u(rng);
      const double x2 = 0.8 * sx * u(rng);
      add(corner, inFrustum(f, x2, -0.3 * sy, z2), inFrustum(f, -0.3 * sx, y3, z3));
    }
  });
}

Scene clipThroughTheEye() {
  // Vertices behind the observer (w < 0), at its depth (w = 0), and triangles that span it:
  // only the near plane's cut makes them right.
  return eyeSpaceCase(320, 240, 73, [](std::mt19937& rng, const Frustum& f, auto& add) {
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < 60; ++k) {
      const double bz = k % 3 == 0 ? 0.0 : 4 * std::abs(u(rng)) + 0.1;
      const double by = 3 * u(rng);
      const double bx = 3 * u(rng);
      const glm::dvec3 behind(bx, by, bz);
      auto point = [&](double depth, double spread) {  // depth, then y, then x, as gcc drew them
        const double z = depth + spread * u(rng);
        const double y = 0.7 * u(rng);
        const double x = 0.7 * u(rng);
        return inFrustum(f, x, y, z);
      };
      const glm::dvec3 third = point(0.5, 0.2);
      const glm::dvec3 second = point(0.3, 0.2);
      add(behind, second, third);
    }
    // Spanning the observer: from far behind to far in front, wide.
    add({-20, -1, 30}, {20, -1, 30}, {0, 1, -11});
    add({-1, -20, 20}, {-1, 20, 20}, {1, 0, -10});
  });
}

Scene clipHugeTriangles() {
  // Triangles 1e2 to 1e6 times the frustum's size, each in a tilted plane through a point
  // inside the frustum (so they cut each other in view), reaching past every side plane and
  // behind the observer.
  return eyeSpaceCase(400, 300, 74, [](std::mt19937& rng, const Frustum& f, auto& add) {
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < 30; ++k) {
      const double size = k < 10 ? 1e2 : k < 20 ? 1e4 : 1e6;
      const double cz = 0.5 + 0.3 * u(rng);
      const double cy = 0.6 * u(rng);
      const double cx = 0.6 * u(rng);
      const glm::dvec3 centre = inFrustum(f, cx, cy, cz);
      const double nz = 1.5 + 0.5 * u(rng);
      const double ny = u(rng);
      const double nx = u(rng);
      const glm::dvec3 normal = glm::normalize(glm::dvec3(nx, ny, nz));
      const glm::dvec3 t1 = glm::normalize(glm::cross(normal, glm::dvec3(0, 1, 0)));
      const glm::dvec3 t2 = glm::cross(normal, t1);
      const double a = 3.14159 * u(rng);
      auto corner = [&](double theta) { return centre + size * (std::cos(theta) * t1 + std::sin(theta) * t2); };
      add(corner(a), corner(a + 2.1), corner(a + 4.2));
    }
  });
}

Scene clipNearSlivers() {
  // Thin triangles lying along the near plane, just in front of and behind it.
  return eyeSpaceCase(400, 300, 75, [](std::mt19937& rng, const Frustum& f, auto& add) {
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < 60; ++k) {
      const double d = 1e-3 * u(rng);
      auto point = [&](double depth) {  // y, then x, as gcc drew them
        const double y = 0.9 * u(rng);
        const double x = 0.9 * u(rng);
        return inFrustum(f, x, y, depth);
      };
      const glm::dvec3 a = point(d), b = point(-d);
      const double depth = 0.02 * std::abs(u(rng));
      add(a, b, point(depth));
    }
  });
}


struct Pattern {
  const char* name;
  const char* description;
  Scene (*make)();
};

const Pattern kPatterns[] = {
    {"tiny-edge-pairs", "window space, 160x120: pairs of sub-pixel triangles sharing an edge through a pixel centre", [] { return tinyEdgePairs(); }},
    {"vertex-fans", "window space, 200x150: fans of 5-10 triangles around vertices on pixel centres", [] { return vertexFans(); }},
    {"jittered-grid", "window space, 320x240: a closed 24x24 grid with vertices on the half-pixel lattice", [] { return jitteredGrid(320, 240, 24, 13); }},
    {"jittered-grid-wide", "window space, 1024x768: the same, 60x60", [] { return jitteredGrid(1024, 768, 60, 15); }},
    {"strips", "window space, 256x192: triangle strips 1 to 5 pixels tall through pixel centres", [] { return strips(); }},
    {"slivers", "window space, 400x300: long slivers under a pixel wide in every direction", [] { return slivers(); }},
    {"zero-area-3d", "window space, 128x128: points, repeated vertices and collinear triangles among real ones", [] { return zeroArea3d(); }},
    {"subpixel", "window space, 100x100: triangles below a sub-pixel and under a pixel", [] { return subpixel(); }},
    {"clip-space-planes", "clip space, 256x256: vertices on, 1e-6 and 1e-3 inside and outside each plane, and straddling", [] { return onPlanesClip(); }},
    {"interpenetrating", "window space, 300x300: 200 large triangles crossing each other in depth", [] { return interpenetrating(); }},
    {"coplanar-ties", "window space, 200x200: each triangle twice, and overlapping nearly coplanar ones", [] { return coplanarTies(); }},
    {"near-far", "window space, 320x200: triangles within 1e-4 of window depth 0 and 1", [] { return nearFar(); }},
    {"edge-on", "world space, for d1 5 at 300x200: triangles in planes through the observer, and nearly so", [] { return edgeOn(); }},
    {"tiny-d2", "world space, for d1 5, d2 0.01: a slab of triangles 0.008 thick", [] { return tinyD2(); }},
    {"perspective-planes", "eye space of d1 6, d2 6, fov 50 at 500x375: vertices on and near the six planes", [] { return perspectivePlanes(); }},
    {"clip-single-planes", "eye space of d1 6, d2 6, fov 50 at 400x300: triangles crossing one plane each", [] { return clipSinglePlanes(); }},
    {"clip-plane-pairs", "eye space, 400x300: triangles over the frustum's corners and edges", [] { return clipPlanePairs(); }},
    {"clip-through-the-eye", "eye space, 320x240: vertices behind the observer and at its depth", [] { return clipThroughTheEye(); }},
    {"clip-huge-triangles", "eye space, 400x300: triangles 1e2 to 1e6 times the frustum's size", [] { return clipHugeTriangles(); }},
    {"clip-near-slivers", "eye space, 400x300: thin triangles along the near plane", [] { return clipNearSlivers(); }},
};

}  // namespace

std::vector<PatternInfo> conformancePatterns() {
  std::vector<PatternInfo> out;
  for (const Pattern& p : kPatterns) out.push_back({p.name, p.description});
  return out;
}

Scene makePattern(std::string_view spec) {
  const std::string_view name = spec.substr(spec.find(':') + 1);
  for (const Pattern& p : kPatterns)
    if (name == p.name) return p.make();
  std::string known;
  for (const Pattern& p : kPatterns) known += (known.empty() ? "" : ", ") + std::string(p.name);
  throw GeneratorError(std::string(spec) + ": no such pattern (patterns: " + known + ")");
}

void registerConformancePatterns() {
  static std::once_flag once;
  std::call_once(once, [] {
  registerSceneGenerator("pattern:", [](std::string_view spec, std::uint64_t maxTriangles) {
    Scene s = makePattern(spec);
    const std::uint64_t n = std::get<PolySet>(s.objects[0].shape).polygonCount();
    if (n > maxTriangles)
      throw GeneratorError(std::string(spec) + ": makes " + std::to_string(n) + " triangles, more than the " +
                           std::to_string(maxTriangles) + " allowed (--max-triangles)");
    return s;
  });
  });
}

}  // namespace zbuf
