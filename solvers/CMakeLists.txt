featureatlas_stage_library(solvers)
find_package(CGAL REQUIRED)
# Only the runtime (omp_set_max_active_levels around CHOLMOD's factorization), not -fopenmp.
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(featureatlas_solvers PUBLIC featureatlas::core featureatlas::metrics ${OpenMP_CXX_LIBRARIES}
                      PRIVATE Ceres::ceres CGAL::CGAL TBB::tbb SuiteSparse::CHOLMOD)
