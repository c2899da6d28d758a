add_executable(zbuf
  main.cpp
  view_options.cpp
  json_result.cpp
  render_command.cpp
  scene_commands.cpp
)
target_include_directories(zbuf PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(zbuf PRIVATE zbuf::renderer zbuf::imageio zbuf::assimp CLI11::CLI11 nlohmann_json::nlohmann_json)
zbuf_set_target_options(zbuf)
