# zbuf::reference: the OSMesa oracle. Optional: without libosmesa6-dev it is not built and
# its tests report themselves skipped.
pkg_check_modules(OSMesa IMPORTED_TARGET osmesa)
if(NOT OSMesa_FOUND)
  message(STATUS "zbuf: OSMesa not found; the reference and its tests are skipped")
  set(ZBUF_HAVE_REFERENCE OFF PARENT_SCOPE)
  return()
endif()
add_library(zbuf_reference STATIC osmesa_reference.cpp)
add_library(zbuf::reference ALIAS zbuf_reference)
target_link_libraries(zbuf_reference PUBLIC zbuf::core PRIVATE PkgConfig::OSMesa)
zbuf_set_target_options(zbuf_reference)
set(ZBUF_HAVE_REFERENCE ON PARENT_SCOPE)
