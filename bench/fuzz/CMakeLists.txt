# The fuzz targets' bodies (fuzz_targets.hpp): a library, so that tests/fuzz_corpus_test.cpp replays
# the committed corpus through them in every build, libFuzzer or not.
add_library(featureatlas_fuzz_targets STATIC fuzz_targets.cpp)
target_link_libraries(featureatlas_fuzz_targets PUBLIC featureatlas::pipeline PRIVATE TBB::tbb)
target_include_directories(featureatlas_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR})

if(NOT FEATUREATLAS_FUZZ)
  return()
endif()

# CI's bounded part (README.md): every target over its corpus, then seeded mutations, up to this
# many runs in all for a reader or loader (a few milliseconds each) and a tenth of it for the unwrap
# of tiny meshes (a tenth of a second or more each under ASan).
set(FEATUREATLAS_FUZZ_RUNS 2000 CACHE STRING "libFuzzer -runs for each fuzz_* ctest (fuzz_unwrap_tiny: a tenth)")
set(FEATUREATLAS_FUZZ_SEED 1 CACHE STRING "libFuzzer -seed for the fuzz_* ctests")
math(EXPR featureatlas_unwrap_fuzz_runs "${FEATUREATLAS_FUZZ_RUNS} / 10")

# fuzz_<target> executables (all of them: target fuzzers); fuzz_<target> ctests (label fuzz) over
# corpus/<corpus>.
add_custom_target(fuzzers)
function(featureatlas_fuzzer target source corpus max_len runs)
  add_executable(fuzz_${target} ${source})
  add_dependencies(fuzzers fuzz_${target})
  target_link_libraries(fuzz_${target} PRIVATE featureatlas_fuzz_targets)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  # libFuzzer writes the inputs it finds into the first folder it is given: a scratch one, so that
  # a CI run never touches the committed corpus (the second folder).
  set(scratch "${CMAKE_CURRENT_BINARY_DIR}/found/${target}")
  add_test(NAME fuzz_${target}
           COMMAND fuzz_${target} -runs=${runs} -seed=${FEATUREATLAS_FUZZ_SEED}
                   -max_len=${max_len} -timeout=20 -rss_limit_mb=2048 -print_final_stats=1
                   "${scratch}" "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus}")
  set_tests_properties(fuzz_${target} PROPERTIES LABELS fuzz TIMEOUT 600 FIXTURES_REQUIRED fuzz_scratch)
  set_property(DIRECTORY APPEND PROPERTY featureatlas_fuzz_scratch "${scratch}")
endfunction()

foreach(format obj off ply stl gltf glb)
  featureatlas_fuzzer(${format}_reader mesh_reader_fuzzer.cpp ${format} 32768 ${FEATUREATLAS_FUZZ_RUNS})
  target_compile_definitions(fuzz_${format}_reader PRIVATE FEATUREATLAS_FUZZ_FORMAT="${format}")
endforeach()
featureatlas_fuzzer(configuration configuration_fuzzer.cpp configuration 8192 ${FEATUREATLAS_FUZZ_RUNS})
featureatlas_fuzzer(experiment experiment_fuzzer.cpp experiment 4096 ${FEATUREATLAS_FUZZ_RUNS})
featureatlas_fuzzer(unwrap_tiny unwrap_tiny_fuzzer.cpp unwrap_tiny 4096 ${featureatlas_unwrap_fuzz_runs})

# Fresh scratch folders before the fuzz tests, so that each CI run starts from the corpus alone.
get_property(scratch_dirs DIRECTORY PROPERTY featureatlas_fuzz_scratch)
add_test(NAME fuzz_scratch_folders
         COMMAND ${CMAKE_COMMAND} -E rm -rf ${scratch_dirs})
add_test(NAME fuzz_scratch_folders_made COMMAND ${CMAKE_COMMAND} -E make_directory ${scratch_dirs})
set_tests_properties(fuzz_scratch_folders PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_scratch)
set_tests_properties(fuzz_scratch_folders_made PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_scratch
                     DEPENDS fuzz_scratch_folders)
