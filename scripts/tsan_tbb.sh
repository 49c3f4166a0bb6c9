#!/usr/bin/env bash
# Builds oneTBB with ThreadSanitizer from Debian's own source package, the version of the installed
# libtbb-dev, and installs it into a cache folder outside the repository; prints that folder's
# install prefix (for CMAKE_PREFIX_PATH) as its last line. scripts/sanitize.sh thread calls it.
#
#   bash scripts/tsan_tbb.sh          # ~/.cache/featureatlas/tsan-tbb/<version>/ (XDG_CACHE_HOME)
#   FEATUREATLAS_TSAN_TBB=DIR bash scripts/tsan_tbb.sh   # another cache folder
#
# Why: TSan sees a happens-before edge only where instrumented code (or an intercepted call such
# as pthread_mutex_lock) makes it. Debian's libtbb.so hands a task to a worker thread through its
# own atomics and futex waits, which TSan never sees, so every value a parallel loop's body reads
# after the starting thread wrote it is reported as a race. Built with -fsanitize=thread, oneTBB's
# atomics are instrumented and those reports go away; what remains is in the project's code.
#
# The source comes through apt (`apt-get source`) with a sources list, package lists and cache of
# the script's own under the cache folder: the machine's apt configuration is neither read for
# deb-src lines nor changed. A second call with the same version finds the stamp and only prints.
set -euo pipefail
version=$(dpkg-query -W -f='${Version}' libtbb-dev 2>/dev/null) ||
  { echo "tsan_tbb.sh: libtbb-dev is not installed (bash scripts/deps.sh)" >&2; exit 2; }
root=${FEATUREATLAS_TSAN_TBB:-${XDG_CACHE_HOME:-$HOME/.cache}/featureatlas/tsan-tbb}/$version
prefix=$root/install
if [ -f "$root/stamp" ]; then
  echo "$prefix"
  exit 0
fi
for tool in dpkg-source clang++; do
  command -v "$tool" >/dev/null || { echo "tsan_tbb.sh: $tool is missing (bash scripts/deps.sh)" >&2; exit 2; }
done
rm -rf "$root"
mkdir -p "$root/apt/lists/partial" "$root/apt/cache/archives/partial" "$root/download"
# The suites of the machine's own deb lines (bookworm, -updates, -security), as deb-src.
codename=$(. /etc/os-release && echo "$VERSION_CODENAME")
cat > "$root/apt/sources.list" <<EOF
deb-src http://deb.debian.org/debian $codename main
deb-src http://deb.debian.org/debian $codename-updates main
deb-src http://deb.debian.org/debian-security $codename-security main
EOF
apt_options=(-o Dir::Etc::SourceList="$root/apt/sources.list" -o Dir::Etc::SourceParts=/dev/null
             -o Dir::State::Lists="$root/apt/lists" -o Dir::Cache="$root/apt/cache"
             -o APT::Sandbox::User=root)
apt-get "${apt_options[@]}" -qq update
(cd "$root/download" && apt-get "${apt_options[@]}" -qq source --download-only "onetbb=$version")
# Applies Debian's patches. Its gpgv warning (no Debian keyring here) goes to the log: apt has
# already checked the files against the hashes of the signed Sources index.
dpkg-source -x "$root"/download/onetbb_*.dsc "$root/source" > "$root/dpkg-source.log" 2>&1

# Only libtbb: the project links TBB::tbb alone (tbbmalloc would replace nothing under TSan, whose
# own allocator serves malloc). No tests or examples; warnings are not errors with clang 14. IPO
# is off for TSan in oneTBB's own CMake files already.
cmake -S "$root/source" -B "$root/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_INSTALL_PREFIX="$prefix" \
  -DCMAKE_INSTALL_LIBDIR=lib -DTBB_SANITIZE=thread -DTBB_TEST=OFF -DTBB_EXAMPLES=OFF -DTBB_STRICT=OFF \
  -DTBBMALLOC_BUILD=OFF -DTBB4PY_BUILD=OFF -DTBB_DISABLE_HWLOC_AUTOMATIC_SEARCH=ON > /dev/null
nice cmake --build "$root/build" -j"$(nproc)" > "$root/build.log"
cmake --install "$root/build" > /dev/null
rm -rf "$root/build" "$root/apt"  # the source stays: TSan's reports point into it
echo "$version" > "$root/stamp"
echo "$prefix"
