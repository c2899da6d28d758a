# The zbuf command: one file per group of subcommands, each a thin layer over the library.
add_executable(zbuf
  main.cpp
  json_result.cpp
  render_command.cpp
  animate_command.cpp
  scene_commands.cpp
  conformance_commands.cpp
  suite_commands.cpp
  bench_between.cpp
  bench_command.cpp
  bench_edit.cpp
  command_options.cpp
)
target_include_directories(zbuf PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(zbuf PRIVATE zbuf::command_line zbuf::renderer zbuf::imageio zbuf::assimp zbuf::build_info CLI11::CLI11
                      nlohmann_json::nlohmann_json)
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
