#!/usr/bin/env bash
# Installs the Debian packages featureatlas builds with, if any is missing (Debian 12).
set -euo pipefail
packages=(build-essential cmake ccache libeigen3-dev libceres-dev libtbb-dev libbenchmark-dev libgtest-dev
          libopenmesh-dev libyaml-cpp-dev libstb-dev libcli11-dev nlohmann-json3-dev libcgal-dev
          libsuitesparse-dev libtinygltf-dev
          libopenblas0-pthread  # selected as libblas.so.3, CHOLMOD's BLAS (cmake/ceres_blas.cmake)
          clang libclang-rt-14-dev llvm  # the sanitized build and the fuzzers (scripts/sanitize.sh)
          pybind11-dev python3-dev python3-numpy python3-pytest)  # the Python module and its tests
# snakemake (bench/Snakefile) pulls in ~95 MB of Python packages: only CI, which tests the
# workflow, or whoever asks for it with FEATUREATLAS_WITH_SNAKEMAKE=1 gets it.
if [ "${CI:-}" = true ] || [ "${FEATUREATLAS_WITH_SNAKEMAKE:-0}" = 1 ]; then packages+=(snakemake); fi
missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing: ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}"
fi
