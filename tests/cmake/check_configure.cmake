# zbuf as a library others embed, and its optional parts: configures the source tree three
# times in scratch folders and checks what each configure says and leaves.
#   cmake -DSOURCE_DIR=... -DWORK_DIR=... -P tests/cmake/check_configure.cmake
# 1. Embedded (add_subdirectory from another project): no tests, the build type left alone.
# 2. ZBUF_REFERENCE=OFF and ZBUF_VIEWER=OFF: both left out, and the configure says so.
# 3. ZBUF_VIEWER=maybe: refused, naming the option and the values it takes.
if(NOT SOURCE_DIR OR NOT WORK_DIR)
  message(FATAL_ERROR "check_configure.cmake: give -DSOURCE_DIR and -DWORK_DIR")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/parent")
set(failures 0)
# expect(WHAT CONDITION...): the condition as if() takes it.
macro(expect what)
  cmake_language(EVAL CODE "
    if(${ARGN})
      message(STATUS \"ok: ${what}\")
    else()
      message(SEND_ERROR \"FAILED: ${what}\")
      math(EXPR failures \"\${failures} + 1\")
    endif()")
endmacro()

file(WRITE "${WORK_DIR}/parent/CMakeLists.txt" "cmake_minimum_required(VERSION 3.25)
project(parent LANGUAGES CXX)
add_subdirectory(\"${SOURCE_DIR}\" zbuf)
file(WRITE \"\${CMAKE_BINARY_DIR}/seen.txt\" \"tests=\${ZBUF_BUILD_TESTS} type=[\${CMAKE_BUILD_TYPE}]\")
")
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${WORK_DIR}/parent" -B "${WORK_DIR}/parent-build"
                        -DZBUF_REFERENCE=OFF -DZBUF_VIEWER=OFF
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect("an embedding project configures zbuf" rc EQUAL 0)
file(READ "${WORK_DIR}/parent-build/seen.txt" seen)
string(COMPARE EQUAL "${seen}" "tests=OFF type=[]" seen_right)
expect("embedded, zbuf builds no tests and sets no build type (${seen})" seen_right)
expect("embedded, no tests/ folder is configured" NOT EXISTS "${WORK_DIR}/parent-build/zbuf/tests")

execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/off"
                        -DZBUF_REFERENCE=OFF -DZBUF_VIEWER=OFF -DZBUF_BUILD_TESTS=OFF
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect("ZBUF_REFERENCE=OFF ZBUF_VIEWER=OFF configures" rc EQUAL 0)
string(FIND "${out}" "reference left out (ZBUF_REFERENCE=OFF)" said_reference)
string(FIND "${out}" "zbuf-view left out (ZBUF_VIEWER=OFF)" said_viewer)
expect("the configure says the reference is left out" NOT said_reference EQUAL -1)
expect("the configure says the viewer is left out" NOT said_viewer EQUAL -1)

execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/bad" -DZBUF_VIEWER=maybe
                        -DZBUF_BUILD_TESTS=OFF
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${err}" "ZBUF_VIEWER is 'maybe': expected AUTO, ON or OFF" said_bad)
expect("ZBUF_VIEWER=maybe is refused by name" NOT rc EQUAL 0 AND NOT said_bad EQUAL -1)

file(REMOVE_RECURSE "${WORK_DIR}")
if(failures GREATER 0)
  message(FATAL_ERROR "${failures} configure check(s) failed")
endif()
