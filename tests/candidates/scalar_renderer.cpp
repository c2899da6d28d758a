// A second, independent renderer, written from the contract (../shared/contract.md, the
// README's defaults, docs/triangle-order.md, docs/blur.md, docs/animation.md) and not from
// zbuf's code, to judge the judge:
// `zbuf conform --candidate scalar-renderer` must pass it, and each `--bug NAME` (a classic
// student bug) must fail the cases it should. In: zbuf render's command line (a Composer
// ASCII scene, a .cam, the view options, --colors id, -o PNG, --depth EXR); out: the PNG of
// triangle ids and the depth EXR. Plain scalar code, double precision where the contract
// leaves the choice (the depth plane, the sample offsets, the sphere), float32 where it says
// float32 (clip coordinates, the clipper, the divide and viewport).
//
// Depth of field, --motion and keyframe files (--keys, --frame, --shutter) are drawn as
// docs/blur.md and docs/animation.md say, with lens points and pass times of its own (the
// judge asks a candidate's average only where it does not depend on them).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

namespace {

struct Unsupported : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The bugs a copy of this renderer may carry, one at a time.
enum class Bug { None, Gaps, LessEqual, ShiftedId, NoCulling, KeepOnPlane, OtherFillRule, NoSnapping };

struct Options {
  std::string scene, camera, output, depth;
  int width = 0, height = 0, samples = 1;
  std::optional<double> d1, d2, fov;
  double rx = 0, ry = 0, rz = 0, tx = 0, ty = 0, tz = 0;
  std::string projection = "perspective", frustum = "discard", axonometric = "isometric", oblique = "cavalier",
              face = "xy";
  int sphereSlices = 32, sphereStacks = 16;
  double aperture = 0, focus = 1, frame = 0;  // --dof APERTURE,FOCUS; --frame
  std::optional<double> shutter;               // --shutter (default 1 with --motion, else 0)
  std::string keys;                            // --keys FILE
  std::vector<std::string> motion;              // --motion TARGET[:move=..][:spin=..][:about=..]
  Bug bug = Bug::None;
};

Options parseArguments(int argc, char** argv) {
  Options o;
  static const std::map<std::string, Bug> bugs{{"gaps", Bug::Gaps},           {"lequal", Bug::LessEqual},
                                               {"shifted-id", Bug::ShiftedId}, {"no-culling", Bug::NoCulling},
                                               {"keep-on-plane", Bug::KeepOnPlane},
                                               {"other-fill-rule", Bug::OtherFillRule},
                                               {"no-snapping", Bug::NoSnapping}};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(a + ": expected a value");
      return argv[++i];
    };
    if (a == "--bug") {
      const std::string b = value();
      if (!bugs.count(b)) throw std::runtime_error("--bug: no bug named " + b);
      o.bug = bugs.at(b);
    } else if (a == "--cam") o.camera = value();
    else if (a == "-o") o.output = value();
    else if (a == "--depth") o.depth = value();
    else if (a == "--size") {
      const std::string s = value();
      if (std::sscanf(s.c_str(), "%dx%d", &o.width, &o.height) != 2) throw std::runtime_error("--size " + s);
    } else if (a == "--samples") o.samples = std::stoi(value());
    else if (a == "--d1") o.d1 = std::stod(value());
    else if (a == "--d2") o.d2 = std::stod(value());
    else if (a == "--fov") o.fov = std::stod(value());
    else if (a == "--rx") o.rx = std::stod(value());
    else if (a == "--ry") o.ry = std::stod(value());
    else if (a == "--rz") o.rz = std::stod(value());
    else if (a == "--tx") o.tx = std::stod(value());
    else if (a == "--ty") o.ty = std::stod(value());
    else if (a == "--tz") o.tz = std::stod(value());
    else if (a == "--projection") o.projection = value();
    else if (a == "--axonometric") o.axonometric = value();
    else if (a == "--oblique") o.oblique = value();
    else if (a == "--face") o.face = value();
    else if (a == "--frustum") o.frustum = value();
    else if (a == "--sphere-res") {
      const std::string s = value();
      if (std::sscanf(s.c_str(), "%dx%d", &o.sphereSlices, &o.sphereStacks) != 2) throw std::runtime_error(s);
    } else if (a == "--colors") {
      if (value() != "id") throw Unsupported("--colors: only id");
    } else if (a == "--shading" || a == "--light") {
      (void)value();  // id colours are the same on every vertex: flat and unlit whatever these say
    } else if (a == "--dof") {
      const std::string d = value();
      if (std::sscanf(d.c_str(), "%lf,%lf", &o.aperture, &o.focus) != 2 || !(o.focus > 0)) throw std::runtime_error("--dof " + d);
    } else if (a == "--motion") {
      o.motion.push_back(value());
    } else if (a == "--shutter") {
      o.shutter = std::stod(value());
    } else if (a == "--keys") {
      o.keys = value();
    } else if (a == "--frame") {
      o.frame = std::stod(value());
    } else if (!a.empty() && a[0] == '-') {
      throw std::runtime_error("unknown option " + a);
    } else {
      o.scene = a;
    }
  }
  if (o.scene.empty() || o.output.empty() || o.width <= 0 || o.height <= 0) throw std::runtime_error("usage");
  return o;
}

// ---- The scene: Composer ASCII, read as tokens ----------------------------------------

struct Camera {
  glm::dvec3 position{0}, viewDirection{0, 0, -1}, orthoUp{0, 1, 0};
  double focalDistance = 1, verticalFov = 0.7;
};

struct Scene {
  std::vector<std::vector<glm::dvec3>> triangles;  // by index; dropped ones stay in place
  std::vector<std::size_t> objectOf;               // each triangle's object, in file order
  std::vector<long> polygonOf;                     // its polygon within the object (-1: a sphere's)
  std::vector<std::array<int, 3>> cornerOf;        // each corner's vertex within that polygon
  std::vector<std::string> objectNames;
  long polygonsInObject = 0;                       // while reading
  std::optional<Camera> camera;
};

std::vector<std::string> tokens(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file + ": cannot be read");
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  if (text.rfind("Composer format", 0) != 0 || text.find("ascii") > text.find('\n'))
    throw Unsupported(file + ": only Composer ASCII");
  std::vector<std::string> out;
  for (std::size_t i = text.find('\n'); i < text.size();) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == '{' || c == '}') {
      out.emplace_back(1, c), ++i;
    } else if (c == '"') {  // a name, its escapes read (\", \\, \xHH)
      std::string name = "\"";
      std::size_t j = i + 1;
      for (; j < text.size() && text[j] != '"'; ++j) {
        if (text[j] == '\\' && j + 1 < text.size() && (text[j + 1] == '"' || text[j + 1] == '\\')) name += text[++j];
        else if (text[j] == '\\' && j + 3 < text.size() && text[j + 1] == 'x')
          name += char(std::stoi(text.substr(j + 2, 2), nullptr, 16)), j += 3;
        else name += text[j];
      }
      out.push_back(name), i = j + 1;
    } else {
      std::size_t j = i;
      while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) && text[j] != '{' && text[j] != '}')
        ++j;
      out.push_back(text.substr(i, j - i)), i = j;
    }
  }
  return out;
}

// A sphere as docs/triangle-order.md lays it out: stacks from the +z pole, slices by longitude.
void addSphere(Scene& scene, const std::map<std::string, std::vector<double>>& f, int slices, int stacks) {
  auto v3 = [&](const char* k) { return glm::dvec3(f.at(k)[0], f.at(k)[1], f.at(k)[2]); };
  const glm::dvec3 origin = v3("origin"), xa = v3("xaxis"), ya = v3("yaxis"), za = v3("zaxis");
  const double r = f.at("radius")[0], xl = f.at("xlength")[0], yl = f.at("ylength")[0], zl = f.at("zlength")[0];
  const double pi = std::acos(-1.0);
  auto at = [&](int i, int j) {
    const double theta = pi * i / stacks, phi = 2 * pi * (j % slices) / slices;
    const glm::dvec3 u(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    return origin + r * (u.x * xl * xa + u.y * yl * ya + u.z * zl * za);
  };
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      if (i == 0) scene.triangles.push_back({at(0, 0), at(1, j), at(1, j + 1)});
      else if (i == stacks - 1) scene.triangles.push_back({at(i, j), at(stacks, 0), at(i, j + 1)});
      else {
        scene.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        scene.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
}

// A polygon as triangles, docs/triangle-order.md's way: a convex one (no corner turning right,
// in the plane of its Newell normal's largest axis) as the fan from v0; another by cutting
// ears, each time the first vertex whose corner turns left and holds no other vertex.
void addPolygon(Scene& scene, const std::vector<glm::dvec3>& p) {
  const std::size_t n = p.size();
  const long polygon = scene.polygonsInObject;
  auto emit = [&](std::size_t a, std::size_t b, std::size_t c) {
    scene.triangles.push_back({p[a], p[b], p[c]});
    scene.polygonOf.push_back(polygon);
    scene.cornerOf.push_back({int(a), int(b), int(c)});
  };
  glm::dvec3 normal(0);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 &a = p[i], &b = p[(i + 1) % n];
    normal += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  const glm::dvec3 m = glm::abs(normal);
  const int axis = m.x >= m.y && m.x >= m.z ? 0 : m.y >= m.z ? 1 : 2;
  const double sign = normal[axis] < 0 ? -1 : 1;
  std::vector<glm::dvec2> q;  // the polygon in that plane, counter-clockwise
  for (const glm::dvec3& v : p) q.emplace_back(v[(axis + 1) % 3], v[(axis + 2) % 3]);
  auto turn = [&](std::size_t a, std::size_t b, std::size_t c) {
    return sign * ((q[b].x - q[a].x) * (q[c].y - q[a].y) - (q[b].y - q[a].y) * (q[c].x - q[a].x));
  };
  bool convex = true;
  for (std::size_t i = 0; i < n; ++i) convex = convex && turn((i + n - 1) % n, i, (i + 1) % n) >= 0;
  if (convex) {
    for (std::size_t j = 1; j + 1 < n; ++j) emit(0, j, j + 1);
    return;
  }
  std::vector<std::size_t> left(n);
  for (std::size_t i = 0; i < n; ++i) left[i] = i;
  while (left.size() > 3) {
    bool cut = false;
    for (std::size_t k = 0; k < left.size() && !cut; ++k) {
      const std::size_t a = left[(k + left.size() - 1) % left.size()], b = left[k], c = left[(k + 1) % left.size()];
      if (turn(a, b, c) <= 0) continue;
      bool empty = true;
      for (std::size_t o : left) {
        if (o == a || o == b || o == c) continue;
        empty = empty && !(turn(a, b, o) >= 0 && turn(b, c, o) >= 0 && turn(c, a, o) >= 0);
      }
      if (!empty) continue;
      emit(a, b, c);
      left.erase(left.begin() + std::ptrdiff_t(k));
      cut = true;
    }
    if (!cut) {  // no ear (the outline crosses itself): a fan of what is left
      for (std::size_t j = 1; j + 1 < left.size(); ++j) emit(left[0], left[j], left[j + 1]);
      return;
    }
  }
  emit(left[0], left[1], left[2]);
}

// Every block's numeric fields by name (a poly's "pos" fields in order); polygons become fans.
Scene loadScene(const std::string& file, const Options& o, bool cameraOnly = false) {
  const std::vector<std::string> t = tokens(file);
  Scene scene;
  std::vector<std::string> blocks;
  std::map<std::string, std::vector<double>> fields;
  std::vector<glm::dvec3> polygon;
  auto number = [&](std::size_t k) { return k < t.size() ? std::strtod(t[k].c_str(), nullptr) : 0.0; };
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] == "{") {
      blocks.push_back(k > 0 ? t[k - 1] : "");
      if (blocks.back() == "poly") polygon.clear();
      if (blocks.size() == 1) fields.clear();
      if (blocks.size() == 1 && (blocks.back() == "poly_set" || blocks.back() == "sphere"))
        scene.objectNames.emplace_back(), scene.polygonsInObject = 0;
    } else if (t[k] == "}") {
      if (blocks.empty()) throw std::runtime_error(file + ": unbalanced braces");
      const std::string b = blocks.back();
      blocks.pop_back();
      if (b == "poly" && !cameraOnly) {
        if (polygon.size() >= 3) addPolygon(scene, polygon);
        ++scene.polygonsInObject;
        scene.objectOf.resize(scene.triangles.size(), scene.objectNames.size() - 1);
      } else if (b == "sphere" && !cameraOnly) {
        addSphere(scene, fields, o.sphereSlices, o.sphereStacks);
        scene.objectOf.resize(scene.triangles.size(), scene.objectNames.size() - 1);
        scene.polygonOf.resize(scene.triangles.size(), -1);
        scene.cornerOf.resize(scene.triangles.size(), {-1, -1, -1});
      } else if (b == "camera") {
        Camera c;
        auto v3 = [&](const char* key) { return glm::dvec3(fields.at(key)[0], fields.at(key)[1], fields.at(key)[2]); };
        c.position = v3("position"), c.viewDirection = v3("viewDirection"), c.orthoUp = v3("orthoUp");
        c.focalDistance = fields.at("focalDistance")[0], c.verticalFov = fields.at("verticalFOV")[0];
        scene.camera = c;
      }
    } else if (!blocks.empty() && blocks.back() == "poly" && t[k] == "pos") {
      polygon.emplace_back(number(k + 1), number(k + 2), number(k + 3));
      k += 3;
    } else if (blocks.size() == 1 && (blocks.back() == "poly_set" || blocks.back() == "sphere") && t[k] == "name" &&
               k + 1 < t.size() && t[k + 1].starts_with("\"")) {
      scene.objectNames.back() = t[++k].substr(1);
    } else if (!blocks.empty() && blocks.size() == 1 && std::isalpha(static_cast<unsigned char>(t[k][0]))) {
      std::vector<double>& v = fields[t[k]];
      v.clear();
      for (std::size_t j = k + 1; j < t.size() && j <= k + 3; ++j) {
        char* end = nullptr;
        const double x = std::strtod(t[j].c_str(), &end);
        if (end == t[j].c_str() || *end) break;
        v.push_back(x);
      }
    }
  }
  return scene;
}

// ---- The view: contract sections 2 and 2b, in double ------------------------------------

glm::dmat4 rotation(double degrees, glm::dvec3 axis) { return glm::rotate(glm::dmat4(1), glm::radians(degrees), axis); }

glm::dmat4 frustumMatrix(double l, double r, double b, double t, double n, double f) {
  glm::dmat4 m(0);
  m[0][0] = 2 * n / (r - l), m[2][0] = (r + l) / (r - l);
  m[1][1] = 2 * n / (t - b), m[2][1] = (t + b) / (t - b);
  m[2][2] = -(f + n) / (f - n), m[3][2] = -2 * f * n / (f - n);
  m[2][3] = -1;
  return m;
}

glm::dmat4 orthoMatrix(double l, double r, double b, double t, double n, double f) {
  glm::dmat4 m(1);
  m[0][0] = 2 / (r - l), m[3][0] = -(r + l) / (r - l);
  m[1][1] = 2 / (t - b), m[3][1] = -(t + b) / (t - b);
  m[2][2] = -2 / (f - n), m[3][2] = -(f + n) / (f - n);
  return m;
}

struct View {
  glm::dmat4 eyeFromWorld{1};
  double d1 = 5, d2 = 4, fov = 40;
};

View makeView(const Options& o, const Scene& scene) {
  View v;
  glm::dmat4 anchor(1);
  std::optional<Camera> camera = scene.camera;
  if (!o.camera.empty()) camera = loadScene(o.camera, o, true).camera;
  if (camera) {
    const Camera& c = *camera;
    const glm::dmat4 look = glm::lookAt(c.position, c.position + c.viewDirection, c.orthoUp);
    anchor = glm::translate(glm::dmat4(1), {0, 0, c.focalDistance}) * look;
    v.d1 = c.focalDistance, v.fov = glm::degrees(c.verticalFov);
    // d2 fits the sphere around the scene's bounding box.
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (const auto& tri : scene.triangles)
      for (const glm::dvec3& p : tri) lo = glm::min(lo, p), hi = glm::max(hi, p);
    v.d2 = v.d1;
    if (!scene.triangles.empty()) {
      const glm::dvec3 centre = (lo + hi) / 2.0;
      const double rho = glm::length(hi - lo) / 2, s = -(look * glm::dvec4(centre, 1)).z;
      const double d2 = std::min(2.02 * std::max(v.d1 - (s - rho), (s + rho) - v.d1), 2 * v.d1 * (1 - 1e-3));
      if (d2 > 0) v.d2 = d2;
    }
  }
  if (o.d1) v.d1 = *o.d1;
  if (o.d2) v.d2 = *o.d2;
  if (o.fov) v.fov = *o.fov;
  glm::dmat4 q(1);
  if (o.projection == "axonometric") {
    double alpha = glm::degrees(std::atan(1 / std::sqrt(2.0))), beta = 45;
    if (o.axonometric != "isometric" && std::sscanf(o.axonometric.c_str(), "%*[a-z]:%lf,%lf", &alpha, &beta) != 2)
      throw std::runtime_error("--axonometric " + o.axonometric);
    q = rotation(alpha, {1, 0, 0}) * rotation(beta, {0, 1, 0});
  } else if (o.projection == "oblique") {
    if (o.face == "zy") q = rotation(-90, {0, 1, 0});
    else if (o.face == "xz") q = rotation(90, {1, 0, 0});
  }
  v.eyeFromWorld = glm::translate(glm::dmat4(1), {o.tx, o.ty, o.tz}) * glm::translate(glm::dmat4(1), {0, 0, -v.d1}) *
                   rotation(o.rz, {0, 0, 1}) * rotation(o.ry, {0, 1, 0}) * rotation(o.rx, {1, 0, 0}) * q * anchor;
  return v;
}

// The projection of the pass shifted by (pixdx, pixdy) pixels, seen from the lens point
// (ex, ey) (the Red Book's accPerspective: the focal plane stays put).
glm::dmat4 clipFromEye(const Options& o, const View& v, double pixdx, double pixdy, double ex = 0, double ey = 0) {
  const double aspect = double(o.width) / o.height, n = v.d1 - v.d2 / 2, f = v.d1 + v.d2 / 2;
  if (o.projection == "perspective") {
    const double t = n * std::tan(glm::radians(v.fov) / 2), r = t * aspect;
    const double dx = -(pixdx * 2 * r / o.width + ex * n / o.focus), dy = -(pixdy * 2 * t / o.height + ey * n / o.focus);
    return frustumMatrix(-r + dx, r + dx, -t + dy, t + dy, n, f);
  }
  const double h = v.d1 * std::tan(glm::radians(v.fov) / 2), w = h * aspect;
  const double dx = -pixdx * 2 * w / o.width, dy = -pixdy * 2 * h / o.height;
  glm::dmat4 p = orthoMatrix(-w + dx, w + dx, -h + dy, h + dy, n, f);
  if (o.projection == "oblique") {
    double length = 1, phi = 45;
    if (o.oblique == "cabinet") length = 0.5;
    else if (o.oblique != "cavalier" && std::sscanf(o.oblique.c_str(), "%lf,%lf", &length, &phi) < 1)
      throw std::runtime_error("--oblique " + o.oblique);
    const double c = length * std::cos(glm::radians(phi)), s = length * std::sin(glm::radians(phi));
    glm::dmat4 shear(1);
    shear[2][0] = -c, shear[3][0] = -c * v.d1;
    shear[2][1] = -s, shear[3][1] = -s * v.d1;
    p = p * shear;
  } else if (o.projection != "orthographic" && o.projection != "axonometric") {
    throw std::runtime_error("--projection " + o.projection);
  }
  if (o.aperture > 0) throw std::runtime_error("--dof needs the perspective projection");
  return p;
}

// Lens points for depth of field: pass k at radius sqrt((k + 0.5) / N) of the aperture, at an
// angle of the golden ratio's turns (an even spread over the disc; N = 1: the centre).
glm::dvec2 lensPoint(int k, int n) {
  if (n == 1) return {0, 0};
  const double r = std::sqrt((k + 0.5) / n), a = 2 * std::acos(-1.0) * std::fmod(k * 0.6180339887498949, 1.0);
  return {r * std::cos(a), r * std::sin(a)};
}

// --motion TARGET[:move=X,Y,Z][:spin=DEG[,AX,AY,AZ]][:about=X,Y,Z] at time t (0 to 1 over the
// shutter): M = T(t move) T(about) R(axis, t spin) T(-about), about by default the centre of
// the target's bounding box at rest.
struct Motion {
  std::string target;
  glm::dvec3 move{0}, axis{0, 0, 1};
  double spin = 0;
  std::optional<glm::dvec3> about;
};

Motion parseMotion(const std::string& spec) {
  Motion m;
  std::size_t colon = spec.find(':');
  m.target = spec.substr(0, colon);
  while (colon != std::string::npos) {
    const std::size_t next = spec.find(':', colon + 1);
    const std::string part = spec.substr(colon + 1, next == std::string::npos ? std::string::npos : next - colon - 1);
    double a = 0, b = 0, c = 0, d = 0;
    if (part.starts_with("move=") && std::sscanf(part.c_str() + 5, "%lf,%lf,%lf", &a, &b, &c) == 3) m.move = {a, b, c};
    else if (part.starts_with("about=") && std::sscanf(part.c_str() + 6, "%lf,%lf,%lf", &a, &b, &c) == 3) m.about = glm::dvec3(a, b, c);
    else if (part.starts_with("spin=")) {
      const int got = std::sscanf(part.c_str() + 5, "%lf,%lf,%lf,%lf", &a, &b, &c, &d);
      m.spin = a;
      if (got == 4) m.axis = {b, c, d};
      else if (got != 1) throw std::runtime_error("--motion " + spec);
    } else throw std::runtime_error("--motion " + spec);
    colon = next;
  }
  return m;
}

// ---- Keyframes: docs/animation.md --------------------------------------------------------

struct Key {
  double frame;
  std::vector<double> value;
  bool ease;
};
using Channel = std::vector<Key>;

Channel readChannel(const nlohmann::json& keys) {
  Channel c;
  for (const nlohmann::json& k : keys) {
    std::vector<double> v = k.at("value").is_array() ? k.at("value").get<std::vector<double>>()
                                                     : std::vector<double>{k.at("value").get<double>()};
    c.push_back({k.at("frame").get<double>(), v, k.value("interpolation", std::string("linear")) == "ease"});
  }
  return c;
}

// A channel's value at time t: held before the first key and after the last, linear or
// smoothstep between, each component clamped to its two keys.
std::vector<double> valueAt(const Channel& c, double t, std::vector<double> rest) {
  if (c.empty()) return rest;
  if (t <= c.front().frame) return c.front().value;
  if (t >= c.back().frame) return c.back().value;
  std::size_t k = 0;
  while (!(t < c[k + 1].frame)) ++k;
  double s = (t - c[k].frame) / (c[k + 1].frame - c[k].frame);
  if (c[k].ease) s = s * s * (3 - 2 * s);
  std::vector<double> v(c[k].value.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double a = c[k].value[i], b = c[k + 1].value[i];
    v[i] = std::clamp(a + s * (b - a), std::min(a, b), std::max(a, b));
  }
  return v;
}

struct Track {
  std::string object;  // a name, "*", or "#N"; empty for a triangle track
  long triangle = -1;
  std::optional<glm::dvec3> pivot;
  glm::dvec3 axis{0, 0, 1};
  Channel translate, rotate, spin, scale;
};

struct VertexTrack {
  std::string object;
  long polygon = 0;
  int vertex = 0;
  Channel translate;
};

struct Keys {
  std::map<std::string, Channel> view;
  std::vector<Track> objects, triangles;
  std::vector<VertexTrack> vertices;
};

std::string objectSpec(const nlohmann::json& j) {
  if (!j.is_number()) return j.get<std::string>();
  std::string spec(1, '#');  // appended, not "#" + ...: gcc 12's -Wrestrict misreads that
  spec += std::to_string(j.get<long>());
  return spec;
}

Keys readKeys(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot be read");
  const nlohmann::json doc = nlohmann::json::parse(in);
  Keys k;
  if (doc.contains("view"))
    for (const auto& [slider, keys] : doc["view"].items()) k.view[slider] = readChannel(keys);
  auto track = [](const nlohmann::json& j) {
    Track t;
    if (j.contains("pivot")) t.pivot = glm::dvec3(j["pivot"][0], j["pivot"][1], j["pivot"][2]);
    if (j.contains("axis")) t.axis = glm::dvec3(j["axis"][0], j["axis"][1], j["axis"][2]);
    for (auto [name, channel] : {std::pair{"translate", &t.translate}, std::pair{"rotate", &t.rotate},
                                 std::pair{"spin", &t.spin}, std::pair{"scale", &t.scale}})
      if (j.contains(name)) *channel = readChannel(j[name]);
    return t;
  };
  for (const nlohmann::json& j : doc.value("objects", nlohmann::json::array())) {
    Track t = track(j);
    t.object = objectSpec(j.at("object"));
    k.objects.push_back(t);
  }
  for (const nlohmann::json& j : doc.value("triangles", nlohmann::json::array())) {
    Track t = track(j);
    t.triangle = j.at("triangle").get<long>();
    k.triangles.push_back(t);
  }
  for (const nlohmann::json& j : doc.value("vertices", nlohmann::json::array()))
    k.vertices.push_back({objectSpec(j.at("object")), j.at("polygon").get<long>(), j.at("vertex").get<int>(),
                          readChannel(j.at("translate"))});
  return k;
}

bool isObject(const Scene& scene, std::size_t object, const std::string& spec) {
  if (spec == "*") return true;
  if (spec.starts_with("#")) return std::to_string(object) == spec.substr(1);
  return scene.objectNames[object] == spec;
}

glm::dvec3 boxCentre(const Scene& scene, const std::function<bool(std::size_t)>& chosen) {
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (std::size_t i = 0; i < scene.triangles.size(); ++i)
    if (chosen(i))
      for (const glm::dvec3& p : scene.triangles[i]) lo = glm::min(lo, p), hi = glm::max(hi, p);
  if (!(lo.x <= hi.x)) throw std::runtime_error("a track names nothing in the scene");
  return (lo + hi) / 2.0;
}

// M(t) = T(translate) T(pivot) R(axis, spin) Rz Ry Rx S(scale) T(-pivot).
glm::dmat4 trackMatrix(const Track& t, double time, const glm::dvec3& pivot) {
  const std::vector<double> tr = valueAt(t.translate, time, {0, 0, 0}), r = valueAt(t.rotate, time, {0, 0, 0}),
                            sc = valueAt(t.scale, time, {1, 1, 1}), spin = valueAt(t.spin, time, {0});
  return glm::translate(glm::dmat4(1), {tr[0], tr[1], tr[2]}) * glm::translate(glm::dmat4(1), pivot) *
         rotation(spin[0], t.axis) * rotation(r[2], {0, 0, 1}) * rotation(r[1], {0, 1, 0}) * rotation(r[0], {1, 0, 0}) *
         glm::scale(glm::dmat4(1), {sc[0], sc[1], sc[2]}) * glm::translate(glm::dmat4(1), -pivot);
}

// The scene's triangles at time t: each corner moved by its vertex tracks' offsets, then by its
// triangle's tracks, then by its object's tracks in file order, in double, rounded to float once.
std::vector<std::vector<glm::dvec3>> keyedAt(const Scene& scene, const Keys& keys, double t) {
  std::vector<glm::dvec3> objectPivots, trianglePivots;
  for (const Track& k : keys.objects)
    objectPivots.push_back(k.pivot ? *k.pivot : boxCentre(scene, [&](std::size_t i) { return isObject(scene, scene.objectOf[i], k.object); }));
  for (const Track& k : keys.triangles)
    trianglePivots.push_back(k.pivot ? *k.pivot : boxCentre(scene, [&](std::size_t i) { return long(i) == k.triangle; }));
  std::vector<std::vector<glm::dvec3>> out = scene.triangles;
  for (std::size_t i = 0; i < out.size(); ++i) {
    glm::dmat4 m(1);
    for (std::size_t k = 0; k < keys.triangles.size(); ++k)
      if (keys.triangles[k].triangle == long(i)) m = trackMatrix(keys.triangles[k], t, trianglePivots[k]) * m;
    for (std::size_t k = 0; k < keys.objects.size(); ++k)
      if (isObject(scene, scene.objectOf[i], keys.objects[k].object)) m = trackMatrix(keys.objects[k], t, objectPivots[k]) * m;
    for (int c = 0; c < 3; ++c) {
      glm::dvec3 p = out[i][std::size_t(c)];
      for (const VertexTrack& v : keys.vertices)
        if (isObject(scene, scene.objectOf[i], v.object) && v.polygon == scene.polygonOf[i] &&
            v.vertex == scene.cornerOf[i][std::size_t(c)]) {
          const std::vector<double> d = valueAt(v.translate, t, {0, 0, 0});
          p += glm::dvec3(d[0], d[1], d[2]);
        }
      out[i][std::size_t(c)] = glm::dvec3(glm::vec3(glm::dvec3(m * glm::dvec4(p, 1))));
    }
  }
  return out;
}

// The scene's triangles where they are at time t.
std::vector<std::vector<glm::dvec3>> movedAt(const Scene& scene, const std::vector<Motion>& motions, double t) {
  std::vector<std::vector<glm::dvec3>> out = scene.triangles;
  for (const Motion& m : motions) {
    auto moves = [&](std::size_t tri) {
      const std::size_t obj = scene.objectOf[tri];
      if (m.target == "*") return true;
      if (m.target.starts_with("#")) return std::to_string(obj) == m.target.substr(1);
      return scene.objectNames[obj] == m.target;
    };
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (std::size_t i = 0; i < scene.triangles.size(); ++i)
      if (moves(i))
        for (const glm::dvec3& p : scene.triangles[i]) lo = glm::min(lo, p), hi = glm::max(hi, p);
    if (!(lo.x <= hi.x)) throw std::runtime_error("--motion: no object " + m.target);
    const glm::dvec3 pivot = m.about ? *m.about : (lo + hi) / 2.0;
    const glm::dmat4 matrix = glm::translate(glm::dmat4(1), t * m.move) * glm::translate(glm::dmat4(1), pivot) *
                              rotation(t * m.spin, m.axis) * glm::translate(glm::dmat4(1), -pivot);
    for (std::size_t i = 0; i < out.size(); ++i)
      if (moves(i))
        for (glm::dvec3& p : out[i]) p = glm::dvec3(glm::vec3(glm::dvec3(matrix * glm::dvec4(p, 1))));
  }
  return out;
}

// Sample offsets: a Hammersley set for every N (the contract lets a renderer choose; an
// average is judged only where it does not depend on the pattern).
std::vector<glm::dvec2> sampleOffsets(int n) {
  if (n == 1) return {{0, 0}};
  std::vector<glm::dvec2> out;
  for (int k = 0; k < n; ++k) {
    double inverse = 0, bit = 0.5;
    for (unsigned x = unsigned(k); x; x >>= 1, bit /= 2) inverse += (x & 1) * bit;
    out.push_back({(k + 0.5) / n - 0.5, inverse + 0.5 / n - 0.5});
  }
  return out;
}

// ---- Drawing: contract section 4 ---------------------------------------------------------

struct ClipVertex {
  float c[4];
};

struct Target {
  int width, height;
  std::vector<std::uint32_t> colour, depth;  // colour: the id; depth: z24
};

constexpr std::uint32_t kZ24Max = (1u << 24) - 1;

float planeDistance(const ClipVertex& v, int k) {
  const float* c = v.c;
  switch (k) {
    case 0: return c[3] - c[0];
    case 1: return c[3] + c[0];
    case 2: return c[3] - c[1];
    case 3: return c[3] + c[1];
    case 4: return c[3] + c[2];
    default: return c[3] - c[2];
  }
}

// Sutherland-Hodgman against the six planes, in float (the contract's order and rounding).
std::vector<ClipVertex> clipPolygon(std::vector<ClipVertex> poly) {
  for (int k = 0; k < 6 && !poly.empty(); ++k) {
    std::vector<ClipVertex> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const ClipVertex& cur = poly[i];
      const ClipVertex& prev = poly[(i + poly.size() - 1) % poly.size()];
      const float dc = planeDistance(cur, k), dp = planeDistance(prev, k);
      if ((dc >= 0) != (dp >= 0)) {
        const float denom = dc - dp;
        const ClipVertex* base;
        const ClipVertex* other;
        float t;
        if (dc < 0) {  // leaving
          if (-dc < dp) base = &cur, other = &prev, t = dc / denom;
          else base = &prev, other = &cur, t = -dp / denom;
        } else {  // entering
          if (-dp < dc) base = &prev, other = &cur, t = -dp / denom;
          else base = &cur, other = &prev, t = dc / denom;
        }
        ClipVertex n;
        for (int j = 0; j < 4; ++j) n.c[j] = base->c[j] + t * (other->c[j] - base->c[j]);
        out.push_back(n);
      }
      if (dc >= 0) out.push_back(cur);
    }
    poly = std::move(out);
  }
  return poly;
}

void drawTriangle(Target& target, const ClipVertex (&v)[3], std::uint32_t colour, Bug bug) {
  double wx[3], wy[3], wz[3];
  for (int i = 0; i < 3; ++i) {
    const float oow = 1.0f / v[i].c[3];
    wx[i] = double(v[i].c[0] * oow * (float(target.width) / 2) + float(target.width) / 2);
    wy[i] = double(v[i].c[1] * oow * (float(target.height) / 2) + float(target.height) / 2);
    wz[i] = double(v[i].c[2] * oow * 0.5f + 0.5f);
  }
  // 1/256 pixel, as integers; the no-snapping bug keeps the float positions (scaled alike).
  double x[3], y[3];
  for (int i = 0; i < 3; ++i) {
    x[i] = bug == Bug::NoSnapping ? wx[i] * 256 : std::nearbyint(wx[i] * 256);
    y[i] = bug == Bug::NoSnapping ? wy[i] * 256 : std::nearbyint(wy[i] * 256);
  }
  double area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
  if (area == 0) return;
  if (area < 0) {
    if (bug != Bug::NoCulling) return;
    std::swap(x[1], x[2]), std::swap(y[1], y[2]), std::swap(wx[1], wx[2]), std::swap(wy[1], wy[2]), std::swap(wz[1], wz[2]);
    area = -area;
  }
  // Depth: the plane through the unsnapped window positions, from the vertices in one order
  // whatever order the triangle gives them in, so that two triangles with the same vertices
  // have the same depths and the depth test alone decides between them.
  {
    int order[3] = {0, 1, 2};
    std::sort(order, order + 3, [&](int a, int b) {
      return std::tie(wx[a], wy[a], wz[a]) < std::tie(wx[b], wy[b], wz[b]);
    });
    const double ox[3] = {wx[order[0]], wx[order[1]], wx[order[2]]}, oy[3] = {wy[order[0]], wy[order[1]], wy[order[2]]},
                 oz[3] = {wz[order[0]], wz[order[1]], wz[order[2]]};
    std::copy(ox, ox + 3, wx), std::copy(oy, oy + 3, wy), std::copy(oz, oz + 3, wz);
  }
  const double da = (wx[1] - wx[0]) * (wy[2] - wy[0]) - (wx[2] - wx[0]) * (wy[1] - wy[0]);
  if (da == 0) return;
  const double dzdx = ((wz[1] - wz[0]) * (wy[2] - wy[0]) - (wz[2] - wz[0]) * (wy[1] - wy[0])) / da;
  const double dzdy = ((wx[1] - wx[0]) * (wz[2] - wz[0]) - (wx[2] - wx[0]) * (wz[1] - wz[0])) / da;
  // Edge k from vertex k to k+1; owned (a centre exactly on it is covered): left edges and
  // horizontal bottom ones, in GL window coordinates, for a counter-clockwise triangle.
  bool owned[3];
  for (int k = 0; k < 3; ++k) {
    const double dx = x[(k + 1) % 3] - x[k], dy = y[(k + 1) % 3] - y[k];
    owned[k] = bug == Bug::OtherFillRule ? (dy > 0 || (dy == 0 && dx < 0)) : (dy < 0 || (dy == 0 && dx > 0));
    if (bug == Bug::Gaps) owned[k] = false;
  }
  const int x0 = std::max(0, int(std::floor(std::min({x[0], x[1], x[2]}) / 256)) - 1);
  const int x1 = std::min(target.width - 1, int(std::ceil(std::max({x[0], x[1], x[2]}) / 256)) + 1);
  const int y0 = std::max(0, int(std::floor(std::min({y[0], y[1], y[2]}) / 256)) - 1);
  const int y1 = std::min(target.height - 1, int(std::ceil(std::max({y[0], y[1], y[2]}) / 256)) + 1);
  for (int py = y0; py <= y1; ++py)
    for (int px = x0; px <= x1; ++px) {
      const double cx = px * 256.0 + 128, cy = py * 256.0 + 128;
      bool inside = true;
      for (int k = 0; k < 3 && inside; ++k) {
        const int j = (k + 1) % 3;
        const double e = (x[j] - x[k]) * (cy - y[k]) - (y[j] - y[k]) * (cx - x[k]);
        inside = e > 0 || (e == 0 && owned[k]);
      }
      if (!inside) continue;
      const double z = std::clamp(wz[0] + dzdx * (px + 0.5 - wx[0]) + dzdy * (py + 0.5 - wy[0]), 0.0, 1.0);
      const std::uint32_t z24 = std::uint32_t(std::lround(z * kZ24Max));
      const std::size_t i = std::size_t(target.height - 1 - py) * std::size_t(target.width) + std::size_t(px);
      if (bug == Bug::LessEqual ? z24 <= target.depth[i] : z24 < target.depth[i]) {
        target.depth[i] = z24;
        target.colour[i] = colour;
      }
    }
}

bool discarded(const ClipVertex& v, Bug bug) {
  const float x = v.c[0], y = v.c[1], z = v.c[2], w = v.c[3];
  if (bug == Bug::KeepOnPlane) return !(w > 0 && -w <= x && x <= w && -w <= y && y <= w && -w <= z && z <= w);
  return !(w > 0 && -w < x && x < w && -w < y && y < w && -w < z && z < w);
}

// What OpenGL does with glLoadMatrixd(P) and glLoadMatrixd(V): each is rounded to float, and
// their product is formed in float.
struct Pass {
  glm::mat4 clipFromEye, eyeFromWorld;
  glm::mat4 clipFromWorld() const { return clipFromEye * eyeFromWorld; }
};

std::vector<ClipVertex> toClip(const std::vector<glm::dvec3>& tri, const Pass& pass) {
  const glm::mat4 m = pass.clipFromWorld();
  std::vector<ClipVertex> out;
  for (const glm::dvec3& p : tri) {
    const glm::vec4 c = m * glm::vec4(glm::vec3(p), 1.0f);
    out.push_back({{c.x, c.y, c.z, c.w}});
  }
  return out;
}

bool degenerate3d(const std::vector<glm::dvec3>& t) {
  const glm::dvec3 a = glm::dvec3(glm::vec3(t[0])), b = glm::dvec3(glm::vec3(t[1])), c = glm::dvec3(glm::vec3(t[2]));
  const double longest = std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
  return glm::length(glm::cross(b - a, c - a)) <= 1e-12 * longest;
}

int run(const Options& o) {
  const Scene scene = loadScene(o.scene, o);
  const std::optional<Keys> keys = o.keys.empty() ? std::nullopt : std::optional<Keys>(readKeys(o.keys));
  const std::vector<glm::dvec2> offsets = sampleOffsets(o.samples);
  std::vector<Motion> motions;
  for (const std::string& m : o.motion) motions.push_back(parseMotion(m));
  std::vector<Pass> passes;
  std::vector<std::vector<std::vector<glm::dvec3>>> positions;  // each pass's triangles
  const double shutter = o.shutter ? *o.shutter : o.motion.empty() ? 0.0 : 1.0;
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    // Pass k at the middle of its stratum of the shutter (N = 1: the middle of the shutter).
    const double t = o.frame + shutter * (double(k) + 0.5) / double(offsets.size());
    Options at = o;  // the keyed sliders at the pass's time
    if (keys)
      for (const auto& [slider, channel] : keys->view) {
        const double v = valueAt(channel, t, {0})[0];
        if (slider == "d1") at.d1 = v;
        else if (slider == "d2") at.d2 = v;
        else if (slider == "fov") at.fov = v;
        else if (slider == "rx") at.rx = v;
        else if (slider == "ry") at.ry = v;
        else if (slider == "rz") at.rz = v;
        else if (slider == "tx") at.tx = v;
        else if (slider == "ty") at.ty = v;
        else if (slider == "tz") at.tz = v;
      }
    const View view = makeView(at, scene);
    const glm::dvec2 s = offsets[k], lens = o.aperture * lensPoint(int(k), int(offsets.size()));
    const glm::dmat4 eye = glm::translate(glm::dmat4(1), {-lens.x, -lens.y, 0}) * view.eyeFromWorld;
    passes.push_back(o.projection == "clip-space" ? Pass{glm::mat4(1), glm::mat4(1)}
                                                  : Pass{glm::mat4(clipFromEye(at, view, s.x, s.y, lens.x, lens.y)), glm::mat4(eye)});
    positions.push_back(keys ? keyedAt(scene, *keys, t) : motions.empty() ? scene.triangles : movedAt(scene, motions, t));
  }
  // The handout's rule holds under every pass: a triangle is dropped if any pass drops it.
  std::vector<bool> drop(scene.triangles.size(), false);
  for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
    drop[t] = degenerate3d(scene.triangles[t]);
    if (o.frustum == "discard")
      for (std::size_t k = 0; k < passes.size(); ++k)
        for (const ClipVertex& v : toClip(positions[k][t], passes[k])) drop[t] = drop[t] || discarded(v, o.bug);
  }
  const std::size_t pixels = std::size_t(o.width) * std::size_t(o.height);
  std::vector<std::uint64_t> sum(pixels * 3, 0);
  std::vector<double> depthSum(pixels, 0);
  for (std::size_t k = 0; k < passes.size(); ++k) {
    const Pass& m = passes[k];
    Target target{o.width, o.height, std::vector<std::uint32_t>(pixels, 0), std::vector<std::uint32_t>(pixels, kZ24Max)};
    for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
      if (drop[t]) continue;
      const std::uint32_t colour = (std::uint32_t(t) + (o.bug == Bug::ShiftedId ? 2 : 1)) & 0xFFFFFF;
      std::vector<ClipVertex> poly = toClip(positions[k][t], m);
      if (o.frustum == "clip") {
        bool outside = false;
        for (int k = 0; k < 6; ++k)
          outside = outside || std::all_of(poly.begin(), poly.end(), [&](const ClipVertex& v) { return planeDistance(v, k) < 0; });
        bool nonFinite = false;
        for (const ClipVertex& v : poly)
          for (int k = 0; k < 6; ++k) nonFinite = nonFinite || !std::isfinite(planeDistance(v, k));
        if (outside || nonFinite) continue;
        poly = clipPolygon(poly);
      }
      for (std::size_t i = 2; i < poly.size(); ++i) {
        const ClipVertex tri[3] = {poly[i - 1], poly[i], poly[0]};
        drawTriangle(target, tri, colour, o.bug);
      }
    }
    for (std::size_t i = 0; i < pixels; ++i) {
      for (int c = 0; c < 3; ++c) sum[3 * i + std::size_t(c)] += (target.colour[i] >> (16 - 8 * c)) & 0xFF;
      depthSum[i] += double(target.depth[i]) / kZ24Max;
    }
  }
  const std::uint64_t n = offsets.size();
  std::vector<std::uint8_t> rgb(pixels * 3);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = std::uint8_t((sum[i] + n / 2) / n);
  std::vector<float> depth(pixels);
  for (std::size_t i = 0; i < pixels; ++i) depth[i] = float(depthSum[i] / double(n));
  auto write = [&](const std::string& file, int channels, OIIO::TypeDesc type, const void* data) {
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(file);
    if (!out || !out->open(file, OIIO::ImageSpec(o.width, o.height, channels, type)) || !out->write_image(type, data) ||
        !out->close())
      throw std::runtime_error(file + ": cannot be written");
  };
  write(o.output, 3, OIIO::TypeDesc::UINT8, rgb.data());
  if (!o.depth.empty()) write(o.depth, 1, OIIO::TypeDesc::FLOAT, depth.data());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parseArguments(argc, argv));
  } catch (const Unsupported& e) {
    std::fprintf(stderr, "scalar-renderer: unsupported: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scalar-renderer: %s\n", e.what());
    return 2;
  }
}
