# Sanitized builds (scripts/sanitize.sh drives them; CI runs the address one after the normal suite).
#
#   -DFEATUREATLAS_SANITIZE=address   AddressSanitizer + UndefinedBehaviorSanitizer (and LeakSanitizer
#                                     with them), every report fatal
#   -DFEATUREATLAS_SANITIZE=thread    ThreadSanitizer
#   -DFEATUREATLAS_FUZZ=ON            (clang, with address) the libFuzzer targets of bench/fuzz; the
#                                     libraries get libFuzzer's coverage instrumentation too, so that
#                                     one build serves both the sanitized tests and the fuzzers
#
# Every target of the project is compiled and linked with the flags; the system libraries (oneTBB,
# Ceres, OpenMesh, yaml-cpp, CHOLMOD) are not instrumented, which ASan and UBSan do not need. -O1
# keeps the build and the runs short; line tables (not full debug information) are enough for the
# reports' stack traces and cost little to compile and link.
set(FEATUREATLAS_SANITIZE "" CACHE STRING "Sanitizers to build with: address (ASan+UBSan), thread (TSan), or empty")
set_property(CACHE FEATUREATLAS_SANITIZE PROPERTY STRINGS "" address thread)
option(FEATUREATLAS_FUZZ "Build the libFuzzer targets of bench/fuzz (clang, FEATUREATLAS_SANITIZE=address)" OFF)

if(FEATUREATLAS_FUZZ AND NOT FEATUREATLAS_SANITIZE STREQUAL "address")
  message(FATAL_ERROR "FEATUREATLAS_FUZZ needs FEATUREATLAS_SANITIZE=address (the fuzzers' reports come from ASan and UBSan)")
endif()
if(FEATUREATLAS_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "FEATUREATLAS_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

if(FEATUREATLAS_SANITIZE STREQUAL "address")
  set(featureatlas_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all)
elseif(FEATUREATLAS_SANITIZE STREQUAL "thread")
  set(featureatlas_sanitize_flags -fsanitize=thread)
elseif(NOT FEATUREATLAS_SANITIZE STREQUAL "")
  message(FATAL_ERROR "FEATUREATLAS_SANITIZE must be address, thread or empty, not '${FEATUREATLAS_SANITIZE}'")
endif()

if(featureatlas_sanitize_flags)
  set(featureatlas_debug_lines -g)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(featureatlas_debug_lines -gline-tables-only)
  endif()
  add_compile_options(${featureatlas_sanitize_flags} -fno-omit-frame-pointer ${featureatlas_debug_lines} -O1)
  add_link_options(${featureatlas_sanitize_flags})
endif()
if(FEATUREATLAS_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
