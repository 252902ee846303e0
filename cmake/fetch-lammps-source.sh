#!/bin/sh
# Fetch the headers (and unit-test sources) of a Debian source package of LAMMPS,
# once, into a cache directory outside the build tree.
#   fetch-lammps-source.sh SUITE SPEC CACHE_DIR
# SUITE is a Debian suite (bookworm, trixie); SPEC what apt-get source gets
# (lammps=20220106.git7586adbb6a+ds1-2 for an exact version), or "newest" for
# the newest source version apt knows (trixie's, once its deb-src entry is in).
# Prints the extracted tree.
# Needs root (it adds a deb-src entry) or an already filled cache.
# The deb-src entry uses the Debian mirror this machine's apt already uses;
# ICELATTICE_DEBIAN_MIRROR=URI overrides it (and is needed where none is found).
set -eu

# The mirror: $ICELATTICE_DEBIAN_MIRROR, else the first http(s) URI of the deb822
# files /etc/apt/sources.list.d/*.sources (our own icelattice-src-* entries left
# out), else the first `deb http...` line of /etc/apt/sources.list; security
# archives only where nothing else is listed.
debian_mirror() {
  if [ -n "${ICELATTICE_DEBIAN_MIRROR:-}" ]; then echo "$ICELATTICE_DEBIAN_MIRROR"; return 0; fi
  uris=""
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    case "$f" in */icelattice-src-*) continue ;; esac
    uris="$uris $(sed -n 's/^URIs:[[:space:]]*//p' "$f")"
  done
  if [ -f /etc/apt/sources.list ]; then
    uris="$uris $(sed -n 's/^[[:space:]]*deb[[:space:]][[:space:]]*\(\[[^]]*\][[:space:]]*\)\{0,1\}\(https\{0,1\}:\/\/[^[:space:]]*\).*/\2/p' \
                    /etc/apt/sources.list)"
  fi
  fallback=""
  for u in $uris; do
    case "$u" in
      http://*|https://*) ;;
      *) continue ;;
    esac
    case "$u" in
      *security*) [ -n "$fallback" ] || fallback=$u ;;
      *) echo "$u"; return 0 ;;
    esac
  done
  [ -n "$fallback" ] || return 1
  echo "$fallback"
}

suite=$1; spec=$2; cache=$3
label=$(echo "$spec" | tr '=/:' '___')
dest="$cache/$label"
if [ -f "$dest/.complete" ]; then echo "$dest"; exit 0; fi
mkdir -p "$cache"
list=/etc/apt/sources.list.d/icelattice-src-$suite.sources
stamp="$cache/.apt-updated-$suite"
if [ ! -f "$list" ] || [ ! -f "$stamp" ]; then
  mirror=$(debian_mirror) || {
    echo "fetch-lammps-source.sh: no Debian mirror found in /etc/apt/sources.list.d/*.sources" \
         "or /etc/apt/sources.list; pass one: ICELATTICE_DEBIAN_MIRROR=http://<mirror>/debian" >&2
    exit 1
  }
  cat > "$list" <<EOT
Types: deb-src
URIs: $mirror
Suites: $suite
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOT
  apt-get update -qq >&2
  touch "$stamp"
fi
if [ "$spec" = newest ]; then
  best=""
  for v in $(apt-cache showsrc lammps | sed -n 's/^Version: //p'); do
    if [ -z "$best" ] || dpkg --compare-versions "$v" gt "$best"; then best=$v; fi
  done
  [ -n "$best" ] || { echo "no LAMMPS source package known to apt" >&2; exit 1; }
  spec="lammps=$best"
  label=$(echo "$spec" | tr '=/:' '___')
  dest="$cache/$label"
  if [ -f "$dest/.complete" ]; then echo "$dest"; exit 0; fi
fi
work="$cache/download-$label"
mkdir -p "$work"
cd "$work"
if ! ls lammps_*.orig.tar.* >/dev/null 2>&1; then
  # only the upstream tarball is needed: fetch it from the URI apt gives and
  # check its SHA256 (fall back to apt-get source)
  line=$(apt-get source --print-uris --download-only "$spec" 2>/dev/null | grep "\.orig\.tar" | head -n 1)
  uri=$(echo "$line" | awk '{print $1}' | tr -d "'")
  file=$(echo "$line" | awk '{print $2}')
  sum=$(echo "$line" | awk '{print $4}' | sed 's/^SHA256://')
  if [ -n "$uri" ] && command -v curl >/dev/null 2>&1 && curl -fsSL -o "$file.part" "$uri" &&
     echo "$sum  $file.part" | sha256sum -c - >/dev/null 2>&1; then
    mv "$file.part" "$file"
  else
    rm -f "$file.part"
    apt-get source --download-only -qq "$spec" >&2
  fi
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
