#!/bin/sh
# IceLattice in a current LAMMPS: builds LAMMPS 4 Feb 2025 from Debian trixie's source
# package once (tools/build-lammps2025.sh, ~11 min on 2 cores the first time), builds
# icelatticeplugin.so against its headers, loads it with `plugin load`, lists it with
# `plugin list`, and runs the uniaxial compression example with it; E and nu must agree
# with the values lmp_ice (Debian's LAMMPS 29 Sep 2021) gives for the same deck.
#   sh tests/lammps2025_plugin.sh        (not part of the default ctest suite)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
bld=$(sh "$root/tools/build-lammps2025.sh")
tree=$(sh "$root/cmake/fetch-lammps-source.sh" trixie newest "${ICELATTICE_CACHE_DIR:-$HOME/.cache/icelattice}")
out="$root/build/lammps2025-plugin"
cmake -S "$root" -B "$out" -DLAMMPS_SOURCE_DIR="$tree/src" -DICELATTICE_PLUGIN_ONLY=ON >/dev/null
cmake --build "$out" -j2 >/dev/null
work=$(mktemp -d)
cat > "$work/in.wrap" <<EOT
plugin load $out/icelatticeplugin.so
plugin list
include $root/examples/uniaxial/in.uniaxial
EOT
cd "$root/examples/uniaxial"
LD_LIBRARY_PATH="$bld" "$bld/lmp" -in "$work/in.wrap" -log none -var out "$work/u2025.dat" \
    -var material "$root/potentials/sea_ice.brittle" > "$work/out2025.txt" 2>&1 || {
  tail -20 "$work/out2025.txt"; echo "FAILED: LAMMPS 2025 run"; exit 1; }
"$root/build/lmp_ice" -in in.uniaxial -log none -var out "$work/u2021.dat" > "$work/out2021.txt" 2>&1
grep -E "^LAMMPS \(|plugin|ice/" "$work/out2025.txt" | head -20
/usr/bin/python3 - "$work/out2025.txt" "$work/out2021.txt" <<'EOP'
import re, sys
def vals(p):
    t = open(p).read()
    return {k: float(re.search(k + r" = ([-+0-9.eE]+)", t).group(1)) for k in ("E", "nu")}
a, b = vals(sys.argv[1]), vals(sys.argv[2])
ok = True
for k in ("E", "nu"):
    rel = abs(a[k] / b[k] - 1)
    print(f"{k}: LAMMPS 4 Feb 2025 + plugin {a[k]:.10g}, lmp_ice (29 Sep 2021) {b[k]:.10g}, relative difference {rel:.1e}")
    ok &= rel < 1e-6
t = open(sys.argv[1]).read()
for s in ("ice/brittle", "ice/viscoelastic", "ice/cracks", "ice/indenter", "ice/drive"):
    found = s in t
    print(("ok     " if found else "FAILED ") + f"plugin list shows {s}")
    ok &= found
sys.exit(0 if ok else 1)
EOP
