# Run as a script at every build (cmake -P; renderer/CMakeLists.txt's zbuf_build_info_stamp):
# writes OUT, the commit the program is built from, so that a run's manifest and history name
# it (renderer/io/build_info.h). The file is rewritten only when the commit changes, so an
# unchanged tree relinks nothing.
#   -DSOURCE_DIR=... -DOUT=... -DVERSION=...
set(commit "unknown")
set(dirty "")
find_program(GIT git)
if(GIT AND EXISTS "${SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT}" -C "${SOURCE_DIR}" rev-parse HEAD
                  OUTPUT_VARIABLE head RESULT_VARIABLE failed OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT failed)
    set(commit "${head}")
    # Tracked files changed since the commit: the program is not that commit's.
    execute_process(COMMAND "${GIT}" -C "${SOURCE_DIR}" status --porcelain --untracked-files=no
                    OUTPUT_VARIABLE changes RESULT_VARIABLE failed ERROR_QUIET)
    if(NOT failed AND NOT changes STREQUAL "")
      set(dirty "-dirty")
    endif()
  endif()
endif()
set(text "// Written by cmake/ZbufBuildInfo.cmake at build time.\n#include \"renderer/io/build_info.h\"\n\nnamespace zbuf {\nconst char* buildVersion() { return \"${VERSION}\"; }\nconst char* buildCommit() { return \"${commit}${dirty}\"; }\n}  // namespace zbuf\n")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
