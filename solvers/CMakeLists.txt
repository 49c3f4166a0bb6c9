featureatlas_stage_library(solvers)
find_package(CGAL REQUIRED)
# Only the runtime (SerialOpenMpScope around CHOLMOD's factorization), not -fopenmp; dl for the
# runtime's own GOMP_parallel.
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(featureatlas_solvers PUBLIC featureatlas::core featureatlas::metrics ${OpenMP_CXX_LIBRARIES}
                      ${CMAKE_DL_LIBS}
                      PRIVATE Ceres::ceres CGAL::CGAL TBB::tbb SuiteSparse::CHOLMOD)
