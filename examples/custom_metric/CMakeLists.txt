# A program of its own that uses the installed featureatlas package and adds a stretch metric to
# it. Build it against an install prefix P:
#   cmake -S examples/custom_metric -B build-example -DCMAKE_PREFIX_PATH=P
#   cmake --build build-example
#   build-example/custom_metric data/bunny.obj examples/custom_metric/mips.yaml out/bunny_mips.obj
cmake_minimum_required(VERSION 3.20)
project(featureatlas_custom_metric LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(featureatlas 0.1 CONFIG REQUIRED)

add_executable(custom_metric main.cpp mips_metric.cpp)
target_link_libraries(custom_metric PRIVATE featureatlas::featureatlas)
