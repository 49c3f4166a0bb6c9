include(GoogleTest)
# One executable per *_test.cpp file, so a suite can be built and run on its own.
file(GLOB test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE featureatlas::pipeline GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE FEATUREATLAS_CLI="$<TARGET_FILE:featureatlas>"
                             FEATUREATLAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} featureatlas)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
