#!/usr/bin/env bash
# Configures and builds featureatlas (Release) into build/, installing missing packages first.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
# ccache (when installed) shares its cache between clones in different folders.
export CCACHE_BASEDIR="$(pwd)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
