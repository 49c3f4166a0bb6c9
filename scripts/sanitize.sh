#!/usr/bin/env bash
# Sanitized builds and runs (cmake/sanitize.cmake), each in a build folder of its own.
#
#   bash scripts/sanitize.sh address   # build-asan: clang, ASan + UBSan, every report fatal; the
#                                      # suites labelled sanitize (tests/CMakeLists.txt), then the
#                                      # bounded fuzz runs (label fuzz: each target over its corpus
#                                      # plus seeded mutations, bench/fuzz/README.md)
#   bash scripts/sanitize.sh address --all   # the same over every quick suite
#   bash scripts/sanitize.sh thread    # build-tsan: ThreadSanitizer over the multi-threaded tests
#                                      # (label threads, names with Thread, Concurrent or
#                                      # Determinis[tm]), against a oneTBB built with TSan
#
# ThreadSanitizer needs every library that synchronizes threads instrumented. Debian's oneTBB is
# not: a task's hand-over between threads happens inside libtbb.so, so against it TSan reports
# every value a parallel loop reads that the thread starting it wrote (158 reports in one run of
# Facade.ConcurrentCallsGiveTheAtlasOfOneAlone, all through oneTBB tasks). The thread run
# therefore builds oneTBB from Debian's source with -fsanitize=thread first (scripts/tsan_tbb.sh,
# once, into ~/.cache/featureatlas; ~1 min) and puts it first in CMAKE_PREFIX_PATH, so that the
# tests link and load it (the build tree's RUNPATH) instead of /usr/lib's. tsan.supp holds the
# suppressions, each with its reason.
#
# Only the targets those tests need are built. scripts/test.sh runs the address one after the
# normal suite.
set -euo pipefail
cd "$(dirname "$0")/.."
kind=${1:?usage: sanitize.sh address [--all] | thread}
suites=sanitize
[ "${2:-}" = --all ] && suites=quick
bash scripts/deps.sh
export CCACHE_BASEDIR="$(pwd)"
jobs=$(nproc)
# Reports stop the process (halt_on_error) with a non-zero exit, so that ctest sees a failure.
# LeakSanitizer is on with ASan; symbolized stack traces come from llvm-symbolizer.
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
symbolizer=$(command -v llvm-symbolizer || command -v llvm-symbolizer-14 || true)
[ -n "$symbolizer" ] && export ASAN_SYMBOLIZER_PATH="$symbolizer" TSAN_SYMBOLIZER_PATH="$symbolizer"

common=(-DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ -DFEATUREATLAS_BUILD_BENCH=OFF
        -DFEATUREATLAS_BUILD_PYTHON=OFF)
case "$kind" in
  address)
    cmake -S . -B build-asan "${common[@]}" -DFEATUREATLAS_SANITIZE=address -DFEATUREATLAS_FUZZ=ON > /dev/null
    cmake --build build-asan -j"$jobs" --target "${suites}_tests" fuzzers
    cd build-asan
    ctest --output-on-failure -j"$jobs" -L "$suites"
    ctest --output-on-failure -j"$jobs" -L fuzz
    ;;
  thread)
    tbb_prefix=$(bash scripts/tsan_tbb.sh | tail -n 1)
    export TSAN_OPTIONS="$TSAN_OPTIONS:suppressions=$(pwd)/scripts/tsan.supp"
    cmake -S . -B build-tsan "${common[@]}" -DFEATUREATLAS_SANITIZE=thread \
          -DCMAKE_PREFIX_PATH="$tbb_prefix" -DTBB_DIR="$tbb_prefix/lib/cmake/TBB" > /dev/null
    cmake --build build-tsan -j"$jobs" --target thread_tests
    cd build-tsan
    ctest --output-on-failure -j"$jobs" -L threads -R 'Thread|Concurrent|Determinis'
    ;;
  *)
    echo "usage: sanitize.sh address [--all] | thread" >&2
    exit 2
    ;;
esac
