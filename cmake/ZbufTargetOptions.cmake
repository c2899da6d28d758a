# zbuf_set_target_options(target): the language standard, warnings and floating-point
# rules that every zbuf target shares.
#
# -ffp-contract=off: the contract (section 4) fixes the float32 operations of the
# transform, the viewport and the depth plane so that they round as llvmpipe rounds.
# A compiler that fuses a*b+c on its own would change those bits; where llvmpipe fuses,
# the code says so with std::fma.
# ZBUF_SANITIZE (for example address,undefined; scripts/test --sanitize) builds zbuf's own
# targets with those sanitizers; undefined behaviour stops the program instead of being
# reported and passed over.
set(ZBUF_SANITIZE "" CACHE STRING "Sanitizers for zbuf's own targets (address,undefined), empty for none")

# ZBUF_BUILD_FUZZERS (clang; scripts/fuzz) instruments every zbuf target for libFuzzer's
# coverage, so that the fuzzers see the readers' and the pipeline's branches, not only their own.
option(ZBUF_BUILD_FUZZERS "Build the fuzz targets with libFuzzer (clang only; see tests/fuzz)" OFF)

function(zbuf_set_target_options target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -ffp-contract=off)
    if(ZBUF_WARNINGS_AS_ERRORS)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
    if(ZBUF_SANITIZE)
      target_compile_options(${target} PRIVATE -fsanitize=${ZBUF_SANITIZE} -fno-sanitize-recover=all
                                               -fno-omit-frame-pointer)
      target_link_options(${target} PUBLIC -fsanitize=${ZBUF_SANITIZE})
    endif()
    if(ZBUF_BUILD_FUZZERS)
      target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
    endif()
  endif()
endfunction()

# zbuf_add_module(target file-name sources...): a module of zbuf's that the programs open
# with dlopen when first needed (renderer/io/module_loader.h), built as lib<file-name>.so
# into ZBUF_MODULE_BUILD_DIR and installed into ZBUF_MODULE_INSTALL_SUBDIR, where the loader
# looks. The static libraries linked into it keep their symbols to themselves.
function(zbuf_add_module target file_name)
  add_library(${target} MODULE ${ARGN})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${file_name}
                        LIBRARY_OUTPUT_DIRECTORY "${ZBUF_MODULE_BUILD_DIR}")
  target_include_directories(${target} PRIVATE "${PROJECT_SOURCE_DIR}")
  target_link_options(${target} PRIVATE -Wl,--exclude-libs,ALL)
  zbuf_set_target_options(${target})
  install(TARGETS ${target} LIBRARY DESTINATION "${ZBUF_MODULE_INSTALL_SUBDIR}")
endfunction()
