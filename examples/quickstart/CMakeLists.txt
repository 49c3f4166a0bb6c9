# The README's C++ quick start: a program of its own that finds the installed featureatlas and
# unwraps a mesh file. Build it against an install prefix P:
#   cmake -S examples/quickstart -B build-quickstart -DCMAKE_PREFIX_PATH=P
#   cmake --build build-quickstart
#   build-quickstart/quickstart data/bunny.obj out/bunny_atlas.glb
cmake_minimum_required(VERSION 3.20)
project(featureatlas_quickstart LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(featureatlas 0.1 CONFIG REQUIRED)

add_executable(quickstart main.cpp)
target_link_libraries(quickstart PRIVATE featureatlas::featureatlas)
