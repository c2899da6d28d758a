# zbuf::core   math, view, scene, framebuffer, the render job types, and the contract's
#              float32 vertex transform and frustum rule: what the software renderer and
#              the OpenGL reference share. Needs GLM only.
# zbuf::renderer  the software pipeline (pipeline/, raster/, render/) on top of core.
# zbuf::imageio   image files through OpenImageIO.
add_library(zbuf_core STATIC
  math/transform.cpp
  view/view.cpp
  view/sample_offsets.cpp
  scene/triangle_soup.cpp
  scene/triangulate.cpp
  scene/triangle_colors.cpp
  scene/generators.cpp
  scene/load_scene.cpp
  scene/composer.cpp
  scene/composer_ascii_reader.cpp
  scene/composer_binary_reader.cpp
  framebuffer/framebuffer.cpp
  framebuffer/depth_visualization.cpp
  pipeline/vertex_transform.cpp
  pipeline/frustum_rule.cpp
  framebuffer/sample_accumulator.cpp
  render/render_job.cpp
)
add_library(zbuf::core ALIAS zbuf_core)
target_include_directories(zbuf_core PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(zbuf_core PUBLIC glm::glm)
zbuf_set_target_options(zbuf_core)

add_library(zbuf_renderer STATIC
  pipeline/triangle_setup.cpp
  raster/rasterize_triangle.cpp
  render/software_renderer.cpp
)
add_library(zbuf::renderer ALIAS zbuf_renderer)
target_link_libraries(zbuf_renderer PUBLIC zbuf::core)
zbuf_set_target_options(zbuf_renderer)

add_library(zbuf_imageio STATIC io/image_io.cpp)
add_library(zbuf::imageio ALIAS zbuf_imageio)
target_include_directories(zbuf_imageio PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(zbuf_imageio PRIVATE PkgConfig::OpenImageIO)
zbuf_set_target_options(zbuf_imageio)

# zbuf::assimp: foreign meshes through Assimp, plugged into loadScene by the front ends.
pkg_check_modules(assimp REQUIRED IMPORTED_TARGET assimp)
add_library(zbuf_assimp STATIC scene/assimp_mesh.cpp)
add_library(zbuf::assimp ALIAS zbuf_assimp)
target_link_libraries(zbuf_assimp PUBLIC zbuf::core PRIVATE PkgConfig::assimp)
zbuf_set_target_options(zbuf_assimp)
