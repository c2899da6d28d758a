# The scene and view options of every command that renders, shared with zbuf-view.
add_library(zbuf_view_options STATIC view_options.cpp data_dir.cpp)
add_library(zbuf::view_options ALIAS zbuf_view_options)
target_include_directories(zbuf_view_options PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(zbuf_view_options PUBLIC zbuf::session CLI11::CLI11)
zbuf_set_target_options(zbuf_view_options)
# The source tree, for a binary run from its build folder (data_dir.h).
target_compile_definitions(zbuf_view_options PRIVATE ZBUF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(zbuf
  main.cpp
  json_result.cpp
  render_command.cpp
  animate_command.cpp
  scene_commands.cpp
  conformance_commands.cpp
  suite_commands.cpp
  bench_command.cpp
)
target_include_directories(zbuf PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(zbuf PRIVATE zbuf::view_options zbuf::renderer zbuf::imageio zbuf::assimp CLI11::CLI11 nlohmann_json::nlohmann_json)
zbuf_set_target_options(zbuf)
target_compile_definitions(zbuf PRIVATE ZBUF_VERSION="${PROJECT_VERSION}")
if(ZBUF_LINK_MODULES)
  target_compile_definitions(zbuf PRIVATE ZBUF_LINK_MODULES)
endif()
target_link_libraries(zbuf PRIVATE zbuf::compare zbuf::conformance)
if(ZBUF_HAVE_REFERENCE)
  target_link_libraries(zbuf PRIVATE zbuf::harness zbuf::reference)
  target_compile_definitions(zbuf PRIVATE ZBUF_HAVE_REFERENCE)
endif()
