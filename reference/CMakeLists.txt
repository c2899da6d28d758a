# zbuf::conformance: the generated conformance cases. Needs no OpenGL either.
add_library(zbuf_conformance STATIC conformance_cases.cpp)
add_library(zbuf::conformance ALIAS zbuf_conformance)
target_link_libraries(zbuf_conformance PUBLIC zbuf::core PRIVATE zbuf::assimp)
zbuf_set_target_options(zbuf_conformance)

# zbuf::compare: the per-pixel, triangle-aware comparison and the golden images. Needs no OpenGL.
add_library(zbuf_compare STATIC compare.cpp golden.cpp)
add_library(zbuf::compare ALIAS zbuf_compare)
target_link_libraries(zbuf_compare PUBLIC zbuf::core zbuf::conformance PRIVATE zbuf::imageio nlohmann_json::nlohmann_json)
zbuf_set_target_options(zbuf_compare)


# zbuf::reference: the OSMesa oracle. Optional: without libosmesa6-dev it is not built and
# its tests report themselves skipped.
if(ZBUF_BUILD_REFERENCE)
  pkg_check_modules(OSMesa IMPORTED_TARGET osmesa glu)
endif()
if(NOT OSMesa_FOUND)
  message(STATUS "zbuf: OSMesa not found or not wanted; the reference and its tests are skipped")
  set(ZBUF_HAVE_REFERENCE OFF PARENT_SCOPE)
  return()
endif()
add_library(zbuf_reference STATIC osmesa_reference.cpp)
add_library(zbuf::reference ALIAS zbuf_reference)
target_link_libraries(zbuf_reference PUBLIC zbuf::core PRIVATE PkgConfig::OSMesa)
zbuf_set_target_options(zbuf_reference)
set(ZBUF_HAVE_REFERENCE ON PARENT_SCOPE)

# zbuf::harness: the conformance run, the software renderer against the reference.
add_library(zbuf_harness STATIC conformance_run.cpp conformance_report.cpp)
add_library(zbuf::harness ALIAS zbuf_harness)
target_link_libraries(zbuf_harness PUBLIC zbuf::reference zbuf::compare zbuf::conformance
                      PRIVATE zbuf::renderer zbuf::imageio nlohmann_json::nlohmann_json)
zbuf_set_target_options(zbuf_harness)
