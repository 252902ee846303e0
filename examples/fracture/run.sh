#!/bin/sh
# Toughness and strength of the fracture-energy material sets (potentials/*_gf.brittle):
# centre-cracked plates (W = H = 16 m, crack 2a = 4 m and 8 m) at l = 0.2 and 0.1 m
# (and 0.05 m with FINE=yes), and un-notched strips (8 m x 12 m) at l = 0.4, 0.2, 0.1 m.
# Runs NP at a time (default 2), writes results.txt (one line per run) and prints the
# table of examples/fracture/README.md.
#
#   sh run.sh                       # about 6 min on 2 cores
#   FINE=yes sh run.sh              # adds l = 0.05 m, a = 2 and 4 m (about 12 more minutes)
#   MATERIAL=../../potentials/freshwater_ice_gf.brittle sh run.sh
set -eu
cd "$(dirname "$0")"
LMP=${LMP:-../../build/lmp_ice}
NP=${NP:-2}
MATERIAL=${MATERIAL:-../../potentials/sea_ice_gf.brittle}
mkdir -p work
# name | variables
{
  [ "${FINE:-no}" = yes ] && echo "plate_l0.05_a2 -var l 0.05 -var a 2 -var W 16 -var H 16 -var emax 1.6e-4" && echo "plate_l0.05_a4 -var l 0.05 -var a 4 -var W 16 -var H 16 -var emax 1.1e-4"
  echo "plate_l0.1_a2 -var l 0.1 -var a 2 -var W 16 -var H 16 -var emax 2.0e-4"
  echo "plate_l0.1_a4 -var l 0.1 -var a 4 -var W 16 -var H 16 -var emax 1.5e-4"
  echo "plate_l0.2_a2 -var l 0.2 -var a 2 -var W 16 -var H 16 -var emax 2.5e-4"
  echo "plate_l0.2_a4 -var l 0.2 -var a 4 -var W 16 -var H 16 -var emax 2.0e-4"
  echo "strip_l0.4 -var l 0.4 -var a 0 -var W 8 -var H 12 -var emax 6e-4"
  echo "strip_l0.2 -var l 0.2 -var a 0 -var W 8 -var H 12 -var emax 6e-4"
  echo "strip_l0.1 -var l 0.1 -var a 0 -var W 8 -var H 12 -var emax 6e-4"
} | sed 's/[[:space:]]*$//' > work/cases.txt
: > work/results.txt
# shellcheck disable=SC2016
xargs -L 1 -P "$NP" sh -c 'name=$1; shift; start=$(date +%s); "$0" -in in.plate -var material '"$MATERIAL"' -var out work/$name.dat "$@" -log work/$name.log -screen none; end=$(date +%s); line=$(grep "^ICELATTICE plate: \(failure\|LEFM\)" work/$name.log | tr "\n" " "); echo "$name wall_s=$((end-start)) $line" >> work/results.txt' "$LMP" < work/cases.txt
sort work/results.txt > results.txt
/usr/bin/python3 - <<'PY'
import re
print("| run | l (m) | a (m) | failure stress (kPa) | LEFM (kPa) | ratio to LEFM | ratio to sigma_t | broken | wall (s) |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for line in open("results.txt"):
    name = line.split()[0]
    l = re.search(r"_l([0-9.]+)", name).group(1)
    a = re.search(r"_a([0-9.]+)", name)
    wall = re.search(r"wall_s=(\d+)", line).group(1)
    s = float(re.search(r"failure stress = ([-0-9.e+]+)", line).group(1))
    m = re.search(r"LEFM .* = ([-0-9.e+]+) Pa; ratio", line)
    lefm = float(m.group(1)) if m else None
    rt = float(re.search(r"sigma_t = [0-9.e+]+ Pa, ratio ([0-9.]+)", line).group(1))
    nb = re.search(r"broken (\d+)", line).group(1)
    if a:
        print(f"| {name} | {l} | {a.group(1)} | {s/1e3:.1f} | {lefm/1e3:.1f} | {s/lefm:.3f} | {rt:.3f} | {nb} | {wall} |")
    else:
        print(f"| {name} | {l} | - | {s/1e3:.1f} | - | - | {rt:.3f} | {nb} | {wall} |")
PY
