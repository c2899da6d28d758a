# Targets match folders: each library of the build compiles only sources from the folders it is
# named for, so that a reader who finds a file knows which target it is in and what links it.
# Run as a test:
#   cmake -DSOURCE_DIR=/path/to/zbuf -DTARGETS_FILE=build/tests/target_sources.txt -P tests/layers/check_targets.cmake
# TARGETS_FILE holds one "TARGET|SOURCE" line per source (tests/CMakeLists.txt writes it at
# configure time), SOURCE relative to the source tree, or absolute when generated.
#
# A rule: TARGET, then the path prefixes its sources may have. A target of the list below that
# has no rule, or a rule for a target the build does not have, fails too: the table stays whole.
cmake_policy(VERSION 3.25)  # IN_LIST
set(rules
  "zbuf_core|renderer/math/|renderer/view/|renderer/scene/|renderer/framebuffer/|renderer/io/"
  "zbuf_render_job|renderer/render/render_job."
  "zbuf_pipeline|renderer/pipeline/"
  "zbuf_kernel_portable|renderer/render/pass_kernel."
  "zbuf_renderer|renderer/render/"
  "zbuf_imageio|renderer/io/image_io|renderer/io/image_files_"  # image_files_: linked in by a sanitizer build
  "zbuf_assimp_import|renderer/scene/assimp_"
  "zbuf_assimp|renderer/scene/assimp_|renderer/scene/gltf_"
  "zbuf_session|renderer/session/"
  "zbuf_command_line|renderer/session/render_options_cli11."
  "zbuf_animation|renderer/animation/"
  "zbuf_compare|harness/compare."
  "zbuf_conformance|harness/"
)
if(NOT SOURCE_DIR OR NOT TARGETS_FILE)
  message(FATAL_ERROR "check_targets.cmake: give -DSOURCE_DIR and -DTARGETS_FILE")
endif()
file(STRINGS "${TARGETS_FILE}" lines)
set(broken 0)
set(seen "")
foreach(line IN LISTS lines)
  string(REPLACE "|" ";" parts "${line}")
  list(GET parts 0 target)
  list(GET parts 1 source)
  list(APPEND seen "${target}")
  if(IS_ABSOLUTE "${source}")
    continue()  # generated in the build folder (scene/teapot_data.cpp)
  endif()
  set(allowed "")
  foreach(rule IN LISTS rules)
    string(REPLACE "|" ";" prefixes "${rule}")
    list(POP_FRONT prefixes name)
    if(name STREQUAL target)
      set(allowed "${prefixes}")
    endif()
  endforeach()
  set(ok OFF)
  foreach(prefix IN LISTS allowed)
    string(FIND "${source}" "${prefix}" at)
    if(at EQUAL 0)
      set(ok ON)
    endif()
  endforeach()
  if(NOT ok)
    string(REPLACE ";" ", " shown "${allowed}")
    message(SEND_ERROR "${target} compiles ${source}, which is not in its folders (${shown})")
    math(EXPR broken "${broken} + 1")
  endif()
endforeach()
foreach(rule IN LISTS rules)
  string(REPLACE "|" ";" prefixes "${rule}")
  list(GET prefixes 0 name)
  if(NOT name IN_LIST seen)
    message(SEND_ERROR "the rules name ${name}, which the build does not have (or which compiles nothing)")
    math(EXPR broken "${broken} + 1")
  endif()
endforeach()
if(broken GREATER 0)
  message(FATAL_ERROR "${broken} source(s) or rule(s) break the targets' folders")
endif()
list(REMOVE_DUPLICATES seen)
list(LENGTH seen count)
message(STATUS "the targets match their folders: ${count} targets")
