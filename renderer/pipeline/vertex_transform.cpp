// Stage: pipeline, vertex transform. See vertex_transform.h.
#include "renderer/pipeline/vertex_transform.h"

namespace zbuf {

glm::mat4 clipFromWorldFloat(const glm::dmat4& clipFromEye, const glm::dmat4& eyeFromWorld) {
  const glm::mat4 a(clipFromEye), b(eyeFromWorld);
  glm::mat4 m;
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row)
      m[col][row] = a[0][row] * b[col][0] + a[1][row] * b[col][1] + a[2][row] * b[col][2] +
                    a[3][row] * b[col][3];
  return m;
}

}  // namespace zbuf
