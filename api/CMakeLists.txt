# The library's façade (include/featureatlas/featureatlas.hpp): featureatlas::featureatlas, what a
# program that finds the installed package links.
add_library(featureatlas_api STATIC featureatlas.cpp stages.cpp arrays.cpp)
add_library(featureatlas::featureatlas ALIAS featureatlas_api)
set_target_properties(featureatlas_api PROPERTIES EXPORT_NAME featureatlas)
featureatlas_library_settings(featureatlas_api)
target_include_directories(featureatlas_api PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:include>)
target_link_libraries(featureatlas_api PUBLIC featureatlas::pipeline PRIVATE TBB::tbb)
