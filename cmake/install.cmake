# `cmake --install build --prefix P`: the CLI in P/bin, the static libraries in P/lib, the headers
# in P/include/featureatlas (the façade as <featureatlas/featureatlas.hpp>, the plug-in interfaces as
# in the tree, "metrics/stretch_metric.hpp"), and the package files in
# P/lib/cmake/featureatlas, so that `find_package(featureatlas CONFIG REQUIRED)` gives
# featureatlas::featureatlas (and featureatlas::core, ::metrics, ... behind it).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(FEATUREATLAS_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/featureatlas")

install(TARGETS featureatlas RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS featureatlas_core featureatlas_metrics featureatlas_solvers featureatlas_segmenters
                featureatlas_pipeline featureatlas_api
        EXPORT featureatlasTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY core metrics solvers segmenters DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/featureatlas
        FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY apps/pipeline DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/featureatlas/apps
        FILES_MATCHING PATTERN "*.hpp")
install(FILES include/featureatlas/featureatlas.hpp include/featureatlas/stages.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/featureatlas)
install(EXPORT featureatlasTargets NAMESPACE featureatlas:: DESTINATION ${FEATUREATLAS_CMAKE_DIR})

configure_package_config_file(cmake/featureatlasConfig.cmake.in
                              "${PROJECT_BINARY_DIR}/featureatlasConfig.cmake"
                              INSTALL_DESTINATION ${FEATUREATLAS_CMAKE_DIR})
# 0.x: a minor version may change the interfaces.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/featureatlasConfigVersion.cmake"
                                 COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/featureatlasConfig.cmake" "${PROJECT_BINARY_DIR}/featureatlasConfigVersion.cmake"
              cmake/ceres_blas.cmake
        DESTINATION ${FEATUREATLAS_CMAKE_DIR})
