# The layers point one way, by folder: every #include "..." of the source tree checked against
# the rules of the developers' guide. Run as a test:
#   cmake -DSOURCE_DIR=/path/to/zbuf -P tests/layers/check_layers.cmake
# Fails naming each file, line and include that breaks a rule.
#
# A rule: files under FROM may not include headers under any of the prefixes that follow.
# FROM!EXCEPT: the rule skips the files under EXCEPT.
set(rules
  # cli/ and viewer/ are the top floor: nothing else includes them (the viewer's tests excepted).
  "cli|viewer/"
  "viewer|cli/"
  "harness|cli/|viewer/"
  "reference|cli/|viewer/|harness/"
  "renderer|cli/|viewer/|harness/|reference/"
  "tests|cli/"
  "tests!tests/viewer|viewer/"
  # The reference renders with OpenGL alone: never with the software rasterizer.
  "reference|renderer/raster/|renderer/render/software_renderer|renderer/render/pass_kernel|renderer/render/worker_pool"
  # Scene loading needs only math (and the io helpers it loads modules and files with).
  "renderer/scene|renderer/view/|renderer/pipeline/|renderer/raster/|renderer/framebuffer/|renderer/render/|renderer/session/|renderer/animation/"
  # Math is the ground floor.
  "renderer/math|renderer/view/|renderer/scene/|renderer/pipeline/|renderer/raster/|renderer/framebuffer/|renderer/render/|renderer/session/|renderer/animation/|renderer/io/"
)

if(NOT SOURCE_DIR)
  message(FATAL_ERROR "check_layers.cmake: give -DSOURCE_DIR=<the source tree>")
endif()
set(broken 0)
set(checked 0)
foreach(rule IN LISTS rules)
  string(REPLACE "|" ";" parts "${rule}")
  list(POP_FRONT parts from)
  set(except "")
  if(from MATCHES "^([^!]*)!(.*)$")
    set(from "${CMAKE_MATCH_1}")
    set(except "${CMAKE_MATCH_2}/")
  endif()
  file(GLOB_RECURSE files RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/${from}/*.h" "${SOURCE_DIR}/${from}/*.cpp"
       "${SOURCE_DIR}/${from}/*.in")
  foreach(file IN LISTS files)
    if(except AND file MATCHES "^${except}")
      continue()
    endif()
    file(STRINGS "${SOURCE_DIR}/${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
    math(EXPR checked "${checked} + 1")
    foreach(line IN LISTS lines)
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]*)\".*" "\\1" header "${line}")
      foreach(forbidden IN LISTS parts)
        string(FIND "${header}" "${forbidden}" at)
        if(at EQUAL 0)
          message(SEND_ERROR "${file}: includes \"${header}\", but ${from}/ may not include ${forbidden}")
          math(EXPR broken "${broken} + 1")
        endif()
      endforeach()
    endforeach()
  endforeach()
endforeach()
if(broken GREATER 0)
  message(FATAL_ERROR "${broken} include(s) break the layers")
endif()
list(LENGTH rules count)
message(STATUS "the layers hold: ${count} rules, ${checked} files checked")
