#!/usr/bin/env bash
# Command 1 of the README: installs missing Debian packages, builds featureatlas (Release) and
# builds an atlas for the bundled default mesh: out/bunny_atlas.obj and out/bunny_atlas.json.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
mkdir -p out
build/apps/featureatlas unwrap data/bunny.obj -o out/bunny_atlas.obj --report out/bunny_atlas.json "$@"
echo "Atlas: out/bunny_atlas.obj  Report: out/bunny_atlas.json"
