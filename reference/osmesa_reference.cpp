// The OSMesa backend of the reference. See osmesa_reference.h. The matrices go to OpenGL
// unchanged (glLoadMatrixd); the state is contract section 7's.
#include "reference/osmesa_reference.h"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "renderer/pipeline/frustum_rule.h"
#include "renderer/pipeline/vertex_transform.h"

namespace zbuf {
const char* driverName(ReferenceDriver d) { return d == ReferenceDriver::Llvmpipe ? "llvmpipe" : "softpipe"; }

namespace {

struct Context {
  OSMesaContext ctx = nullptr;
  ReferenceDriver driver;
};

Context& contextFor(ReferenceDriver driver) {
  static Context context{nullptr, driver};
  if (!context.ctx) {
    setenv("GALLIUM_DRIVER", driverName(driver), 1);
    context.ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!context.ctx) throw ReferenceError("OSMesa could not create a context");
    context.driver = driver;
  } else if (context.driver != driver) {
    throw ReferenceError(std::string("this process already renders with ") +
                         driverName(context.driver) + "; run " + driverName(driver) +
                         " in a process of its own");
  }
  return context;
}

}  // namespace

RenderResult renderReference(const TriangleSoup& soup, std::span<const std::uint32_t> colors,
                             const RenderJob& job, ReferenceDriver driver) {
  Context& context = contextFor(driver);
  std::vector<std::uint8_t> rgba(std::size_t(job.width) * job.height * 4);
  if (!OSMesaMakeCurrent(context.ctx, rgba.data(), GL_UNSIGNED_BYTE, job.width, job.height))
    throw ReferenceError("OSMesaMakeCurrent failed for a " + std::to_string(job.width) + "x" +
                         std::to_string(job.height) + " canvas");

  RenderResult r;
  r.width = job.width;
  r.height = job.height;
  r.depthFormat = DepthFormat::Z24;
  r.renderer = std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + " | " +
               reinterpret_cast<const char*>(glGetString(GL_VERSION));
  r.counts.input = soup.input;
  r.counts.degenerate3d = soup.degenerate3d;

  // Mode discard, on the CPU: OpenGL would clip instead.
  const glm::mat4 clipFromWorld = clipFromWorldFloat(job.clipFromEye, job.eyeFromWorld);
  std::vector<float> positions;
  std::vector<std::uint8_t> vertexColors;
  positions.reserve(soup.positions.size() * 3);
  vertexColors.reserve(soup.positions.size() * 3);
  for (std::size_t t = 0; t < soup.size(); ++t) {
    std::uint8_t code = 0;
    for (int v = 0; v < 3; ++v) code |= outcode(transformToClip(clipFromWorld, soup.positions[3 * t + v]));
    if (code != 0) {
      ++r.counts.outside;
      continue;
    }
    for (int v = 0; v < 3; ++v) {
      const glm::vec3& p = soup.positions[3 * t + v];
      positions.insert(positions.end(), {p.x, p.y, p.z});
      vertexColors.insert(vertexColors.end(), {std::uint8_t(colors[t] >> 16),
                                               std::uint8_t(colors[t] >> 8),
                                               std::uint8_t(colors[t])});
    }
  }

  glViewport(0, 0, job.width, job.height);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(glm::value_ptr(job.clipFromEye));
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(glm::value_ptr(job.eyeFromWorld));
  glShadeModel(GL_FLAT);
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
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, positions.data());
  glColorPointer(3, GL_UNSIGNED_BYTE, 0, vertexColors.data());
  const GLsizei vertexCount = static_cast<GLsizei>(positions.size() / 3);
  if (vertexCount > 0) glDrawArrays(GL_TRIANGLES, 0, vertexCount);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glFinish();

  // glReadPixels gives the bottom row first; RenderResult holds the top row first.
  std::vector<std::uint8_t> readColor(rgba.size());
  std::vector<GLuint> readDepth(std::size_t(job.width) * job.height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, job.width, job.height, GL_RGBA, GL_UNSIGNED_BYTE, readColor.data());
  glReadPixels(0, 0, job.width, job.height, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, readDepth.data());
  const std::size_t n = std::size_t(job.width) * job.height;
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

}  // namespace zbuf
