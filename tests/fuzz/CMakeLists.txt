# The fuzz targets (tests/fuzz/README.md). With ZBUF_BUILD_FUZZERS (clang only) they are
# libFuzzer programs for scripts/fuzz; otherwise each is linked with replay_main.cpp. Either
# way CTest replays the corpus and every input that once failed as ordinary tests.
if(ZBUF_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ZBUF_BUILD_FUZZERS needs clang (CXX=clang++); scripts/fuzz sets it up")
endif()

# Seeds that live elsewhere in the tree, read where they are (not copied into corpus/).
set(zbuf_fuzz_seeds_composer "${PROJECT_SOURCE_DIR}/tests/data/composer/good" "${PROJECT_SOURCE_DIR}/tests/data/composer/bad"
    "${PROJECT_SOURCE_DIR}/examples")
set(zbuf_fuzz_seeds_camera "${PROJECT_SOURCE_DIR}/examples")
set(zbuf_fuzz_seeds_patches "${PROJECT_SOURCE_DIR}/examples")

set(zbuf_fuzz_libs_composer zbuf::core)
set(zbuf_fuzz_libs_camera zbuf::session)
set(zbuf_fuzz_libs_render zbuf::session zbuf::renderer)
set(zbuf_fuzz_libs_assimp zbuf::assimp)
set(zbuf_fuzz_libs_patches zbuf::core)
foreach(target composer camera render assimp patches)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE ${zbuf_fuzz_libs_${target}})
  zbuf_set_target_options(fuzz_${target})
  set(corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}")
  set(crashes "${CMAKE_CURRENT_SOURCE_DIR}/crashes/${target}")
  if(ZBUF_BUILD_FUZZERS)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    add_test(NAME "fuzz replay: ${target}" COMMAND fuzz_${target} -runs=0 ${corpus} ${crashes} ${zbuf_fuzz_seeds_${target}})
  else()
    target_sources(fuzz_${target} PRIVATE replay_main.cpp)
    add_test(NAME "fuzz replay: ${target}" COMMAND fuzz_${target} ${corpus} ${crashes} ${zbuf_fuzz_seeds_${target}})
  endif()
  set_tests_properties("fuzz replay: ${target}" PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
