cmake_minimum_required(VERSION 3.20)
project(featureatlas VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(FEATUREATLAS_BUILD_TESTS "Build the GoogleTest suites" ON)
option(FEATUREATLAS_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(FEATUREATLAS_BUILD_PYTHON "Build the Python module when pybind11 is found" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(cmake/ceres_blas.cmake)
featureatlas_blas_before_ceres()
find_package(Ceres REQUIRED)
featureatlas_blas_after_ceres()
find_package(CLI11 REQUIRED)
find_package(TinyGLTF REQUIRED)

add_compile_options(-Wall -Wextra)
include(cmake/sanitize.cmake)

# Where the meshes live: data/ is shipped with the repository, ../shared/meshes only exists on
# developer machines and in CI. Tests over the shared set skip themselves when it is absent.
set(FEATUREATLAS_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
get_filename_component(FEATUREATLAS_SHARED_MESHES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/meshes"
                       ABSOLUTE)

# The libraries' settings shared by every folder. Position-independent code, so that the Python
# module (a shared object) can link the same static libraries. Installed, the headers live under
# <prefix>/include/featureatlas and are included as in the tree ("core/mesh.hpp").
function(featureatlas_library_settings target)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                             $<INSTALL_INTERFACE:include/featureatlas>)
  target_compile_definitions(${target} PUBLIC
    FEATUREATLAS_VERSION="${PROJECT_VERSION}"
    $<BUILD_INTERFACE:FEATUREATLAS_DATA_DIR="${FEATUREATLAS_DATA_DIR}">
    $<BUILD_INTERFACE:FEATUREATLAS_SHARED_MESHES_DIR="${FEATUREATLAS_SHARED_MESHES_DIR}">)
endfunction()

# One static library per stage folder; every .cpp in the folder and its subfolders belongs to it.
function(featureatlas_stage_library folder)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  add_library(featureatlas_${folder} STATIC ${sources})
  add_library(featureatlas::${folder} ALIAS featureatlas_${folder})
  set_target_properties(featureatlas_${folder} PROPERTIES EXPORT_NAME ${folder})
  featureatlas_library_settings(featureatlas_${folder})
endfunction()

add_subdirectory(core)
add_subdirectory(metrics)
add_subdirectory(solvers)
add_subdirectory(segmenters)
add_subdirectory(apps)
add_subdirectory(api)
include(cmake/install.cmake)

if(FEATUREATLAS_BUILD_TESTS OR FEATUREATLAS_FUZZ)
  enable_testing()
  # The fuzz targets' bodies (the corpus replay test needs them), and with FEATUREATLAS_FUZZ the
  # libFuzzer executables and their ctests.
  add_subdirectory(bench/fuzz)
endif()
if(FEATUREATLAS_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(FEATUREATLAS_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(FEATUREATLAS_BUILD_PYTHON)
  add_subdirectory(python)
endif()

