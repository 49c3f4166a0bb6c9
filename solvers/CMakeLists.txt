featureatlas_stage_library(solvers)
find_package(CGAL REQUIRED)
target_link_libraries(featureatlas_solvers PUBLIC featureatlas::core featureatlas::metrics
                      PRIVATE Ceres::ceres CGAL::CGAL TBB::tbb SuiteSparse::CHOLMOD)
