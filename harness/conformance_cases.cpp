// The conformance cases. See conformance_cases.h. Cases in window coordinates use identity
// matrices (world = clip = NDC with w = 1), so vertices land exactly where the case puts
// them: on pixel centres, on the 1/256 lattice, on the frustum planes.
#include "harness/conformance_cases.h"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "renderer/scene/assimp_mesh.h"
#include "renderer/scene/composer.h"
#include "renderer/scene/generators.h"
#include "renderer/scene/triangulate.h"
#include "renderer/view/view.h"

namespace zbuf {
namespace {

// Triangles placed in GL window coordinates (y up) of a width x height canvas.
struct WindowCase {
  int width, height;
  TriangleSoup soup;
  void add(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, double za = 0.5, double zb = 0.5, double zc = 0.5) {
    soup.add(ndc(a, za), ndc(b, zb), ndc(c, zc), 0);
  }
  glm::vec3 ndc(glm::dvec2 p, double z) const {
    return glm::vec3(float(2 * p.x / width - 1), float(2 * p.y / height - 1), float(2 * z - 1));
  }
};

ConformanceCase fromWindow(WindowCase w) {
  ConformanceCase c;
  c.job.width = w.width;
  c.job.height = w.height;
  c.soup = std::move(w.soup);
  return c;
}

ConformanceCase fromView(TriangleSoup soup, const ViewParams& view, const std::optional<Camera>& camera = {}) {
  ConformanceCase c;
  const ViewMatrices m = makeViewMatrices(view, camera);
  c.job = RenderJob{view.width, view.height, m.eyeFromWorld, m.clipFromEye, DepthFormat::Z24};
  c.soup = std::move(soup);
  c.view = view;
  c.camera = camera;
  return c;
}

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

ConformanceCase tinyEdgePairs() {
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
  return fromWindow(std::move(w));
}

ConformanceCase vertexFans() {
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
  return fromWindow(std::move(w));
}

ConformanceCase jitteredGrid(int width, int height, int n, unsigned seed) {
  WindowCase w{width, height, {}};
  std::mt19937 rng(seed);
  const double x0 = 3.25, y0 = 2.75, sx = (width - 6.5) / n, sy = (height - 5.5) / n;
  std::vector<glm::dvec2> v((n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      glm::dvec2 p(x0 + i * sx, y0 + j * sy);
      if (i > 0 && i < n && j > 0 && j < n)
        p = glm::round(p * 2.0) / 2.0 + glm::dvec2(int(rng() % 3) - 1, int(rng() % 3) - 1) * 0.5;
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
  return fromWindow(std::move(w));
}

ConformanceCase strips() {
  WindowCase w{256, 192, {}};
  for (int s = 0; s < 12; ++s) {
    const double y = 6.5 + s * 15, h = 1 + s % 5;  // strips through pixel centres, 1 to 5 px tall
    for (int k = 0; k < 40; ++k) {
      const glm::dvec2 a(4.5 + k * 6, y), b(4.5 + (k + 1) * 6, y), c(4.5 + k * 6 + 3, y + h),
          d(4.5 + (k + 1) * 6 + 3, y + h);
      w.add(a, b, c), w.add(b, d, c);
    }
  }
  return fromWindow(std::move(w));
}

ConformanceCase slivers() {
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
  return fromWindow(std::move(w));
}

ConformanceCase perspectiveMesh() {
  ViewParams v;
  v.width = 1024, v.height = 768, v.rx = 23, v.ry = -31, v.fov = 35;
  return fromView(triangulate(generateScene("sphere:96x48")), v);
}

ConformanceCase zeroArea3d() {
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
  return fromWindow(std::move(w));
}

ConformanceCase edgeOn() {
  // Triangles in planes through the observer project onto lines; nearly edge-on ones to
  // slivers. The observer is at world z = d1 = 5 (no rotation).
  TriangleSoup soup;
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
  ViewParams v;
  v.width = 300, v.height = 200;
  return fromView(std::move(soup), v);
}

ConformanceCase subpixel() {
  WindowCase w{100, 100, {}};
  std::mt19937 rng(23);
  for (int k = 0; k < 600; ++k) {
    const glm::dvec2 a = latticePair(rng, 2, 98, 2, 98);
    const double s = k % 2 ? 1.0 / 1024 : 0.3 + double(rng() % 60) / 100;  // below a sub-pixel, or under a pixel
    w.add(a, a + glm::dvec2(s, 0), a + glm::dvec2(0, s));
  }
  return fromWindow(std::move(w));
}

ConformanceCase onPlanesClip() {
  // Identity matrices: the frustum planes are x, y, z = -1 and +1. Each triangle has one
  // vertex on, just inside or just outside one plane.
  ConformanceCase c;
  c.job.width = 256, c.job.height = 256;
  const float steps[] = {0.0f, 1e-6f, -1e-6f, 1e-3f, -1e-3f, 0.25f};
  int k = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (float side : {-1.0f, 1.0f})
      for (float s : steps) {
        const float u = -0.8f + 0.09f * float(k % 18), vv = -0.8f + 0.3f * float(k / 18);
        glm::vec3 a(u, vv, 0.1f), b(u + 0.08f, vv, 0.1f), p(u + 0.04f, vv + 0.2f, -0.1f);
        p[axis] = side * (1.0f - s);
        if (axis == 0 && side > 0) b.x = std::min(b.x, 0.9f);
        c.soup.add(a, b, p, 0);
        c.soup.add(b, a, p - glm::vec3(0, 0, 0.05f), 0);  // its back, drawn too
        ++k;
      }
  // Triangles straddling the planes (discarded whole in mode discard).
  c.soup.add({-1.5f, -0.2f, 0}, {0.2f, -0.2f, 0}, {0, 0.3f, 0}, 0);
  c.soup.add({-0.2f, 0.9f, 0}, {0.2f, 0.9f, 0}, {0, 1.2f, 0}, 0);
  c.soup.add({-0.3f, -0.3f, -2}, {0.3f, -0.3f, 0}, {0, 0.3f, 0}, 0);
  return c;
}

ConformanceCase perspectivePlanes() {
  // Vertices placed on the six planes of a perspective frustum in eye space, then taken
  // back to world space; and triangles reaching behind the observer.
  ViewParams v;
  v.width = 500, v.height = 375, v.d1 = 6, v.d2 = 6, v.fov = 50;
  const ViewMatrices m = makeViewMatrices(v, std::nullopt);
  const glm::dmat4 worldFromEye = glm::inverse(m.eyeFromWorld);
  const Frustum& f = m.frustum;
  TriangleSoup soup;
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
  return fromView(std::move(soup), v);
}

ConformanceCase interpenetrating() {
  WindowCase w{300, 300, {}};
  std::mt19937 rng(31);
  for (int k = 0; k < 200; ++k) {
    const glm::dvec2 c = latticePair(rng, 30, 270, 30, 270);
    auto corner = [&] { return c + latticePair(rng, -30, 30, -30, 30); };
    const double z0 = double(rng() % 1000) / 1000;
    w.add(corner(), corner(), corner(), z0, 1 - z0, 0.5);
  }
  return fromWindow(std::move(w));
}

ConformanceCase coplanarTies() {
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
  return fromWindow(std::move(w));
}

ConformanceCase nearFar() {
  WindowCase w{320, 200, {}};
  std::mt19937 rng(33);
  for (int k = 0; k < 300; ++k) {
    const glm::dvec2 a = latticePair(rng, 2, 300, 2, 180);
    const double s = lattice(rng, 4, 20);
    const double z = k % 2 ? 1e-6 * double(rng() % 100) + 1e-7 : 1 - 1e-6 * double(rng() % 100) - 1e-7;
    w.add(a, a + glm::dvec2(s, 0), a + glm::dvec2(0, s), z, z, z);
  }
  return fromWindow(std::move(w));
}

ConformanceCase tinyD2() {
  ViewParams v;
  v.width = 300, v.height = 225, v.d1 = 5, v.d2 = 0.01;
  TriangleSoup soup;
  std::mt19937 rng(34);
  for (int k = 0; k < 500; ++k) {
    const glm::vec3 c = latticePoint(rng, -1.2, 1.2, -0.9, 0.9, -0.004, 0.004);
    soup.add(c, c + glm::vec3(0.2f, 0.02f, 0.001f), c + glm::vec3(0.05f, 0.2f, -0.001f), 0);
  }
  return fromView(std::move(soup), v);
}

ConformanceCase largeD1() {
  ViewParams v;
  v.width = 400, v.height = 300, v.d1 = 1000, v.d2 = 10, v.fov = 0.2;
  TriangleSoup soup = triangulate(generateScene("random:3000:seed=35:size=0.3"));
  return fromView(std::move(soup), v);
}

ConformanceCase randomSoup(const std::string& spec, int width, int height, double rx, double ry) {
  ViewParams v;
  v.width = width, v.height = height, v.rx = rx, v.ry = ry;
  return fromView(triangulate(generateScene(spec)), v);
}

ConformanceCase example(const CaseContext& ctx) {
  const std::string dir = ctx.sourceDir + "/examples/";
  Scene scene = readComposerFile(dir + "table.sc").scene;
  scene.camera = readComposerFile(dir + "table.cam").scene.camera;
  TriangleSoup soup = triangulate(scene);
  ViewParams v;
  v.width = 640, v.height = 480;
  v = viewForCamera(*scene.camera, soup.bounds, v);
  return fromView(std::move(soup), v, scene.camera);
}

// A real mesh from Debian's assimp-testmodels, seen from a camera placed in front of its
// bounding sphere (three radii away, 40 degrees), turned by ry.
ConformanceCase assimpModel(const std::string& path, double ry) {
  if (!std::filesystem::exists(path)) throw std::runtime_error(path + ": missing (is assimp-testmodels installed?)");
  TriangleSoup soup = triangulate(loadAssimpScene(path));
  const glm::dvec3 c = (soup.bounds.lo + soup.bounds.hi) * 0.5;
  const double rho = glm::length(soup.bounds.hi - soup.bounds.lo) * 0.5;
  Camera cam;
  cam.position = glm::vec3(c + glm::dvec3(0, 0, 3 * rho));
  cam.viewDirection = {0, 0, -1};
  cam.orthoUp = {0, 1, 0};
  cam.focalDistance = float(3 * rho);
  cam.verticalFov = float(40 * std::numbers::pi / 180);
  ViewParams v;
  v.width = 480, v.height = 360;
  v = viewForCamera(cam, soup.bounds, v);
  v.ry = ry;
  return fromView(std::move(soup), v, cam);
}

ConformanceCase supersampled(int samples, int width, int height) {
  ViewParams v;
  v.width = width, v.height = height, v.rx = 25, v.ry = -15;
  ConformanceCase c = fromView(triangulate(generateScene("random:1500:seed=51:size=0.2")), v);
  c.samples = samples;
  c.passes = samplePasses(v, std::nullopt, samples, DepthFormat::Z24);
  return c;
}

// A parallel projection of contract section 2b: the same sliders, P = glOrtho's matrix (times
// the oblique shear) and the orientation Q; `samples` passes when more than one.
ConformanceCase projected(TriangleSoup soup, ViewParams v, const std::optional<Camera>& camera, int samples = 1) {
  ConformanceCase c = fromView(std::move(soup), v, camera);
  if (samples > 1) {
    c.samples = samples;
    c.passes = samplePasses(v, camera, samples, DepthFormat::Z24);
  }
  return c;
}

ConformanceCase projectedExample(const CaseContext& ctx, const ProjectionParams& q, int samples = 1) {
  ConformanceCase c = example(ctx);
  ViewParams v = *c.view;
  v.width = 480, v.height = 360;
  v.projection = q;
  return projected(std::move(c.soup), v, c.camera, samples);
}

ConformanceCase projectedScene(const std::string& spec, int w, int h, const ProjectionParams& q, double rx, double ry,
                               int samples = 1) {
  ViewParams v;
  v.width = w, v.height = h, v.rx = rx, v.ry = ry;
  v.projection = q;
  return projected(triangulate(generateScene(spec)), v, std::nullopt, samples);
}

ProjectionParams parallel(Projection kind, const char* axonometric = "isometric", const char* oblique = "cavalier",
                          ObliqueFace face = ObliqueFace::XY) {
  ProjectionParams q;
  q.kind = kind;
  parseAxonometric(axonometric, q);
  parseOblique(oblique, q);
  q.face = face;
  return q;
}

struct Entry {
  CaseInfo info;
  std::function<ConformanceCase(const CaseContext&)> make;
};

// Mode clip (contract 4.3): the case's job and passes clip as OpenGL does.
ConformanceCase clipped(ConformanceCase c) {
  c.job.frustumMode = FrustumMode::Clip;
  for (RenderJob& p : c.passes) p.frustumMode = FrustumMode::Clip;
  return c;
}

// Triangles built in eye space around a perspective frustum (d1 = 6, d2 = 6, fov 50) and
// taken back to world space. `make(rng, frustum, add)` adds them with eye-space vertices.
template <typename Make>
ConformanceCase eyeSpaceCase(int w, int h, unsigned seed, Make&& make) {
  ViewParams v;
  v.width = w, v.height = h, v.d1 = 6, v.d2 = 6, v.fov = 50;
  const ViewMatrices m = makeViewMatrices(v, std::nullopt);
  const glm::dmat4 worldFromEye = glm::inverse(m.eyeFromWorld);
  TriangleSoup soup;
  auto add = [&](glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    auto world = [&](glm::dvec3 e) { return glm::vec3(worldFromEye * glm::dvec4(e, 1)); };
    // Both windings, so that whichever way a piece faces, one of the two is drawn.
    soup.add(world(a), world(b), world(c), 0);
    soup.add(world(a), world(c), world(b), 0);
  };
  std::mt19937 rng(seed);
  make(rng, m.frustum, add);
  return clipped(fromView(std::move(soup), v));
}

// A point at depth fraction u (0 near, 1 far) and NDC position (nx, ny) of the frustum.
glm::dvec3 inFrustum(const Frustum& f, double nx, double ny, double u) {
  const double z = f.zNear + (f.zFar - f.zNear) * u;
  return {nx * f.right * z / f.zNear, ny * f.top * z / f.zNear, -z};
}

ConformanceCase clipSinglePlanes() {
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

ConformanceCase clipPlanePairs() {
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

ConformanceCase clipThroughTheEye() {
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

ConformanceCase clipHugeTriangles() {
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

ConformanceCase clipNearSlivers() {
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

// A random soup with the observer inside it: d1 smaller than the soup's radius.
ConformanceCase clipInside(const std::string& spec, int w, int h, double d1, double d2, double fov, int samples = 1,
                           Projection projection = Projection::Perspective) {
  ViewParams v;
  v.width = w, v.height = h, v.d1 = d1, v.d2 = d2, v.fov = fov, v.ry = 20, v.rx = -10;
  v.projection.kind = projection;
  ConformanceCase c = fromView(triangulate(generateScene(spec)), v);
  if (samples > 1) {
    c.samples = samples;
    c.passes = samplePasses(v, std::nullopt, samples, DepthFormat::Z24);
  }
  return clipped(std::move(c));
}

std::vector<Entry> clipEntries() {
  return {
      {{"clip/single-planes", "clip", "per frustum plane, triangles crossing it alone (one or two vertices beyond), both windings, 400x300"}, [](auto&) { return clipSinglePlanes(); }},
      {{"clip/plane-pairs", "clip", "triangles over the frustum's corners and edges, beyond two or three planes, 400x300"}, [](auto&) { return clipPlanePairs(); }},
      {{"clip/through-the-eye", "clip", "vertices behind the observer and at its depth (w <= 0), triangles spanning it, 320x240"}, [](auto&) { return clipThroughTheEye(); }},
      {{"clip/huge-triangles", "clip", "triangles 1e2 to 1e6 times the frustum's size, crossing every side plane, 400x300"}, [](auto&) { return clipHugeTriangles(); }},
      {{"clip/near-slivers", "clip", "thin triangles along the near plane, within 1e-3 of it, 400x300"}, [](auto&) { return clipNearSlivers(); }},
      {{"clip/observer-inside-random", "clip", "W1's scene (random:10000:size=0.1) with the observer inside it: d1 0.6, d2 1.1, fov 90, 300x300"}, [](auto&) { return clipInside("random:10000:seed=1:size=0.1", 300, 300, 0.6, 1.1, 90); }},
      {{"clip/observer-inside-large", "clip", "random:3000:size=0.5 around the observer, d1 1.2, d2 2, fov 70, 640x480"}, [](auto&) { return clipInside("random:3000:seed=7:size=0.5", 640, 480, 1.2, 2, 70); }},
      {{"clip/observer-inside-4-samples", "clip", "the same at 320x240 with 4 samples: every pass clips with its own projection"}, [](auto&) { return clipInside("random:3000:seed=7:size=0.5", 320, 240, 1.2, 2, 70, 4); }},
      {{"clip/random-10000", "clip", "scale/random-10000 in mode clip (nothing crosses: the same as discard)"}, [](auto&) { return clipped(randomSoup("random:10000:seed=1", 300, 300, 0, 0)); }},
      {{"clip/orthographic-crossing", "clip", "random:3000:size=0.5, orthographic, a thin slab (d1 0.2, d2 0.6) that cuts most triangles, 400x300"}, [](auto&) { return clipInside("random:3000:seed=8:size=0.5", 400, 300, 0.2, 0.6, 60, 1, Projection::Orthographic); }},
      {{"clip/isometric-crossing", "clip", "random:3000:size=0.5, isometric, the same thin slab, 400x300"}, [](auto&) { return clipInside("random:3000:seed=8:size=0.5", 400, 300, 0.2, 0.6, 60, 1, Projection::Axonometric); }},
      {{"clip/example-observer-inside", "clip", "examples/table.sc through its camera, moved 6 units forward so the observer is inside the cube (tz 6), fov 80, 640x480"},
       [](const CaseContext& ctx) {
         ConformanceCase e = example(ctx);
         ViewParams v = *e.view;
         v.tz = 6, v.fov = 80;
         return clipped(fromView(std::move(e.soup), v, e.camera));
       }},
      {{"clip/oblique-crossing-4-samples", "clip", "the same in cavalier oblique with 4 samples, 320x240"}, [](auto&) { return clipInside("random:3000:seed=8:size=0.5", 320, 240, 0.2, 0.6, 60, 4, Projection::Oblique); }},
  };
}

std::vector<Entry> projectionEntries() {
  using P = Projection;
  return {
      {{"projection/orthographic-example", "projection", "examples/table.sc through its camera, orthographic (the frustum's cross-section at the centre plane), 480x360"},
       [](const CaseContext& ctx) { return projectedExample(ctx, parallel(P::Orthographic)); }},
      {{"projection/isometric-sphere", "projection", "sphere:48x24, isometric (Rx(35.26) Ry(45)), 400x300"},
       [](auto&) { return projectedScene("sphere:48x24", 400, 300, parallel(P::Axonometric), 0, 0); }},
      {{"projection/trimetric-random", "projection", "random:3000:size=0.2, trimetric:20,-30, turned rx 10 ry 25, 400x300"},
       [](auto&) { return projectedScene("random:3000:seed=61:size=0.2", 400, 300, parallel(P::Axonometric, "trimetric:20,-30"), 10, 25); }},
      {{"projection/cavalier-example", "projection", "examples/table.sc through its camera, oblique cavalier (L = 1, 45 degrees), 480x360"},
       [](const CaseContext& ctx) { return projectedExample(ctx, parallel(P::Oblique)); }},
      {{"projection/cabinet-zy-example", "projection", "examples/table.sc, oblique cabinet (L = 1/2) with the zy face parallel to the picture, 480x360"},
       [](const CaseContext& ctx) { return projectedExample(ctx, parallel(P::Oblique, "isometric", "cabinet", ObliqueFace::ZY)); }},
      {{"projection/oblique-xz-4-samples", "projection", "random:1500:size=0.2, oblique 0.7,30 with the xz face, 4 samples, 320x240"},
       [](auto&) { return projectedScene("random:1500:seed=62:size=0.2", 320, 240, parallel(P::Oblique, "isometric", "0.7,30", ObliqueFace::XZ), 0, 0, 4); }},
      {{"projection/isometric-8-samples", "projection", "examples/table.sc, isometric, 8 samples, 480x360"},
       [](const CaseContext& ctx) { return projectedExample(ctx, parallel(P::Axonometric), 8); }},
      {{"projection/orthographic-behind-observer", "projection", "d1 = 1, d2 = 4: a parallel volume from 1 behind the observer to 3 in front, random:2000:size=0.2, 300x300"},
       [](auto&) {
         ViewParams v;
         v.width = 300, v.height = 300, v.d1 = 1, v.d2 = 4, v.fov = 90, v.ry = 30;
         v.projection = parallel(P::Orthographic);
         return projected(triangulate(generateScene("random:2000:seed=63:size=0.2")), v, std::nullopt);
       }},
  };
}

std::vector<Entry> supersamplingEntries() {
  std::vector<Entry> out;
  for (const int n : {2, 4, 8, 15, 66})
    for (const std::pair<int, int>& canvas : {std::pair{160, 120}, std::pair{320, 240}}) {
      const int w = canvas.first, h = canvas.second;  // plain ints: clang 14 cannot capture bindings
      const std::string size = std::to_string(w) + "x" + std::to_string(h);
      out.push_back({{"supersampling/" + std::to_string(n) + "-samples-" + size, "supersampling",
                      std::to_string(n) + " jittered passes (Red Book table), random:1500:size=0.2, " + size},
                     [n, w, h](const CaseContext&) { return supersampled(n, w, h); }});
    }
  return out;
}

const std::vector<Entry>& registry() {
  static const std::vector<Entry> entries = [] {
    std::vector<Entry> all = {
      {{"fill/tiny-edge-pairs", "fill", "pairs of sub-pixel triangles sharing an edge through a pixel centre, 8 compass and random directions, 160x120"}, [](auto&) { return tinyEdgePairs(); }},
      {{"fill/vertex-fans", "fill", "fans of 5-10 triangles around vertices on pixel centres, 200x150"}, [](auto&) { return vertexFans(); }},
      {{"fill/jittered-grid", "fill", "a closed grid with vertices on the half-pixel lattice, 320x240"}, [](auto&) { return jitteredGrid(320, 240, 24, 13); }},
      {{"fill/jittered-grid-wide", "fill", "the same at 1024x768"}, [](auto&) { return jitteredGrid(1024, 768, 60, 15); }},
      {{"fill/strips", "fill", "triangle strips 1 to 5 pixels tall through pixel centres, 256x192"}, [](auto&) { return strips(); }},
      {{"fill/slivers", "fill", "long slivers under a pixel wide in every direction, 400x300"}, [](auto&) { return slivers(); }},
      {{"fill/perspective-sphere", "fill", "a 96x48 sphere in perspective, shared edges everywhere, 1024x768"}, [](auto&) { return perspectiveMesh(); }},
      {{"degenerate/zero-area-3d", "degenerate", "points, repeated vertices and collinear triangles among real ones, 128x128"}, [](auto&) { return zeroArea3d(); }},
      {{"degenerate/edge-on", "degenerate", "triangles in planes through the observer, and nearly so, 300x200"}, [](auto&) { return edgeOn(); }},
      {{"degenerate/subpixel", "degenerate", "triangles below a sub-pixel and under a pixel, 100x100"}, [](auto&) { return subpixel(); }},
      {{"frustum/clip-space-planes", "frustum", "vertices on, 1e-6 and 1e-3 inside and outside each of the six planes, and straddling, 256x256"}, [](auto&) { return onPlanesClip(); }},
      {{"frustum/perspective-planes", "frustum", "vertices on and near the six planes of a perspective frustum, behind and beside the observer, 500x375"}, [](auto&) { return perspectivePlanes(); }},
      {{"depth/interpenetrating", "depth", "200 large triangles crossing each other in depth, 300x300"}, [](auto&) { return interpenetrating(); }},
      {{"depth/coplanar-ties", "depth", "each triangle drawn twice, and overlapping nearly coplanar ones, 200x200"}, [](auto&) { return coplanarTies(); }},
      {{"depth/near-far", "depth", "triangles within 1e-4 of window depth 0 and 1, 320x200"}, [](auto&) { return nearFar(); }},
      {{"depth/tiny-d2", "depth", "d2 = 0.01: a slab of triangles in a thin frustum, 300x225"}, [](auto&) { return tinyD2(); }},
      {{"depth/large-d1", "depth", "d1 = 1000, fov 0.2 degrees, 400x300"}, [](auto&) { return largeD1(); }},
      {{"scale/random-10000", "scale", "random:10000 at 300x300, the handout's case"}, [](auto&) { return randomSoup("random:10000:seed=1", 300, 300, 0, 0); }},
      {{"scale/random-100000", "scale", "random:100000:size=0.03 at 1024x768"}, [](auto&) { return randomSoup("random:100000:seed=2:size=0.03", 1024, 768, 10, 20); }},
      {{"scale/sphere", "scale", "sphere:64x32 at 640x480"}, [](auto&) { return randomSoup("sphere:64x32", 640, 480, 30, 20); }},
      {{"scale/example", "scale", "examples/table.sc through examples/table.cam, 640x480"}, [](const CaseContext& ctx) { return example(ctx); }},
      {{"scale/assimp-wuson", "scale", "assimp-testmodels PLY/Wuson.ply (3732 triangles), 480x360"}, [](auto&) { return assimpModel("/usr/share/assimp/models/PLY/Wuson.ply", 35); }},
      {{"scale/assimp-spider", "scale", "assimp-testmodels OBJ/spider.obj (1368 triangles), 480x360"}, [](auto&) { return assimpModel("/usr/share/assimp/models/OBJ/spider.obj", -60); }},
    };
    for (Entry& e : supersamplingEntries()) all.push_back(std::move(e));
    for (Entry& e : projectionEntries()) all.push_back(std::move(e));
    for (Entry& e : clipEntries()) all.push_back(std::move(e));
    return all;
  }();
  return entries;
}

}  // namespace

const std::vector<CaseInfo>& conformanceCases() {
  static const std::vector<CaseInfo> infos = [] {
    std::vector<CaseInfo> out;
    for (const Entry& e : registry()) out.push_back(e.info);
    return out;
  }();
  return infos;
}

ConformanceCase makeCase(const std::string& name, const CaseContext& context) {
  for (const Entry& e : registry())
    if (e.info.name == name) {
      ConformanceCase c = e.make(context);
      c.name = e.info.name;
      c.family = e.info.family;
      c.description = e.info.description;
      return c;
    }
  throw std::runtime_error("no conformance case named '" + name + "'");
}

bool globMatch(const std::string& p, const std::string& t) {
  std::size_t pi = 0, ti = 0, star = std::string::npos, mark = 0;
  while (ti < t.size()) {
    if (pi < p.size() && (p[pi] == '?' || p[pi] == t[ti])) {
      ++pi, ++ti;
    } else if (pi < p.size() && p[pi] == '*') {
      star = pi++, mark = ti;
    } else if (star != std::string::npos) {
      pi = star + 1, ti = ++mark;
    } else {
      return false;
    }
  }
  while (pi < p.size() && p[pi] == '*') ++pi;
  return pi == p.size();
}

}  // namespace zbuf
