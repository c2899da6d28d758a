cmake_minimum_required(VERSION 3.25)
project(zbuf VERSION 0.1.0 LANGUAGES CXX)

# Options and the language standard are set per target (see zbuf_set_target_options),
# never globally, so that an embedding project keeps its own: built inside another project
# (add_subdirectory, FetchContent), zbuf builds no tests and leaves the build type alone.
option(ZBUF_BUILD_TESTS "Build the Catch2 test suites" ${PROJECT_IS_TOP_LEVEL})
option(ZBUF_WARNINGS_AS_ERRORS "Treat warnings in zbuf's own code as errors" OFF)
# The optional parts: AUTO builds each when its packages are found and says what it left out;
# ON requires them (configuring fails without); OFF leaves them out. ZBUF_BUILD_REFERENCE and
# ZBUF_BUILD_VIEWER, their old names, still turn them off.
set(ZBUF_REFERENCE AUTO CACHE STRING "The OSMesa reference renderer (libosmesa6-dev): AUTO, ON or OFF")
set(ZBUF_VIEWER AUTO CACHE STRING "zbuf-view, the Qt 6 viewer (qt6-base-dev): AUTO, ON or OFF")
set_property(CACHE ZBUF_REFERENCE PROPERTY STRINGS AUTO ON OFF)
set_property(CACHE ZBUF_VIEWER PROPERTY STRINGS AUTO ON OFF)
if(DEFINED ZBUF_BUILD_REFERENCE AND NOT ZBUF_BUILD_REFERENCE)
  set(ZBUF_REFERENCE OFF)
endif()
if(DEFINED ZBUF_BUILD_VIEWER AND NOT ZBUF_BUILD_VIEWER)
  set(ZBUF_VIEWER OFF)
endif()
foreach(part ZBUF_REFERENCE ZBUF_VIEWER)
  if(NOT ${part} MATCHES "^(AUTO|ON|OFF)$")
    message(FATAL_ERROR "zbuf: ${part} is '${${part}}': expected AUTO, ON or OFF")
  endif()
endforeach()

if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
# zbuf's dlopened modules (renderer/io/module_loader.h): where the build puts them and where
# an installed program finds them, relative to PREFIX.
set(ZBUF_MODULE_BUILD_DIR "${CMAKE_BINARY_DIR}/modules")
set(ZBUF_MODULE_INSTALL_SUBDIR "${CMAKE_INSTALL_LIBDIR}/zbuf")
# A sanitizer build links the modules' code into the programs instead: GCC 12's leak checker
# crashes at exit scanning the dynamic thread-local storage of dlopened libraries (the
# threads of OpenImageIO and Mesa; "Tracer caught signal 11" with glibc 2.36).
if(ZBUF_SANITIZE)
  set(ZBUF_LINK_MODULES ON)
else()
  set(ZBUF_LINK_MODULES OFF)
endif()
include(ZbufTargetOptions)

find_package(glm REQUIRED)
# Debian 12's OpenImageIOConfig.cmake names /usr/include/opencv4 among its include
# directories, which exists only when libopencv-dev is installed; its pkg-config file is
# correct, so the target comes from there.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)  # libsqlite3-dev: the history of runs (harness/history.h)

add_subdirectory(renderer)
set(ZBUF_HAVE_REFERENCE OFF)
add_subdirectory(reference)
add_subdirectory(harness)
add_subdirectory(cli)
# zbuf-view (ZBUF_VIEWER; its imported targets found here, so that the viewer and its tests
# both see them).
set(ZBUF_HAVE_VIEWER OFF)
if(NOT ZBUF_VIEWER STREQUAL "OFF")
  find_package(Qt6 6.2 COMPONENTS Widgets Concurrent Test QUIET)
  if(Qt6_FOUND)
    set(ZBUF_HAVE_VIEWER ON)
    add_subdirectory(viewer)
  elseif(ZBUF_VIEWER STREQUAL "ON")
    message(FATAL_ERROR "zbuf: ZBUF_VIEWER is ON but Qt 6 (qt6-base-dev: Widgets, Concurrent, Test) was not found")
  else()
    message(STATUS "zbuf: Qt 6 (qt6-base-dev) not found: zbuf-view and its tests are left out (ZBUF_VIEWER=AUTO)")
  endif()
else()
  message(STATUS "zbuf: zbuf-view left out (ZBUF_VIEWER=OFF)")
endif()

if(ZBUF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Installed layout: PREFIX/bin/zbuf (and zbuf-view), PREFIX/lib/<arch>/zbuf/*.so and zbuf-import, PREFIX/share/zbuf/{examples,golden,suites}
# (where an installed zbuf finds them, renderer/io/data_dir.h), PREFIX/share/doc/zbuf. `cpack -G DEB`
# in the build folder (scripts/package) makes the Debian package.
install(TARGETS zbuf RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(ZBUF_HAVE_VIEWER)
  install(TARGETS zbuf-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(DIRECTORY examples golden suites DESTINATION ${CMAKE_INSTALL_DATADIR}/zbuf
        PATTERN "*.unapproved.*" EXCLUDE)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(CPACK_PACKAGE_NAME zbuf)
set(CPACK_PACKAGE_VENDOR "zbuf")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Software Z-buffer renderer checked pixel by pixel against OpenGL (OSMesa)")
set(CPACK_PACKAGE_CONTACT "zbuf developers <zbuf@localhost>")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# Dependencies from the binaries' shared libraries (dpkg-shlibdeps), so that apt installs
# Mesa, OpenImageIO, Assimp and Qt with the package.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The viewer's text needs a font; the conformance suite's scale family reads two Assimp test models.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fonts-dejavu-core, assimp-testmodels")
set(CPACK_GENERATOR DEB)
include(CPack)
