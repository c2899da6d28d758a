// Stage: scene. See bezier_patches.h.
#include "renderer/scene/bezier_patches.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "renderer/scene/load_scene.h"

namespace zbuf {

extern const char* const kTeapotPatchText;  // examples/teapot.bpt, compiled in (teapot_data.cpp)

namespace {

// Tokens of a patch file: numbers separated by white space or commas, '#' to the end of a line.
class PatchLexer {
 public:
  PatchLexer(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  struct Token {
    std::string_view text;
    int line = 0, col = 0;
  };

  Token next(std::string_view expected) {
    skip();
    if (pos_ >= text_.size()) fail(line_, col_, "expected " + std::string(expected) + ", found the end of the file");
    Token t{{}, line_, col_};
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !separator(text_[pos_])) advance();
    t.text = text_.substr(start, pos_ - start);
    return t;
  }
  bool atEnd() {
    skip();
    return pos_ >= text_.size();
  }
  Token peekPlace() {
    skip();
    return {text_.substr(pos_, std::min<std::size_t>(16, text_.size() - pos_)), line_, col_};
  }

  template <typename T>
  T number(std::string_view expected) {
    const Token t = next(expected);
    T value{};
    const auto [end, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), value);
    if (ec != std::errc() || end != t.text.data() + t.text.size())
      fail(t.line, t.col, "expected " + std::string(expected) + ", found '" + std::string(t.text) + "'");
    if constexpr (std::is_floating_point_v<T>)
      if (!std::isfinite(value)) fail(t.line, t.col, "expected a finite coordinate, found '" + std::string(t.text) + "'");
    last_ = t;
    return value;
  }
  const Token& last() const { return last_; }

  [[noreturn]] void fail(int line, int col, const std::string& what) const {
    throw SceneError(name_ + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + what);
  }

 private:
  static bool separator(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == ',' || c == '#'; }
  void advance() {
    if (text_[pos_++] == '\n') ++line_, col_ = 1;
    else ++col_;
  }
  void skip() {
    while (pos_ < text_.size()) {
      if (text_[pos_] == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') advance();
      } else if (separator(text_[pos_])) {
        advance();
      } else {
        return;
      }
    }
  }

  std::string_view text_;
  const std::string& name_;
  std::size_t pos_ = 0;
  int line_ = 1, col_ = 1;
  Token last_;
};

glm::dvec3 lerp(const glm::dvec3& a, const glm::dvec3& b, double t) { return a + t * (b - a); }

// de Casteljau: a + t (b - a) keeps a curve whose control points are all one point on it
// exactly; the ends are returned as they are (a + (b - a) need not round to b), so the
// corner a patch shares with its neighbours is the same control point in each.
glm::dvec3 cubic(const std::array<glm::dvec3, 4>& p, double t) {
  if (t == 0) return p[0];
  if (t == 1) return p[3];
  const glm::dvec3 a = lerp(p[0], p[1], t), b = lerp(p[1], p[2], t), c = lerp(p[2], p[3], t);
  const glm::dvec3 d = lerp(a, b, t), e = lerp(b, c, t);
  return lerp(d, e, t);
}

bool lexLess(const glm::dvec3& a, const glm::dvec3& b) {
  return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
}

// A boundary curve in its canonical direction (the lexicographically smaller end first), and
// whether that reversed the patch's own direction.
struct Edge {
  std::array<glm::dvec3, 4> points;
  bool reversed = false;
  bool collapsed = false;  // all four points equal: no curve to share
};

Edge canonical(std::array<glm::dvec3, 4> p) {
  Edge e;
  e.collapsed = p[0] == p[1] && p[1] == p[2] && p[2] == p[3];
  const std::array<glm::dvec3, 4> r{p[3], p[2], p[1], p[0]};
  if (std::lexicographical_compare(r.begin(), r.end(), p.begin(), p.end(), lexLess)) {
    e.points = r;
    e.reversed = true;
  } else {
    e.points = p;
  }
  return e;
}

struct EdgeKeyLess {
  bool operator()(const std::array<glm::dvec3, 4>& a, const std::array<glm::dvec3, 4>& b) const {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), lexLess);
  }
};

std::array<glm::dvec3, 16> controlPoints(const BezierPatches& set, std::size_t p) {
  std::array<glm::dvec3, 16> c;
  for (int k = 0; k < 16; ++k) c[std::size_t(k)] = set.points[set.patches[p][std::size_t(k)]];
  return c;
}

// The patch's four boundary curves: v = 0 and v = 1 run along u, u = 0 and u = 1 along v.
std::array<std::array<glm::dvec3, 4>, 4> boundaries(const std::array<glm::dvec3, 16>& c) {
  std::array<std::array<glm::dvec3, 4>, 4> b;
  for (int i = 0; i < 4; ++i) {
    b[0][std::size_t(i)] = c[std::size_t(4 * i)];      // v = 0, along u
    b[1][std::size_t(i)] = c[std::size_t(4 * i + 3)];  // v = 1, along u
    b[2][std::size_t(i)] = c[std::size_t(i)];          // u = 0, along v
    b[3][std::size_t(i)] = c[std::size_t(12 + i)];     // u = 1, along v
  }
  return b;
}

// Segments along one direction so that the polyline is within `tolerance` of the surface.
int flatSegments(const std::array<glm::dvec3, 16>& c, bool alongU, double tolerance) {
  double m = 0;
  for (int line = 0; line < 4; ++line)
    for (int i = 0; i < 2; ++i) {
      auto at = [&](int k) { return c[std::size_t(alongU ? 4 * k + line : 4 * line + k)]; };
      m = std::max(m, glm::length(at(i) - 2.0 * at(i + 1) + at(i + 2)));
    }
  const double n = std::ceil(std::sqrt(0.75 * m / tolerance));
  return int(std::clamp(n, 1.0, 256.0));
}

}  // namespace

BezierPatches parseBezierPatches(std::string_view text, const std::string& name) {
  PatchLexer lex(text, name);
  BezierPatches set;
  const long long patches = lex.number<long long>("the number of patches");
  if (patches < 1 || patches > 1000000)
    lex.fail(lex.last().line, lex.last().col, "expected 1 to 1000000 patches, found " + std::to_string(patches));
  struct Place {
    int line, col;
  };
  std::vector<Place> places;  // of every index, to name a bad one after the points are read
  std::vector<long long> raw;
  for (long long p = 0; p < patches; ++p)
    for (int k = 0; k < 16; ++k) {
      raw.push_back(lex.number<long long>("control point index " + std::to_string(k + 1) + " of 16 of patch " +
                                          std::to_string(p + 1)));
      places.push_back({lex.last().line, lex.last().col});
    }
  const long long points = lex.number<long long>("the number of control points");
  if (points < 1 || points > 16000000)
    lex.fail(lex.last().line, lex.last().col, "expected 1 to 16000000 control points, found " + std::to_string(points));
  for (long long v = 0; v < points; ++v) {
    glm::dvec3 p;
    for (int a = 0; a < 3; ++a)
      p[a] = lex.number<double>(std::string(1, "xyz"[a]) + " of control point " + std::to_string(v + 1));
    set.points.push_back(p);
  }
  if (!lex.atEnd()) {
    const auto t = lex.peekPlace();
    lex.fail(t.line, t.col, "expected the end of the file after " + std::to_string(points) + " control points, found '" +
                                std::string(t.text.substr(0, t.text.find_first_of(" \t\r\n,#"))) + "'");
  }
  set.patches.resize(std::size_t(patches));
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] < 1 || raw[i] > points)
      lex.fail(places[i].line, places[i].col,
               "control point index " + std::to_string(raw[i]) + " is not in 1 .. " + std::to_string(points));
    set.patches[i / 16][i % 16] = std::uint32_t(raw[i] - 1);
  }
  return set;
}

BezierPatches teapotPatches() { return parseBezierPatches(kTeapotPatchText, "teapot.bpt"); }

std::vector<std::array<int, 2>> patchResolutions(const BezierPatches& set, const PatchTessellation& how) {
  const std::size_t n = set.patches.size();
  std::vector<std::array<int, 2>> res(n);
  std::vector<std::array<Edge, 4>> edges(n);
  for (std::size_t p = 0; p < n; ++p) {
    const auto c = controlPoints(set, p);
    if (how.flatness > 0)
      res[p] = {flatSegments(c, true, how.flatness), flatSegments(c, false, how.flatness)};
    else
      res[p] = {how.segments, how.segments};
    const auto b = boundaries(c);
    for (int e = 0; e < 4; ++e) edges[p][std::size_t(e)] = canonical(b[std::size_t(e)]);
  }
  if (how.flatness <= 0) return res;  // one resolution everywhere: nothing to agree
  // Raise every shared edge to the largest resolution of the patches that use it, and each
  // patch direction to its edges', until nothing changes (it only grows, so it ends).
  std::map<std::array<glm::dvec3, 4>, int, EdgeKeyLess> shared;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t p = 0; p < n; ++p)
      for (int e = 0; e < 4; ++e) {
        const Edge& edge = edges[p][std::size_t(e)];
        if (edge.collapsed) continue;
        int& r = shared[edge.points];
        r = std::max(r, res[p][e < 2 ? 0 : 1]);
      }
    for (std::size_t p = 0; p < n; ++p)
      for (int e = 0; e < 4; ++e) {
        const Edge& edge = edges[p][std::size_t(e)];
        if (edge.collapsed) continue;
        int& mine = res[p][e < 2 ? 0 : 1];
        const int agreed = shared[edge.points];
        if (agreed > mine) mine = agreed, changed = true;
      }
  }
  return res;
}

std::uint64_t patchTriangleCount(const std::vector<std::array<int, 2>>& resolutions) {
  std::uint64_t total = 0;
  for (const auto& r : resolutions) total += 2 * std::uint64_t(r[0]) * std::uint64_t(r[1]);
  return total;
}

IndexedMesh tessellatePatches(const BezierPatches& set, const std::vector<std::array<int, 2>>& resolutions) {
  IndexedMesh mesh;
  struct PointHash {
    std::size_t operator()(const glm::vec3& p) const {
      std::size_t h = 0;
      for (int a = 0; a < 3; ++a) h = h * 1000003u ^ std::hash<float>()(p[a]);
      return h;
    }
  };
  std::unordered_map<glm::vec3, std::uint32_t, PointHash> welded;
  auto vertex = [&](const glm::dvec3& p) {
    const glm::vec3 q(p);
    const auto [it, inserted] = welded.try_emplace(q, std::uint32_t(mesh.vertices.size()));
    if (inserted) mesh.vertices.push_back(q);
    return it->second;
  };
  std::vector<std::uint32_t> grid;
  for (std::size_t p = 0; p < set.patches.size(); ++p) {
    const auto c = controlPoints(set, p);
    const auto b = boundaries(c);
    const int nu = resolutions[p][0], nv = resolutions[p][1];
    // Point (i, j) at u = i / nu, v = j / nv; boundary points from their canonical curve.
    auto onEdge = [&](int e, int k, int segments) {
      const Edge edge = canonical(b[std::size_t(e)]);
      return edge.reversed ? cubic(edge.points, double(segments - k) / segments) : cubic(edge.points, double(k) / segments);
    };
    grid.assign(std::size_t((nu + 1) * (nv + 1)), 0);
    for (int i = 0; i <= nu; ++i)
      for (int j = 0; j <= nv; ++j) {
        glm::dvec3 q;
        if (j == 0) q = onEdge(0, i, nu);
        else if (j == nv) q = onEdge(1, i, nu);
        else if (i == 0) q = onEdge(2, j, nv);
        else if (i == nu) q = onEdge(3, j, nv);
        else {
          std::array<glm::dvec3, 4> column;
          for (int r = 0; r < 4; ++r)
            column[std::size_t(r)] = cubic({c[std::size_t(4 * r)], c[std::size_t(4 * r + 1)], c[std::size_t(4 * r + 2)],
                                            c[std::size_t(4 * r + 3)]},
                                           double(j) / nv);
          q = cubic(column, double(i) / nu);
        }
        grid[std::size_t(i * (nv + 1) + j)] = vertex(q);
      }
    auto add = [&](std::uint32_t x, std::uint32_t y, std::uint32_t z) {
      if (x != y && y != z && x != z) mesh.addTriangle(x, y, z);
    };
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        const std::uint32_t a = grid[std::size_t(i * (nv + 1) + j)], bq = grid[std::size_t((i + 1) * (nv + 1) + j)],
                            cq = grid[std::size_t((i + 1) * (nv + 1) + j + 1)], d = grid[std::size_t(i * (nv + 1) + j + 1)];
        // dv x du is outward: (a, d, c) and (a, c, b).
        add(a, d, cq);
        add(a, cq, bq);
      }
  }
  return mesh;
}

}  // namespace zbuf
