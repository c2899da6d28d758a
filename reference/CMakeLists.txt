# The OSMesa oracle, alone. It renders from the render-job types of zbuf::render_job, with the
# vertex transform and frustum rule of zbuf::pipeline, and never reaches the software
# renderer. Optional: without libosmesa6-dev it is not built and its tests report themselves
# skipped.
#   zbuf::reference_osmesa  the backend, linked against OSMesa (the viewer links this one)
#   libzbuf-reference.so    the same as a module, opened at the first reference call
#   zbuf::reference         the functions of osmesa_reference.h that open that module
# A program links zbuf::reference or zbuf::reference_osmesa, never both (osmesa_reference.h).
if(NOT ZBUF_REFERENCE STREQUAL "OFF")
  pkg_check_modules(OSMesa IMPORTED_TARGET osmesa glu)
endif()
if(NOT OSMesa_FOUND)
  if(ZBUF_REFERENCE STREQUAL "ON")
    message(FATAL_ERROR "zbuf: ZBUF_REFERENCE is ON but OSMesa and GLU (libosmesa6-dev, libglu1-mesa-dev) were not found")
  elseif(ZBUF_REFERENCE STREQUAL "OFF")
    message(STATUS "zbuf: the OSMesa reference left out (ZBUF_REFERENCE=OFF); its tests are skipped")
  else()
    message(STATUS "zbuf: OSMesa not found: the reference is left out and its tests are skipped (ZBUF_REFERENCE=AUTO)")
  endif()
  set(ZBUF_HAVE_REFERENCE OFF PARENT_SCOPE)
  return()
endif()
add_library(zbuf_reference_osmesa STATIC osmesa_reference.cpp)
add_library(zbuf::reference_osmesa ALIAS zbuf_reference_osmesa)
set_target_properties(zbuf_reference_osmesa PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(zbuf_reference_osmesa PUBLIC zbuf::pipeline PRIVATE PkgConfig::OSMesa)
zbuf_set_target_options(zbuf_reference_osmesa)

if(ZBUF_LINK_MODULES)
  # A sanitizer build (top-level CMakeLists.txt): the backend linked in, no module.
  add_library(zbuf::reference ALIAS zbuf_reference_osmesa)
else()
  zbuf_add_module(zbuf_reference_module zbuf-reference reference_module.cpp)
  target_link_libraries(zbuf_reference_module PRIVATE zbuf_reference_osmesa)

  add_library(zbuf_reference STATIC reference_loader.cpp)
  add_library(zbuf::reference ALIAS zbuf_reference)
  target_link_libraries(zbuf_reference PUBLIC zbuf::render_job)
  add_dependencies(zbuf_reference zbuf_reference_module)
  zbuf_set_target_options(zbuf_reference)
endif()
set(ZBUF_HAVE_REFERENCE ON PARENT_SCOPE)
