# One target per folder, each linking only what is below it:
# zbuf::core        math/, view/, scene/, framebuffer/, io/: the ground floor. Needs GLM (and
#                   nlohmann's JSON, header-only, inside io/json_places.cpp).
# zbuf::render_job  render/render_job.*: what a render takes and gives back, the hand-off from
#                   a front end to the software renderer or to the OpenGL reference.
# zbuf::pipeline    pipeline/: the contract's float32 vertex transform and frustum rule, which
#                   the software renderer and the reference share so that they agree bit for bit.
# zbuf::renderer    the software renderer (render/, with raster/'s headers) on top of them.
# zbuf::imageio   image files through OpenImageIO (loaded as a module when first used).
# zbuf::build_info the version and git commit built from (io/build_info.h).
add_library(zbuf_core STATIC
  math/transform.cpp
  math/trackball.cpp
  view/view.cpp
  view/sample_offsets.cpp
  view/projection.cpp
  scene/triangle_soup.cpp
  scene/triangulate.cpp
  scene/triangle_colors.cpp
  scene/triangle_origin.cpp
  scene/generators.cpp
  scene/indexed_mesh.cpp
  scene/quadrics.cpp
  scene/bezier_patches.cpp
  scene/fractals.cpp
  scene/scene_graph.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/teapot_data.cpp
  scene/load_scene.cpp
  scene/scene_file.cpp
  scene/printable.cpp
  scene/composer.cpp
  scene/composer_ascii_reader.cpp
  scene/composer_binary_reader.cpp
  framebuffer/framebuffer.cpp
  framebuffer/depth_visualization.cpp
  framebuffer/sample_accumulator.cpp
  io/module_loader.cpp
  io/data_dir.cpp
  io/subprocess.cpp
  io/json_places.cpp
  io/machine_info.cpp
  io/atomic_file.cpp
)
add_library(zbuf::core ALIAS zbuf_core)
# The teapot's patches compiled in from examples/teapot.bpt (the one copy of the data).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/examples/teapot.bpt")
file(READ "${PROJECT_SOURCE_DIR}/examples/teapot.bpt" ZBUF_TEAPOT_TEXT)
configure_file(scene/teapot_data.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/teapot_data.cpp" @ONLY)
target_include_directories(zbuf_core PUBLIC "${PROJECT_SOURCE_DIR}")
# nlohmann's JSON is header-only, and only io/json_places.cpp reads it: no header of core's shows it.
target_link_libraries(zbuf_core PUBLIC glm::glm ${CMAKE_DL_LIBS} PRIVATE nlohmann_json::nlohmann_json)
# Position-independent: the reference module links it.
set_target_properties(zbuf_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The source tree: where a binary run from its build folder finds its data (io/data_dir.h).
target_compile_definitions(zbuf_core PRIVATE ZBUF_MODULE_BUILD_DIR="${ZBUF_MODULE_BUILD_DIR}"
                                             ZBUF_MODULE_INSTALL_SUBDIR="${ZBUF_MODULE_INSTALL_SUBDIR}"
                                             ZBUF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
zbuf_set_target_options(zbuf_core)

# zbuf::build_info: the version and commit (io/build_info.h), regenerated at every build.
add_custom_target(zbuf_build_info_stamp
  COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp"
          "-DVERSION=${PROJECT_VERSION}" -P "${PROJECT_SOURCE_DIR}/cmake/ZbufBuildInfo.cmake"
  BYPRODUCTS "${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp"
  VERBATIM)
add_library(zbuf_build_info STATIC "${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp")
add_library(zbuf::build_info ALIAS zbuf_build_info)
add_dependencies(zbuf_build_info zbuf_build_info_stamp)
target_include_directories(zbuf_build_info PUBLIC "${PROJECT_SOURCE_DIR}")
set_target_properties(zbuf_build_info PROPERTIES POSITION_INDEPENDENT_CODE ON)
zbuf_set_target_options(zbuf_build_info)

add_library(zbuf_render_job STATIC render/render_job.cpp)
add_library(zbuf::render_job ALIAS zbuf_render_job)
target_link_libraries(zbuf_render_job PUBLIC zbuf::core)
add_library(zbuf_pipeline STATIC pipeline/vertex_transform.cpp pipeline/frustum_rule.cpp pipeline/raster_batch.cpp)
add_library(zbuf::pipeline ALIAS zbuf_pipeline)
target_link_libraries(zbuf_pipeline PUBLIC zbuf::render_job)
foreach(target zbuf_render_job zbuf_pipeline)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)  # as core: the reference module links them
  zbuf_set_target_options(${target})
endforeach()

# The pass kernel is compiled once per CPU level (render/pass_kernel.h): a portable build,
# and on x86-64 one for x86-64-v3 (AVX2, FMA) and one for x86-64-v4 (AVX-512), chosen at run
# time. The v4 build is the v3 source compiled for AVX-512: the compiler's masked moves and
# compares pay on AVX-512 machines (docs/performance-history.md), with the same bits.
#
# zbuf_add_kernel(TARGET NAMESPACE [ABI] [compile options...]): one build of the pass kernel.
function(zbuf_add_kernel target namespace)
  add_library(${target} OBJECT render/pass_kernel.cpp)
  target_compile_definitions(${target} PRIVATE ZBUF_KERNEL_NAMESPACE=${namespace})
  set(options ${ARGN})
  if(options)
    list(POP_FRONT options abi)
    target_compile_definitions(${target} PRIVATE ZBUF_KERNEL_ABI=${abi})
    target_compile_options(${target} PRIVATE ${options})
  endif()
  target_link_libraries(${target} PUBLIC zbuf::pipeline)
  zbuf_set_target_options(${target})
  set(zbuf_kernels ${zbuf_kernels} $<TARGET_OBJECTS:${target}> PARENT_SCOPE)
endfunction()
set(zbuf_kernels)
zbuf_add_kernel(zbuf_kernel_portable kernel_portable)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  zbuf_add_kernel(zbuf_kernel_v3 kernel_x86_64_v3 abi_x86_64_v3 -march=x86-64-v3)
  zbuf_add_kernel(zbuf_kernel_v4 kernel_x86_64_v4 abi_x86_64_v4 -march=x86-64-v4)
  set(zbuf_have_v3 ON)
endif()

find_package(Threads REQUIRED)
add_library(zbuf_renderer STATIC
  render/software_renderer.cpp
  render/pass_kernel_dispatch.cpp
  render/stripe_balance.cpp
  render/worker_pool.cpp
  ${zbuf_kernels}
)
add_library(zbuf::renderer ALIAS zbuf_renderer)
target_link_libraries(zbuf_renderer PUBLIC zbuf::pipeline Threads::Threads)
if(zbuf_have_v3)
  target_compile_definitions(zbuf_renderer PRIVATE ZBUF_HAVE_X86_64_V3 ZBUF_HAVE_X86_64_V4)
endif()
zbuf_set_target_options(zbuf_renderer)

# Image files through two modules that zbuf::imageio opens at their first use, since
# loading their libraries would cost every start (scripts/startup-time): PNG and EXR through
# libpng and OpenEXR (libzbuf-pngexr.so, milliseconds), every other format through
# OpenImageIO (libzbuf-imageio.so, its hundreds of shared objects).
pkg_check_modules(zbuf_png_exr REQUIRED IMPORTED_TARGET GLOBAL libpng OpenEXR zlib)  # GLOBAL: test_image_files makes its inputs with them
set(zbuf_png_exr_sources io/image_files_png.cpp io/image_files_exr.cpp io/image_files_module.cpp)
if(ZBUF_LINK_MODULES)
  add_library(zbuf_imageio STATIC io/image_io.cpp io/image_io_oiio.cpp ${zbuf_png_exr_sources})
  target_link_libraries(zbuf_imageio PUBLIC zbuf::core PRIVATE PkgConfig::OpenImageIO PkgConfig::zbuf_png_exr)
  target_compile_definitions(zbuf_imageio PRIVATE ZBUF_LINK_MODULES)
else()
  zbuf_add_module(zbuf_imageio_module zbuf-imageio io/image_io_oiio.cpp)
  target_link_libraries(zbuf_imageio_module PRIVATE PkgConfig::OpenImageIO)
  zbuf_add_module(zbuf_pngexr_module zbuf-pngexr ${zbuf_png_exr_sources})
  target_link_libraries(zbuf_pngexr_module PRIVATE PkgConfig::zbuf_png_exr)
  add_library(zbuf_imageio STATIC io/image_io.cpp)
  target_link_libraries(zbuf_imageio PUBLIC zbuf::core)
  add_dependencies(zbuf_imageio zbuf_imageio_module zbuf_pngexr_module)
endif()
add_library(zbuf::imageio ALIAS zbuf_imageio)
target_include_directories(zbuf_imageio PUBLIC "${PROJECT_SOURCE_DIR}")
zbuf_set_target_options(zbuf_imageio)

# zbuf::assimp: foreign meshes through Assimp, plugged into loadScene by the front ends.
pkg_check_modules(assimp REQUIRED IMPORTED_TARGET GLOBAL assimp)  # GLOBAL: test_hierarchy reads Assimp too
# Assimp itself runs in zbuf-import, a helper process (scene/assimp_sandbox.h), built beside
# the modules and installed with them, where the sandbox looks for it.
add_library(zbuf_assimp_import STATIC scene/assimp_import.cpp)
target_link_libraries(zbuf_assimp_import PUBLIC zbuf::core PRIVATE PkgConfig::assimp)
zbuf_set_target_options(zbuf_assimp_import)
add_executable(zbuf-import scene/import_helper_main.cpp)
target_link_libraries(zbuf-import PRIVATE zbuf_assimp_import)
set_target_properties(zbuf-import PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${ZBUF_MODULE_BUILD_DIR}")
zbuf_set_target_options(zbuf-import)
if(ZBUF_BUILD_FUZZERS)
  # Its code carries libFuzzer's coverage hooks (zbuf_set_target_options); the runtime
  # without libFuzzer's main defines them.
  target_link_options(zbuf-import PRIVATE -fsanitize=fuzzer-no-link)
endif()
install(TARGETS zbuf-import RUNTIME DESTINATION "${ZBUF_MODULE_INSTALL_SUBDIR}")
add_library(zbuf_assimp STATIC scene/assimp_mesh.cpp scene/gltf_hierarchy.cpp scene/assimp_sandbox.cpp)
add_library(zbuf::assimp ALIAS zbuf_assimp)
# zbuf_assimp_import for the fork fallback, when a program runs without its helper.
target_link_libraries(zbuf_assimp PUBLIC zbuf::core PRIVATE zbuf_assimp_import PkgConfig::assimp)
add_dependencies(zbuf_assimp zbuf-import)
zbuf_set_target_options(zbuf_assimp)

# zbuf::session: the viewing state every front end drives (session/viewing_state.h): the
# loaded scene and camera, the sliders, the modes, render requests and the command line, and
# `zbuf render`'s view options read into it (session/render_options.h).
add_library(zbuf_session STATIC session/viewing_state.cpp session/render_options.cpp session/hierarchy_editor.cpp
                                session/mesh_editing.cpp session/navigation.cpp session/edited_scene.cpp)
add_library(zbuf::session ALIAS zbuf_session)
target_link_libraries(zbuf_session PUBLIC zbuf::render_job zbuf::animation PRIVATE zbuf::assimp)
zbuf_set_target_options(zbuf_session)

# zbuf::command_line: the view options' table given to CLI11, for the zbuf command and zbuf-view.
add_library(zbuf_command_line STATIC session/render_options_cli11.cpp)
add_library(zbuf::command_line ALIAS zbuf_command_line)
target_link_libraries(zbuf_command_line PUBLIC zbuf::session CLI11::CLI11)
zbuf_set_target_options(zbuf_command_line)

# zbuf::animation: keyframed motion (animation/keyframes.h) and where a scene's triangles are
# at a time (animation/scene_animation.h), for motion blur and `zbuf animate`.
add_library(zbuf_animation STATIC animation/keyframes.cpp animation/scene_animation.cpp)
add_library(zbuf::animation ALIAS zbuf_animation)
target_link_libraries(zbuf_animation PUBLIC zbuf::core PRIVATE nlohmann_json::nlohmann_json)
zbuf_set_target_options(zbuf_animation)
