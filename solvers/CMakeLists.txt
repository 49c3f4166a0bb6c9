featureatlas_stage_library(solvers)
target_link_libraries(featureatlas_solvers PUBLIC featureatlas::core featureatlas::metrics PRIVATE Ceres::ceres)
