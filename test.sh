#!/bin/sh
# Install what is needed, build, and run the whole test suite (ctest), first against
# Debian's LAMMPS (29 Sep 2021, lmp_ice), then against LAMMPS 4 Feb 2025 built once from
# Debian trixie's source package (the plugin loaded with `plugin load`). Exits non-zero
# on any failure. Idempotent; fast when everything is in place (the 2025 build is
# cached in ~/.cache/icelattice: about 8-11 minutes the first time on 2 cores).
# ICELATTICE_SKIP_2025=1 runs only the first part.
set -eu
cd "$(dirname "$0")"
sh tools/install-deps.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cmake -S . -B build
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2
[ "${ICELATTICE_SKIP_2025:-0}" = 1 ] && exit 0

echo "== the same suite against LAMMPS 4 Feb 2025 (plugin load) =="
cache=${ICELATTICE_CACHE_DIR:-$HOME/.cache/icelattice}
lmp2025=$(sh tools/build-lammps2025.sh)/lmp
tree=$(sh cmake/fetch-lammps-source.sh trixie newest "$cache")
cmake -S . -B build-2025 -DLAMMPS_SOURCE_DIR="$tree/src" -DICELATTICE_PLUGIN_ONLY=ON \
      -DICELATTICE_TEST_LMP="$lmp2025"
cmake --build build-2025 -j2
ctest --test-dir build-2025 --output-on-failure -j2
