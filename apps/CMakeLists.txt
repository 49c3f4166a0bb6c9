# The pipeline wires the stages together; it is a library so the CLI, the tests and the bench
# harness all run the very same code.
file(GLOB pipeline_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/pipeline/*.cpp")
add_library(featureatlas_pipeline STATIC ${pipeline_sources})
add_library(featureatlas::pipeline ALIAS featureatlas_pipeline)
set_target_properties(featureatlas_pipeline PROPERTIES EXPORT_NAME pipeline)
featureatlas_library_settings(featureatlas_pipeline)
target_link_libraries(featureatlas_pipeline PUBLIC featureatlas::core featureatlas::metrics
                      featureatlas::solvers featureatlas::segmenters PRIVATE TinyGLTF::TinyGLTF)
# configs/paper.yaml is compiled in as the default configuration (re-run when it changes).
set(default_config_file "${PROJECT_SOURCE_DIR}/configs/paper.yaml")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${default_config_file}")
file(READ "${default_config_file}" FEATUREATLAS_DEFAULT_CONFIG)
configure_file(pipeline/default_config.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/generated/apps/pipeline/default_config.hpp" @ONLY)
target_include_directories(featureatlas_pipeline PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)

file(GLOB cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
add_executable(featureatlas ${cli_sources})
target_link_libraries(featureatlas PRIVATE featureatlas::pipeline CLI11::CLI11)
