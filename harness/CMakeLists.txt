# The harness: the one place that drives both renderers. The cases and the comparison need
# no OpenGL; the run (zbuf::harness) needs the reference.

# zbuf::compare: the per-pixel, triangle-aware comparison of two renders (no suites, no files).
add_library(zbuf_compare STATIC compare.cpp)
add_library(zbuf::compare ALIAS zbuf_compare)
target_link_libraries(zbuf_compare PUBLIC zbuf::pipeline)
zbuf_set_target_options(zbuf_compare)

# zbuf::conformance: suites of cases as data (suite.cpp), read through the options
# `zbuf render` takes, the hand-built scenes they name ("pattern:NAME"), and the golden images
# of those cases (golden.cpp), and the verdict a case's comparison gets (judgement.h).
add_library(zbuf_conformance STATIC conformance_cases.cpp conformance_patterns.cpp suite.cpp golden.cpp judgement.cpp)
add_library(zbuf::conformance ALIAS zbuf_conformance)
target_link_libraries(zbuf_conformance PUBLIC zbuf::core zbuf::session zbuf::compare
                      PRIVATE zbuf::assimp zbuf::imageio nlohmann_json::nlohmann_json)
zbuf_set_target_options(zbuf_conformance)

# zbuf::harness: the conformance run, the software renderer (or candidates) against the
# reference; its outputs, and the grading of candidates (grading.cpp, roster.cpp); its manifest
# and the merge of shards (run_manifest.cpp, shard_merge.cpp); the comparison with a baseline
# run (baseline.cpp); the history of runs in SQLite (history.cpp).
if(ZBUF_HAVE_REFERENCE)
  add_library(zbuf_harness STATIC conformance_run.cpp conformance_report.cpp neighbourhood.cpp grading.cpp roster.cpp
              candidate_sandbox.cpp run_manifest.cpp shard_merge.cpp untrusted_files.cpp baseline.cpp history.cpp)
  add_library(zbuf::harness ALIAS zbuf_harness)
  # The reference's functions come from the program's choice of zbuf::reference or
  # zbuf::reference_osmesa (reference/osmesa_reference.h), linked after the harness.
  target_link_libraries(zbuf_harness PUBLIC zbuf::compare zbuf::conformance
                        PRIVATE zbuf::renderer zbuf::imageio zbuf::build_info nlohmann_json::nlohmann_json
                                SQLite::SQLite3)
  zbuf_set_target_options(zbuf_harness)
endif()
