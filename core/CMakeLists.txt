featureatlas_stage_library(core)
target_link_libraries(featureatlas_core PUBLIC Eigen3::Eigen TBB::tbb yaml-cpp nlohmann_json::nlohmann_json
                      PRIVATE OpenMeshCore TinyGLTF::TinyGLTF)
