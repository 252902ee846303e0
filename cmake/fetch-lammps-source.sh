#!/bin/sh
# Fetch the headers (and unit-test sources) of a Debian source package of LAMMPS,
# once, into a cache directory outside the build tree.
#   fetch-lammps-source.sh SUITE SPEC CACHE_DIR
# SUITE is a Debian suite (bookworm, trixie); SPEC what apt-get source gets
# (lammps=20220106.git7586adbb6a+ds1-2 for an exact version, lammps/trixie for
# that suite's current one). Prints the extracted tree.
# Needs root (it adds a deb-src entry) or an already filled cache.
set -eu
suite=$1; spec=$2; cache=$3
label=$(echo "$spec" | tr '=/:' '___')
dest="$cache/$label"
if [ -f "$dest/.complete" ]; then echo "$dest"; exit 0; fi
mkdir -p "$cache"
list=/etc/apt/sources.list.d/icelattice-src-$suite.sources
if [ ! -f "$list" ]; then
  cat > "$list" <<EOT
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: $suite
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOT
  apt-get update -qq >&2 || apt-get update >&2
fi
work="$cache/download-$label"
mkdir -p "$work"
cd "$work"
if ! ls lammps_*.orig.tar.* >/dev/null 2>&1; then
  apt-get source --download-only -qq "$spec" >&2
fi
tarball=$(ls lammps_*.orig.tar.* | head -n 1)
rm -rf "$dest.tmp"; mkdir -p "$dest.tmp"
# GNU tar's * also matches "/": these take every header under src/ (fmt/ and the
# packages included) and LAMMPS's own unit-test sources.
tar -xf "$tarball" -C "$dest.tmp" --strip-components=1 --wildcards \
    '*/src/*.h' '*/unittest/*' >&2
touch "$dest.tmp/.complete"
rm -rf "$dest"; mv "$dest.tmp" "$dest"
echo "$dest"
