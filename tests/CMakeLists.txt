include(GoogleTest)

# Suites that take more than a few seconds in a Release build (the shared meshes, whole atlases of
# the bunny, the workflow tools): every other suite is labelled `quick`.
set(slow_suites agd_test decimated_proxy_test degenerate_charts_test feature_segmenter_meshes_test featureatlas_api_test
    genus_reduction_test grid_packer_test large_chart_levels_test projected_newton_test reeb_graph_test restore_faces_test
    scaffold_contact_test shared_meshes_test snakemake_workflow_test stop_cli_test unfolding_shared_test
    seam_straightening_test unfolding_test unwrap_cli_test)
# Suites with multi-threaded tests (label `threads`): results for one and two threads, calls on
# several threads at once. Those tests have Thread or Concurrent in their names, which is how
# scripts/sanitize.sh thread picks them out of these suites for ThreadSanitizer.
set(thread_suites agd_test arap_test chart_budget_test chart_slicing_test coarse_to_fine_test decimated_proxy_test featureatlas_api_test grid_packer_test
    image_error_test newton_system_test projected_newton_test seam_straightening_test serial_openmp_test
    unfolding_shared_test unfolding_test unwrap_cli_test)
# Quick suites that CI runs again under ASan + UBSan (label `sanitize`, scripts/sanitize.sh address):
# the readers and the repairs of bad input, the topology edits, geodesics, rasterization, and the
# commands end to end (their CLI runs are sanitized too); fuzz_corpus_test unwraps degenerate tiny
# meshes through every stage. Each suite costs its compile in the sanitized build, so the list is
# kept to what covers the code that handles untrusted input; all of `quick` runs with
# scripts/sanitize.sh address --all.
set(sanitize_suites cut_mesh_test experiment_test fast_marching_test fuzz_corpus_test hole_filling_test
    mesh_io_test mesh_readers_test obj_attributes_test pictures_test segment_cli_test topology_test
    triangle_raster_test)
add_custom_target(quick_tests)
add_custom_target(sanitize_tests)
add_custom_target(thread_tests)

# One executable per *_test.cpp file, so a suite can be built and run on its own.
file(GLOB test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE featureatlas::featureatlas GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE FEATUREATLAS_CLI="$<TARGET_FILE:featureatlas>"
                             FEATUREATLAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} featureatlas)
  if(name IN_LIST slow_suites)
    set(labels slow)
  else()
    set(labels quick)
    add_dependencies(quick_tests ${name})
  endif()
  if(name IN_LIST sanitize_suites)
    list(APPEND labels sanitize)
    add_dependencies(sanitize_tests ${name})
  endif()
  if(name IN_LIST thread_suites)
    list(APPEND labels threads)
    add_dependencies(thread_tests ${name})
  endif()
  # One label per test, the suite's tags joined by '_' ("quick_sanitize"): gtest_discover_tests
  # would split a list of labels into separate properties, and ctest -L takes a regular expression,
  # so -L sanitize finds quick_sanitize and -L quick finds it too.
  list(JOIN labels _ label)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS ${label})
endforeach()

# The installed package and examples/custom_metric built against it (tests/install_package_test.sh).
add_test(NAME install_package
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/install_package_test.sh" "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}")
set_tests_properties(install_package PROPERTIES TIMEOUT 600)

# The fuzz corpus replayed through the fuzz targets' bodies (bench/fuzz).
target_link_libraries(fuzz_corpus_test PRIVATE featureatlas_fuzz_targets)
