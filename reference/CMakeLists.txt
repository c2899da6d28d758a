# zbuf::reference: the OSMesa oracle, alone. It renders from the render-job types of
# zbuf::core and never reaches the software renderer. Optional: without libosmesa6-dev it is
# not built and its tests report themselves skipped.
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
