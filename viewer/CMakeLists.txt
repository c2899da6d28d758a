# zbuf-view, the interactive renderer (Qt 6 Widgets). Optional: built whenever Qt 6 is found.
find_package(Qt6 6.2 COMPONENTS Widgets Concurrent Test QUIET)
if(NOT Qt6_FOUND)
  message(STATUS "zbuf: Qt 6 (qt6-base-dev) not found; zbuf-view and its tests are skipped")
  set(ZBUF_HAVE_VIEWER OFF PARENT_SCOPE)
  return()
endif()
set(ZBUF_HAVE_VIEWER ON PARENT_SCOPE)

# The window, its widgets and the render thread, as a library so that the QtTest suite
# drives the very same code.
add_library(zbuf_viewer STATIC
  main_window.cpp main_window.h
  render_worker.cpp render_worker.h
  slider_row.cpp slider_row.h
  canvas.cpp canvas.h
  slider_mapping.h
)
set_target_properties(zbuf_viewer PROPERTIES AUTOMOC ON)
target_include_directories(zbuf_viewer PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(zbuf_viewer PUBLIC Qt6::Widgets Qt6::Concurrent zbuf::session zbuf::renderer zbuf::imageio)
if(ZBUF_HAVE_REFERENCE)
  target_link_libraries(zbuf_viewer PUBLIC zbuf::harness)
  target_compile_definitions(zbuf_viewer PUBLIC ZBUF_HAVE_REFERENCE)
endif()
zbuf_set_target_options(zbuf_viewer)

add_executable(zbuf-view main.cpp)
target_link_libraries(zbuf-view PRIVATE zbuf_viewer zbuf::view_options)
target_compile_definitions(zbuf-view PRIVATE ZBUF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
zbuf_set_target_options(zbuf-view)
