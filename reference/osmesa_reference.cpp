// The OSMesa backend of the reference. See osmesa_reference.h. The matrices go to OpenGL
// unchanged (glLoadMatrixd); the state is contract section 7's.
#include "reference/osmesa_reference.h"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "renderer/framebuffer/sample_accumulator.h"
#include "renderer/math/transform.h"
#include "renderer/pipeline/frustum_rule.h"

namespace zbuf {

namespace {

using GenQueries = void (*)(GLsizei, GLuint*);
using BeginQuery = void (*)(GLenum, GLuint);
using EndQuery = void (*)(GLenum);
using GetQueryObjectuiv = void (*)(GLuint, GLenum, GLuint*);
using DeleteQueries = void (*)(GLsizei, const GLuint*);
constexpr GLenum kSamplesPassed = 0x8914, kQueryResult = 0x8866;

class OsmesaBackend final : public ReferenceBackend {
 public:
  explicit OsmesaBackend(ReferenceDriver driver) : driver_(driver) {
    setenv("GALLIUM_DRIVER", driverName(driver), 1);
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!ctx_) throw ReferenceError("OSMesa could not create a context");
  }
  ~OsmesaBackend() override { OSMesaDestroyContext(ctx_); }

  ReferenceDriver driver() const { return driver_; }

  std::string description() override {
    makeCurrent(1, 1);
    return std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + " | " +
           reinterpret_cast<const char*>(glGetString(GL_VERSION));
  }

  ViewMatrices matrices(const ViewParams& p, const std::optional<Camera>& camera, glm::dvec2 shift) override {
    validate(p);
    makeCurrent(1, 1);
    ViewMatrices m;
    const ViewMatrices ours = makeViewMatrices(p, camera);  // only for the frustum planes
    const Frustum& f = ours.frustum;
    m.frustum = f;
    const double dx = -shift.x * (f.right - f.left) / p.width, dy = -shift.y * (f.top - f.bottom) / p.height;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const ProjectionParams& q = p.projection;
    if (q.kind == Projection::ClipSpace) {
      glTranslated(2 * shift.x / p.width, 2 * shift.y / p.height, 0);
      glMatrixMode(GL_MODELVIEW);
      glLoadIdentity();
      glGetDoublev(GL_PROJECTION_MATRIX, glm::value_ptr(m.clipFromEye));
      glGetDoublev(GL_MODELVIEW_MATRIX, glm::value_ptr(m.eyeFromWorld));
      return m;
    }
    if (!q.parallel()) {
      glFrustum(f.left + dx, f.right + dx, f.bottom + dy, f.top + dy, f.zNear, f.zFar);
    } else {
      glOrtho(f.left + dx, f.right + dx, f.bottom + dy, f.top + dy, f.zNear, f.zFar);
      if (q.kind == Projection::Oblique) {
        // OpenGL has no oblique call: the shear goes on the stack as a matrix.
        const glm::dmat4 shear = obliqueShear(q.length, q.phi, p.d1);
        glMultMatrixd(glm::value_ptr(shear));
      }
    }
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslated(p.tx, p.ty, p.tz);
    glTranslated(0, 0, -p.d1);
    glRotated(p.rz, 0, 0, 1);
    glRotated(p.ry, 0, 1, 0);
    glRotated(p.rx, 1, 0, 0);
    if (q.kind == Projection::Axonometric) {
      glRotated(q.alpha, 1, 0, 0);
      glRotated(q.beta, 0, 1, 0);
    } else if (q.kind == Projection::Oblique && q.face == ObliqueFace::ZY) {
      glRotated(-90, 0, 1, 0);
    } else if (q.kind == Projection::Oblique && q.face == ObliqueFace::XZ) {
      glRotated(90, 1, 0, 0);
    }
    if (camera) {
      glTranslated(0, 0, camera->focalDistance);
      const glm::dvec3 eye(camera->position), centre = eye + glm::dvec3(camera->viewDirection), up(camera->orthoUp);
      gluLookAt(eye.x, eye.y, eye.z, centre.x, centre.y, centre.z, up.x, up.y, up.z);
    }
    glGetDoublev(GL_PROJECTION_MATRIX, glm::value_ptr(m.clipFromEye));
    glGetDoublev(GL_MODELVIEW_MATRIX, glm::value_ptr(m.eyeFromWorld));
    return m;
  }

  RenderResult render(const TriangleSoup& soup, std::span<const std::uint32_t> colors, const RenderJob& job) override {
    return renderPass(soup, colors, job, nullptr);
  }

  RenderResult render(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                      std::span<const RenderJob> passes, const PassObserver& observer) override {
    if (passes.size() == 1) {
      RenderResult r = renderPass(soup, colors, passes[0], nullptr);
      r.passCounts = {r.counts};
      if (observer) observer(1, r);
      return r;
    }
    const std::vector<std::uint8_t> discard = outsideInAnyPass(soup, passes);
    SampleAccumulator accumulator;
    accumulator.reset(passes[0].width, passes[0].height);
    RenderResult out;
    for (const RenderJob& job : passes) {
      RenderResult pass = renderPass(soup, colors, job, &discard);
      pass.passCounts = {pass.counts};
      if (observer) observer(int(out.passCounts.size() + 1), pass);
      accumulator.add(pass.rgb, pass.depth);
      out.counts += pass.counts;
      out.passCounts.push_back(pass.counts);
      out.width = pass.width, out.height = pass.height, out.renderer = pass.renderer;
    }
    out.depthFormat = DepthFormat::Z24;
    accumulator.resolve(out.rgb, out.depth);
    return out;
  }

 private:
  RenderResult renderPass(const TriangleSoup& soup, std::span<const std::uint32_t> colors, const RenderJob& job,
                          const std::vector<std::uint8_t>* discard) {
    const std::shared_ptr<const TriangleSoup> drawn = passSoup(job, soup);
    makeCurrent(job.width, job.height);
    RenderResult r;
    r.width = job.width;
    r.height = job.height;
    r.depthFormat = DepthFormat::Z24;
    r.renderer = description();  // leaves the context current on a 1x1 buffer
    makeCurrent(job.width, job.height);
    r.counts.input = soup.input;
    r.counts.degenerate3d = soup.degenerate3d;

    // Mode discard, on the CPU: OpenGL would clip instead.
    const std::vector<std::uint8_t> ownRule = discard ? std::vector<std::uint8_t>{}
                                                      : outsideInAnyPass(soup, std::span<const RenderJob>(&job, 1));
    r.counts.outside = loadArrays(*drawn, colors, discard ? *discard : ownRule, colorsPerTriangle(job));

    glViewport(0, 0, job.width, job.height);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(glm::value_ptr(job.clipFromEye));
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(glm::value_ptr(job.eyeFromWorld));
    applyContractState(job.shading);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    const auto genQueries = reinterpret_cast<GenQueries>(OSMesaGetProcAddress("glGenQueries"));
    const auto beginQuery = reinterpret_cast<BeginQuery>(OSMesaGetProcAddress("glBeginQuery"));
    const auto endQuery = reinterpret_cast<EndQuery>(OSMesaGetProcAddress("glEndQuery"));
    const auto getResult = reinterpret_cast<GetQueryObjectuiv>(OSMesaGetProcAddress("glGetQueryObjectuiv"));
    const auto deleteQueries = reinterpret_cast<DeleteQueries>(OSMesaGetProcAddress("glDeleteQueries"));
    const bool queries = genQueries && beginQuery && endQuery && getResult && deleteQueries;
    GLuint query = 0;
    if (queries) {
      genQueries(1, &query);
      beginQuery(kSamplesPassed, query);
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, positions_.data());
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, vertexColors_.data());
    const GLsizei vertexCount = static_cast<GLsizei>(positions_.size() / 3);
    if (vertexCount > 0) glDrawArrays(GL_TRIANGLES, 0, vertexCount);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    if (queries) {
      endQuery(kSamplesPassed);
      GLuint passed = 0;
      getResult(query, kQueryResult, &passed);
      deleteQueries(1, &query);
      r.counts.fragmentsWritten = passed;
    }
    glFinish();

    // glReadPixels gives the bottom row first; RenderResult holds the top row first.
    const std::size_t n = std::size_t(job.width) * job.height;
    std::vector<std::uint8_t> readColor(n * 4);
    std::vector<GLuint> readDepth(n);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, job.width, job.height, GL_RGBA, GL_UNSIGNED_BYTE, readColor.data());
    glReadPixels(0, 0, job.width, job.height, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, readDepth.data());
    r.rgb.resize(n * 3);
    r.depth.resize(n);
    r.depthZ24.resize(n);
    for (int row = 0; row < job.height; ++row) {
      const std::size_t src = std::size_t(job.height - 1 - row) * job.width, dst = std::size_t(row) * job.width;
      for (int x = 0; x < job.width; ++x) {
        for (int c = 0; c < 3; ++c) r.rgb[3 * (dst + x) + c] = readColor[4 * (src + x) + c];
        const std::uint32_t z24 = readDepth[src + x] >> 8;
        r.depthZ24[dst + x] = z24;
        r.depth[dst + x] = static_cast<float>(double(z24) / double(kZ24Max));
      }
    }
    return r;
  }

  void prepare(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
               std::span<const RenderJob> passes) override {
    prepared_.assign(passes.begin(), passes.end());
    const std::vector<std::uint8_t> outside = outsideInAnyPass(soup, passes);
    // Passes whose triangles move get arrays of their own, made here so that the timed
    // redraw only points OpenGL at them.
    movingArrays_.clear();
    for (const RenderJob& job : passes)
      if (job.motion) {
        loadArrays(*passSoup(job, soup), colors, outside, colorsPerTriangle(job));
        movingArrays_.push_back(positions_);
      }
    loadArrays(soup, colors, outside, colorsPerTriangle(passes[0]));
    makeCurrent(passes[0].width, passes[0].height);
    applyContractState(passes[0].shading);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, positions_.data());
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, vertexColors_.data());
  }

  void redrawPrepared(std::vector<std::uint8_t>& rgb) override {
    const RenderJob& first = prepared_.front();
    const std::size_t n = std::size_t(first.width) * first.height;
    readBack_.resize(4 * n);
    if (prepared_.size() > 1) accumulator_.reset(first.width, first.height);
    std::size_t moving = 0;
    for (const RenderJob& job : prepared_) {
      glViewport(0, 0, job.width, job.height);
      glMatrixMode(GL_PROJECTION);
      glLoadMatrixd(glm::value_ptr(job.clipFromEye));
      glMatrixMode(GL_MODELVIEW);
      glLoadMatrixd(glm::value_ptr(job.eyeFromWorld));
      glVertexPointer(3, GL_FLOAT, 0, job.motion ? movingArrays_[moving++].data() : positions_.data());
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      if (!positions_.empty()) glDrawArrays(GL_TRIANGLES, 0, GLsizei(positions_.size() / 3));
      glFinish();
      glReadPixels(0, 0, job.width, job.height, GL_RGBA, GL_UNSIGNED_BYTE, readBack_.data());
      rgb.resize(3 * n);
      for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) rgb[3 * i + c] = readBack_[4 * i + c];
      if (prepared_.size() > 1) {
        passDepth_.assign(n, 1.0f);  // the timing needs the colour only
        accumulator_.add(rgb, passDepth_);
      }
    }
    if (prepared_.size() > 1) accumulator_.resolve(rgb, passDepth_);
  }

  // The vertex arrays (positions, and each triangle's colour on all three vertices, so GL_FLAT's
  // provoking vertex gives it; smooth: each vertex's own, three colours per triangle) of the
  // triangles not marked outside. Returns how many were.
  std::uint64_t loadArrays(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                           const std::vector<std::uint8_t>& outside, std::size_t colorsPerTriangle) {
    if (colors.size() < soup.size() * colorsPerTriangle)
      throw ReferenceError(std::to_string(colors.size()) + " colours for " + std::to_string(soup.size()) + " triangles");
    positions_.clear();
    vertexColors_.clear();
    std::uint64_t skipped = 0;
    for (std::size_t t = 0; t < soup.size(); ++t) {
      if (outside[t]) {
        ++skipped;
        continue;
      }
      for (int v = 0; v < 3; ++v) {
        const glm::vec3& p = soup.positions[3 * t + v];
        positions_.insert(positions_.end(), {p.x, p.y, p.z});
        const std::uint32_t c = colorsPerTriangle == 3 ? colors[3 * t + std::size_t(v)] : colors[t];
        vertexColors_.insert(vertexColors_.end(), {std::uint8_t(c >> 16), std::uint8_t(c >> 8), std::uint8_t(c)});
      }
    }
    return skipped;
  }

  // Contract section 7's state: flat colour, back faces culled (front = counter-clockwise),
  // GL_LESS against a depth buffer cleared to 1, no lighting, no dithering. Smooth shading (an
  // extension of the contract, triangle_colors.h) is GL_SMOOTH.
  static void applyContractState(Shading shading) {
    glShadeModel(shading == Shading::Smooth ? GL_SMOOTH : GL_FLAT);
    glDisable(GL_LIGHTING);
    glDisable(GL_DITHER);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthRange(0.0, 1.0);
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
  }

  void makeCurrent(int w, int h) {
    const std::size_t need = std::size_t(w) * std::size_t(h) * 4;
    if (buffer_.size() < need) buffer_.resize(need);
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, w, h))
      throw ReferenceError("OSMesaMakeCurrent failed for a " + std::to_string(w) + "x" + std::to_string(h) + " canvas");
  }

  ReferenceDriver driver_;
  OSMesaContext ctx_ = nullptr;
  std::vector<std::uint8_t> buffer_;
  std::vector<float> positions_;
  std::vector<std::uint8_t> vertexColors_;
  std::vector<RenderJob> prepared_;
  std::vector<std::vector<float>> movingArrays_;  // positions of each pass with a soup of its own
  std::vector<std::uint8_t> readBack_;
  std::vector<float> passDepth_;
  SampleAccumulator accumulator_;
};

}  // namespace

ReferenceBackend& osmesaBackend(ReferenceDriver driver) {
  static std::unique_ptr<OsmesaBackend> backend;
  if (!backend) backend = std::make_unique<OsmesaBackend>(driver);
  if (backend->driver() != driver)
    throw ReferenceError(std::string("this process already renders with ") + driverName(backend->driver()) + "; run " +
                         driverName(driver) + " in a process of its own");
  return *backend;
}

}  // namespace zbuf
