#!/bin/sh
# Compile check: the IceLattice sources build (plugin only, no link against a
# liblammps) with the headers of LAMMPS 4 Feb 2025, from Debian trixie's source
# package (source only; fetched once into the cache, ~10 s after the first time).
#   tests/compile_lammps2025.sh [build-dir]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/build/lammps2025-check}
cache=${ICELATTICE_CACHE_DIR:-$HOME/.cache/icelattice}
tree=$(sh "$root/cmake/fetch-lammps-source.sh" trixie newest "$cache")
grep -q 'LAMMPS_VERSION "4 Feb 2025"' "$tree/src/version.h" || {
  echo "compile check: expected LAMMPS 4 Feb 2025 in $tree, found: $(grep LAMMPS_VERSION "$tree/src/version.h")"; exit 1; }
cmake -S "$root" -B "$out" -DLAMMPS_SOURCE_DIR="$tree/src" -DICELATTICE_PLUGIN_ONLY=ON \
      -DCMAKE_CXX_FLAGS="-Werror=return-type" >/dev/null
cmake --build "$out" -j2
echo "compile check against $(grep 'define LAMMPS_VERSION' "$tree/src/version.h"): ok ($out/icelatticeplugin.so)"
