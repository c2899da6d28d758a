# zbuf_set_target_options(target): the language standard, warnings and floating-point
# rules that every zbuf target shares.
#
# -ffp-contract=off: the contract (section 4) fixes the float32 operations of the
# transform, the viewport and the depth plane so that they round as llvmpipe rounds.
# A compiler that fuses a*b+c on its own would change those bits; where llvmpipe fuses,
# the code says so with std::fma.
function(zbuf_set_target_options target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -ffp-contract=off)
    if(ZBUF_WARNINGS_AS_ERRORS)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
endfunction()
