include(GoogleTest)
# One executable per *_test.cpp file, so a suite can be built and run on its own.
file(GLOB test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE featureatlas::featureatlas GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE FEATUREATLAS_CLI="$<TARGET_FILE:featureatlas>"
                             FEATUREATLAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} featureatlas)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# The installed package and examples/custom_metric built against it (tests/install_package_test.sh).
add_test(NAME install_package
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/install_package_test.sh" "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}")
set_tests_properties(install_package PROPERTIES TIMEOUT 600)
