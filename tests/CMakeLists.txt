# The Catch2 suites, discovered by CTest one test case at a time.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(zbuf_test_main STATIC support/test_main.cpp)
target_link_libraries(zbuf_test_main PUBLIC Catch2::Catch2)
zbuf_set_target_options(zbuf_test_main)

# zbuf_add_suite(name sources... LIBS libs...)
function(zbuf_add_suite name)
  cmake_parse_arguments(S "" "" "LIBS" ${ARGN})
  add_executable(${name} ${S_UNPARSED_ARGUMENTS})
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE zbuf_test_main ${S_LIBS})
  zbuf_set_target_options(${name})
  # A test case that cannot run here (no x86-64-v3 kernel, no test models) says "skipped:"
  # and CTest reports it skipped, not passed. A case that hangs (a thread pool's deadlock)
  # fails after 10 minutes, named, rather than running until CI's own limit. A name that CTest
  # cannot hand back to Catch2 whole (a ';' splits a CMake list) would run nothing and pass:
  # "No test cases matched" fails it instead.
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:"
                       FAIL_REGULAR_EXPRESSION "No test cases matched" TIMEOUT 600)
endfunction()

zbuf_add_suite(test_math math/test_transform.cpp math/test_trackball.cpp LIBS zbuf::core)
zbuf_add_suite(test_io io/test_subprocess.cpp LIBS zbuf::core)
zbuf_add_suite(test_image_files io/test_image_files.cpp LIBS zbuf::imageio PkgConfig::OpenImageIO PkgConfig::zbuf_png_exr)
zbuf_add_suite(test_view view/test_view.cpp view/test_sample_offsets.cpp LIBS zbuf::renderer)
zbuf_add_suite(test_scene scene/test_colors.cpp scene/test_triangulate.cpp scene/test_composer.cpp scene/test_limits.cpp scene/test_primitives.cpp LIBS zbuf::core)
target_compile_definitions(test_scene PRIVATE ZBUF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
zbuf_add_suite(test_pipeline
  pipeline/test_fill_rule.cpp
  pipeline/test_zbuffer.cpp
  pipeline/test_rejection.cpp
  pipeline/test_kernels.cpp
  pipeline/test_clipping.cpp
  pipeline/test_smooth_shading.cpp
  render/test_worker_pool.cpp
  render/test_worker_allocations.cpp
  render/test_stripe_balance.cpp
  LIBS zbuf::renderer)
zbuf_add_suite(test_assimp_models scene/test_assimp_models.cpp scene/test_import_sandbox.cpp LIBS zbuf::assimp)
target_compile_definitions(test_assimp_models PRIVATE ZBUF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
zbuf_add_suite(test_hierarchy scene/test_hierarchy.cpp LIBS zbuf::assimp PkgConfig::assimp)
target_compile_definitions(test_hierarchy PRIVATE ZBUF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

zbuf_add_suite(test_cli cli/test_cli.cpp LIBS zbuf::imageio nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE ZBUF_EXE="$<TARGET_FILE:zbuf>" ZBUF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli zbuf)
if(ZBUF_LINK_MODULES)
  target_compile_definitions(test_cli PRIVATE ZBUF_LINK_MODULES)
  add_test(NAME "test_cli: zbuf starts without its modules: skipped (this build links them in)"
           COMMAND ${CMAKE_COMMAND} -E echo "skipped: a sanitizer build links the modules in")
  set_tests_properties("test_cli: zbuf starts without its modules: skipped (this build links them in)" PROPERTIES
                       SKIP_REGULAR_EXPRESSION "skipped:")
endif()
if(ZBUF_HAVE_REFERENCE)
  target_compile_definitions(test_cli PRIVATE ZBUF_HAVE_REFERENCE)
endif()

# zbuf conform as a CI job runs it: shards and their merge, a baseline, the history.
zbuf_add_suite(test_ci cli/test_shards.cpp cli/test_baseline.cpp LIBS nlohmann_json::nlohmann_json SQLite::SQLite3)
target_compile_definitions(test_ci PRIVATE ZBUF_EXE="$<TARGET_FILE:zbuf>" ZBUF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_ci zbuf)
if(ZBUF_HAVE_REFERENCE)
  target_compile_definitions(test_ci PRIVATE ZBUF_HAVE_REFERENCE)
endif()

zbuf_add_suite(test_animate cli/test_animate.cpp LIBS zbuf::imageio)
target_compile_definitions(test_animate PRIVATE ZBUF_EXE="$<TARGET_FILE:zbuf>" ZBUF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_animate zbuf)

# A second renderer written from the contract alone, with a switch for each classic bug, that
# the candidate tests judge (tests/candidates/scalar_renderer.cpp): it includes nothing of zbuf.
add_executable(scalar-renderer candidates/scalar_renderer.cpp)
target_link_libraries(scalar-renderer PRIVATE glm::glm PkgConfig::OpenImageIO nlohmann_json::nlohmann_json)
zbuf_set_target_options(scalar-renderer)

zbuf_add_suite(test_suites cli/test_suites.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_suites scalar-renderer)
target_compile_definitions(test_suites PRIVATE ZBUF_EXE="$<TARGET_FILE:zbuf>" ZBUF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               SCALAR_RENDERER="$<TARGET_FILE:scalar-renderer>")
add_dependencies(test_suites zbuf)
if(ZBUF_HAVE_REFERENCE)
  target_compile_definitions(test_suites PRIVATE ZBUF_HAVE_REFERENCE)
endif()

# Suites against the OpenGL reference: reported skipped, never passed, where OSMesa is absent.
zbuf_add_suite(test_compare harness/test_compare.cpp LIBS zbuf::compare zbuf::renderer)
zbuf_add_suite(test_judgement harness/test_judgement.cpp LIBS zbuf::conformance zbuf::renderer)

zbuf_add_suite(test_suite harness/test_suite.cpp LIBS zbuf::conformance zbuf::renderer zbuf::command_line)
target_compile_definitions(test_suite PRIVATE ZBUF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

zbuf_add_suite(test_golden golden/test_golden.cpp LIBS zbuf::conformance zbuf::renderer zbuf::imageio)
target_compile_definitions(test_golden PRIVATE ZBUF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(ZBUF_HAVE_REFERENCE)
  target_link_libraries(test_golden PRIVATE zbuf::reference)
  target_compile_definitions(test_golden PRIVATE ZBUF_HAVE_REFERENCE)
endif()

if(ZBUF_HAVE_REFERENCE)
  zbuf_add_suite(test_reference reference/test_llvmpipe_agreement.cpp LIBS zbuf::renderer zbuf::reference)
  zbuf_add_suite(test_conformance harness/test_conformance.cpp LIBS zbuf::harness zbuf::reference)
  zbuf_add_suite(test_grading harness/test_grading.cpp LIBS zbuf::harness zbuf::reference nlohmann_json::nlohmann_json)
  zbuf_add_suite(test_history harness/test_history.cpp LIBS zbuf::harness zbuf::reference)
  # The reference side runs in `zbuf reference-worker` processes.
  target_compile_definitions(test_conformance PRIVATE ZBUF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                      ZBUF_EXE="$<TARGET_FILE:zbuf>")
  add_dependencies(test_conformance zbuf)
else()
  add_test(NAME "test_reference: skipped (OSMesa not found)"
           COMMAND ${CMAKE_COMMAND} -E echo "skipped: zbuf was configured without OSMesa")
  set_tests_properties("test_reference: skipped (OSMesa not found)" PROPERTIES
                       SKIP_REGULAR_EXPRESSION "skipped:")
endif()

add_subdirectory(fuzz)

# The viewer, driven as a user drives it (QtTest, QT_QPA_PLATFORM=offscreen): one CTest test
# per test function, read from the source so that a new function is never forgotten.
if(ZBUF_HAVE_VIEWER)
  add_executable(test_viewer viewer/test_viewer.cpp)
  set_target_properties(test_viewer PROPERTIES AUTOMOC ON)
  target_include_directories(test_viewer PRIVATE "${PROJECT_SOURCE_DIR}")
  target_link_libraries(test_viewer PRIVATE zbuf_viewer Qt6::Test zbuf::imageio)
  target_compile_definitions(test_viewer PRIVATE ZBUF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             ZBUF_EXE="$<TARGET_FILE:zbuf>" ZBUF_VIEW_EXE="$<TARGET_FILE:zbuf-view>")
  add_dependencies(test_viewer zbuf zbuf-view)
  zbuf_set_target_options(test_viewer)
  # One CTest test per test function, found in the source: a new function re-runs the configure.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/viewer/test_viewer.cpp")
  file(STRINGS viewer/test_viewer.cpp viewer_test_lines REGEX "^  void [A-Za-z0-9_]+\\(\\) {")
  foreach(line IN LISTS viewer_test_lines)
    string(REGEX REPLACE "^  void ([A-Za-z0-9_]+)\\(\\) {.*" "\\1" fn "${line}")
    if(fn STREQUAL "init")
      continue()
    endif()
    set(name "test_viewer: ${fn}")
    if(fn MATCHES "^theComparison" AND NOT ZBUF_HAVE_REFERENCE)
      add_test(NAME "${name}" COMMAND ${CMAKE_COMMAND} -E echo "skipped: zbuf was configured without OSMesa")
      set_tests_properties("${name}" PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
      continue()
    endif()
    add_test(NAME "${name}" COMMAND test_viewer ${fn})
    set_tests_properties("${name}" PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" LABELS viewer
                         FAIL_REGULAR_EXPRESSION "Totals: [0-9]+ passed, [1-9]")
  endforeach()
else()
  add_test(NAME "test_viewer: skipped (Qt 6 not found)"
           COMMAND ${CMAKE_COMMAND} -E echo "skipped: zbuf was configured without Qt 6")
  set_tests_properties("test_viewer: skipped (Qt 6 not found)" PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
endif()

zbuf_add_suite(test_session session/test_viewing_state.cpp session/test_render_options.cpp
               session/test_hierarchy_editor.cpp session/test_mesh_editing.cpp session/test_navigation.cpp
               session/test_edited_scene.cpp
               LIBS zbuf::session zbuf::command_line zbuf::renderer)
zbuf_add_suite(test_animation animation/test_keyframes.cpp animation/test_blur.cpp
               LIBS zbuf::session zbuf::renderer)
target_compile_definitions(test_animation PRIVATE ZBUF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
zbuf_add_suite(test_extreme_views render/test_extreme_views.cpp LIBS zbuf::session zbuf::renderer)
target_compile_definitions(test_session PRIVATE ZBUF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Installed like a user installs it (cmake --install into a temporary prefix), run from there.
add_test(NAME "install: an installed zbuf runs its conformance suite from its prefix"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh" "${PROJECT_BINARY_DIR}")
set_tests_properties("install: an installed zbuf runs its conformance suite from its prefix" PROPERTIES LABELS install TIMEOUT 900)

# The layers point one way by folder (tests/layers/check_layers.cmake lists the rules): no file
# outside cli/ includes a cli/ header, the reference never includes the software rasterizer, ...
add_test(NAME "layers: no file includes a header from a floor above its own"
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.cmake)

# Targets match folders (tests/layers/check_targets.cmake): every source of the libraries below,
# as the configure sees them, is checked against the folders its target is named for.
set(zbuf_checked_targets zbuf_core zbuf_render_job zbuf_pipeline zbuf_kernel_portable zbuf_renderer zbuf_imageio
    zbuf_assimp_import zbuf_assimp zbuf_session zbuf_command_line zbuf_animation zbuf_compare zbuf_conformance)
set(target_sources "")
foreach(target IN LISTS zbuf_checked_targets)
  get_target_property(sources ${target} SOURCES)
  get_target_property(folder ${target} SOURCE_DIR)
  foreach(source IN LISTS sources)
    if(source MATCHES "^\\$<")
      continue()  # the kernels' objects, checked as their own targets
    endif()
    cmake_path(ABSOLUTE_PATH source BASE_DIRECTORY "${folder}" NORMALIZE OUTPUT_VARIABLE path)
    cmake_path(IS_PREFIX PROJECT_BINARY_DIR "${path}" NORMALIZE generated)
    cmake_path(IS_PREFIX PROJECT_SOURCE_DIR "${path}" NORMALIZE inside)
    if(inside AND NOT generated)
      cmake_path(RELATIVE_PATH path BASE_DIRECTORY "${PROJECT_SOURCE_DIR}")
    endif()
    string(APPEND target_sources "${target}|${path}\n")
  endforeach()
endforeach()
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/target_sources.txt" "${target_sources}")
add_test(NAME "layers: each library compiles only sources from the folders it is named for"
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DTARGETS_FILE=${CMAKE_CURRENT_BINARY_DIR}/target_sources.txt
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_targets.cmake)

# The kernels' shared code (tests/layers/check_kernel_isolation.py): no function of the
# programs needs a CPU level above the lowest that may run it, as a copy kept by the linker
# from the AVX-512 kernel's build would. The check's own test first: a fixture whose inline
# function the linker keeps from a -march=x86-64-v3 object, called from baseline code.
find_program(ZBUF_PYTHON3 python3)
find_program(ZBUF_OBJDUMP objdump)
set(isolation_name "layers: code the pass kernels share needs no CPU level above the lowest that may run it")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND ZBUF_PYTHON3
   AND ZBUF_OBJDUMP)
  add_executable(kernel_isolation_fixture layers/kernel_isolation/kernel_v3.cpp layers/kernel_isolation/main.cpp)
  target_include_directories(kernel_isolation_fixture PRIVATE "${PROJECT_SOURCE_DIR}")
  set_source_files_properties(layers/kernel_isolation/kernel_v3.cpp PROPERTIES COMPILE_OPTIONS "-O2;-march=x86-64-v3")
  set_source_files_properties(layers/kernel_isolation/main.cpp PROPERTIES COMPILE_OPTIONS "-O2")
  add_test(NAME "layers: the kernel isolation check finds an inline function kept from an x86-64-v3 object and called from the baseline"
           COMMAND ${ZBUF_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/layers/check_kernel_isolation.py" --expect scaled
                   $<TARGET_FILE:kernel_isolation_fixture>)
  set(isolated $<TARGET_FILE:zbuf>)
  if(TARGET zbuf-view)
    list(APPEND isolated $<TARGET_FILE:zbuf-view>)
  endif()
  add_test(NAME "${isolation_name}"
           COMMAND ${ZBUF_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/layers/check_kernel_isolation.py" ${isolated})
  set_tests_properties("${isolation_name}" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
else()
  add_test(NAME "${isolation_name}: skipped (one kernel here, or no python3 or objdump)"
           COMMAND ${CMAKE_COMMAND} -E echo "skipped: the v3 and v4 kernels are built only on x86-64 with gcc or clang")
endif()

# The docs' commands as tests: every ```sh block of README.md and docs/*.md runs as written, in
# order, in a scratch checkout, its key output checked (tests/docs/run-doc-examples says how a
# block is marked). A sanitizer build skips the slow blocks; a build without the viewer or the
# reference skips the blocks that need them.
set(doc_flags)
if(ZBUF_SANITIZE)
  list(APPEND doc_flags --quick)
endif()
if(NOT ZBUF_HAVE_VIEWER)
  list(APPEND doc_flags --without zbuf-view)
endif()
if(NOT ZBUF_HAVE_REFERENCE)
  list(APPEND doc_flags --without conform --without reference)
endif()
file(GLOB doc_pages RELATIVE "${PROJECT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/README.md" "${PROJECT_SOURCE_DIR}/docs/*.md")
foreach(page IN LISTS doc_pages)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/${page}")
  file(STRINGS "${PROJECT_SOURCE_DIR}/${page}" sh_blocks REGEX "^```sh")
  if(NOT sh_blocks)
    continue()
  endif()
  set(name "docs: every shell example in ${page} runs as written")
  add_test(NAME "${name}" COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/docs/run-doc-examples" "${PROJECT_SOURCE_DIR}"
                                  "${PROJECT_BINARY_DIR}" "${page}" ${doc_flags})
  set_tests_properties("${name}" PROPERTIES TIMEOUT 1800 LABELS docs FAIL_REGULAR_EXPRESSION "FAILED: ")
endforeach()
if(ZBUF_SANITIZE)
  add_test(NAME "docs: the pictures in docs/images are what scripts/doc-images draws: skipped (the normal build checks them)"
           COMMAND ${CMAKE_COMMAND} -E echo "skipped: a sanitizer build draws the same bits, many times slower")
  set_tests_properties("docs: the pictures in docs/images are what scripts/doc-images draws: skipped (the normal build checks them)"
                       PROPERTIES SKIP_REGULAR_EXPRESSION "skipped:")
else()
  add_test(NAME "docs: the pictures in docs/images are what scripts/doc-images draws"
           COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/docs/check-doc-images" "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}")
  set_tests_properties("docs: the pictures in docs/images are what scripts/doc-images draws"
                       PROPERTIES TIMEOUT 900 LABELS docs)
endif()

# zbuf embedded in another project, and its optional parts switched off or misnamed.
add_test(NAME "cmake: embedded zbuf builds no tests, and an optional part off or misnamed says so"
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/configure-check
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_configure.cmake)
set_tests_properties("cmake: embedded zbuf builds no tests, and an optional part off or misnamed says so" PROPERTIES TIMEOUT 600)
