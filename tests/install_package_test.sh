#!/usr/bin/env bash
# The installed package as a user meets it: `cmake --install` of this build into a fresh prefix,
# then examples/quickstart and examples/custom_metric (projects of their own) found through
# find_package(featureatlas), built, and run: the first writes a mesh's atlas as glTF, the second
# with its own stretch metric named in YAML. Installs from the existing
# build, so nothing of featureatlas is compiled again; the example's one build dir is kept between
# runs (and ccache is used when present) so that a second run costs only the install and the run.
# Usage: install_package_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
source=$2
work="$build/install_package_test"
prefix="$work/prefix"
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" > "$work.install.log" 2>&1 || { cat "$work.install.log"; exit 1; }
for file in bin/featureatlas include/featureatlas/featureatlas.hpp include/featureatlas/stages.hpp \
            include/featureatlas/metrics/stretch_metric.hpp \
            lib/cmake/featureatlas/featureatlasConfig.cmake lib/cmake/featureatlas/featureatlasConfigVersion.cmake \
            lib/libfeatureatlas_api.a; do
  [ -e "$prefix/$file" ] || { echo "not installed: $file"; exit 1; }
done
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
for example in quickstart custom_metric; do
  cmake -S "$source/examples/$example" -B "$work/$example" -DCMAKE_PREFIX_PATH="$prefix" \
        -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" > "$work.configure.log" 2>&1 || { cat "$work.configure.log"; exit 1; }
  cmake --build "$work/$example" -j2 > "$work.build.log" 2>&1 || { cat "$work.build.log"; exit 1; }
done
"$work/quickstart/quickstart" "$source/data/tiny_torus.obj" "$work/torus.glb"
[ "$(head -c 4 "$work/torus.glb")" = glTF ]
"$work/custom_metric/custom_metric" "$source/data/bunny.obj" "$source/examples/custom_metric/mips.yaml" "$work/bunny_mips.obj"
grep -q "^vt " "$work/bunny_mips.obj"
# The installed CLI runs from the prefix, and knows the plug-ins.
"$prefix/bin/featureatlas" plugins | grep -q "grid"
# The Python module, when it was built, imports from the prefix's site directory.
for module in "$prefix"/lib/python3*/*-packages/featureatlas*.so; do
  [ -e "$module" ] && [ -x /usr/bin/python3 ] || continue
  PYTHONPATH="$(dirname "$module")" /usr/bin/python3 -c "import featureatlas as fa; assert 'grid' in fa.plugins()['packer']"
done
