#!/usr/bin/env bash
# Builds (if needed) and runs the whole test suite, then the suites labelled sanitize again under
# AddressSanitizer and UndefinedBehaviorSanitizer and the bounded fuzz runs (scripts/sanitize.sh
# address, in build-asan). Tests over ../shared/meshes skip themselves when that folder is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
(cd build && ctest --output-on-failure -j"$(nproc)")
bash scripts/sanitize.sh address
