#!/bin/sh
# Build LAMMPS 4 Feb 2025 from Debian trixie's source package (source only, never trixie
# binaries), once per machine, cached outside the checkout, with the packages IceLattice
# is compared with and loaded into: MOLECULE PLUGIN BPM GRANULAR EXTRA-FIX MC, as a
# shared library, with Open MPI. About 11 minutes on 2 cores the first time.
#   sh tools/build-lammps2025.sh          # prints the build directory (lmp, liblammps.so)
# Then: build/lammps2025-check/icelatticeplugin.so (tests/compile_lammps2025.sh) loads
# into it with `plugin load`. Run its lmp from the build directory or with
# LD_LIBRARY_PATH set: an installed lmp would load Debian's liblammps.so.0 instead.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
cache=${ICELATTICE_CACHE_DIR:-$HOME/.cache/icelattice}
src="$cache/lammps-2025-src"
bld="$cache/lammps-2025-build"
if [ -x "$bld/lmp" ] && [ -f "$bld/.complete" ]; then echo "$bld"; exit 0; fi
sh "$root/cmake/fetch-lammps-source.sh" trixie newest "$cache" >/dev/null
tarball=$(ls "$cache"/download-lammps_2025*/lammps_*.orig.tar.* | head -n 1)
if [ ! -f "$src/.complete" ]; then
  rm -rf "$src"; mkdir -p "$src"
  tar -xf "$tarball" -C "$src" --strip-components=1
  touch "$src/.complete"
fi
cmake -S "$src/cmake" -B "$bld" -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=on -DBUILD_MPI=on \
      -DBUILD_OMP=off -DLAMMPS_EXCEPTIONS=on -DPKG_MOLECULE=on -DPKG_PLUGIN=on -DPKG_BPM=on \
      -DPKG_GRANULAR=on -DPKG_EXTRA-FIX=on -DPKG_MC=on -DWITH_JPEG=off -DWITH_PNG=off \
      -DWITH_FFMPEG=off -DWITH_GZIP=off >&2
cmake --build "$bld" -j2 >&2
touch "$bld/.complete"
echo "$bld"
