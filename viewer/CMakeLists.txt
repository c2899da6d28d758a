# zbuf-view, the interactive renderer (Qt 6 Widgets). Optional: the top level adds this
# folder only where Qt 6 is found.
# The window, its widgets and the render thread, as a library so that the QtTest suite
# drives the very same code.
add_library(zbuf_viewer STATIC
  main_window.cpp main_window.h
  render_worker.cpp render_worker.h
  slider_row.cpp slider_row.h
  steady_label.cpp steady_label.h
  canvas.cpp canvas.h
  hierarchy_tools.cpp hierarchy_tools.h
  edit_tools.cpp edit_tools.h
  main_window_editing.cpp
  main_window_canvas.cpp
  generator_dialog.cpp generator_dialog.h
  view_panel.cpp view_panel.h
  render_panel.cpp render_panel.h
  timeline_panel.cpp timeline_panel.h
  files_panel.cpp files_panel.h
  canvas_bar.cpp canvas_bar.h
  canvas_grid.cpp canvas_grid.h
  inspector_panel.cpp inspector_panel.h
  navigation_controller.cpp navigation_controller.h
  gizmo_drag.cpp gizmo_drag.h
  mesh_drag.cpp mesh_drag.h
  scene_loader.cpp scene_loader.h
  slider_mapping.h
)
set_target_properties(zbuf_viewer PROPERTIES AUTOMOC ON)
target_include_directories(zbuf_viewer PUBLIC "${PROJECT_SOURCE_DIR}")
# The reference first: Qt's GUI links the GL dispatch libraries (libOpenGL, libGLX), which
# export the same gl* entry points as libOSMesa. Whichever the link line names first wins
# symbol lookup, and glvnd's entry points know nothing of OSMesa's context (glGetString
# returns null). gcc's default --as-needed happened to drop them; clang keeps them.
# So the viewer links OSMesa itself (zbuf::reference_osmesa), not the module that zbuf opens
# with dlopen: a module's gl* calls would bind to libOpenGL, already loaded by Qt.
if(ZBUF_HAVE_REFERENCE)
  target_link_libraries(zbuf_viewer PUBLIC zbuf::harness zbuf::reference_osmesa)
  target_compile_definitions(zbuf_viewer PUBLIC ZBUF_HAVE_REFERENCE)
endif()
target_link_libraries(zbuf_viewer PUBLIC Qt6::Widgets Qt6::Concurrent zbuf::session zbuf::renderer zbuf::compare zbuf::conformance
                      zbuf::imageio zbuf::assimp)
zbuf_set_target_options(zbuf_viewer)

add_executable(zbuf-view main.cpp)
target_link_libraries(zbuf-view PRIVATE zbuf_viewer zbuf::command_line)

zbuf_set_target_options(zbuf-view)
