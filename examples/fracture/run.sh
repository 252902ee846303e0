#!/bin/sh
# Toughness and strength of the fracture-energy material sets (potentials/*_gf.brittle):
# - centre-cracked plates scaled with the lattice (W = H = 64 l, crack 2a with a = 8 l and
#   16 l) at l = 1, 0.5, 0.25, 0.125 m: the same plate in units of l, so that only
#   l_ch / l changes; both rules of the set (ice_rule toughness, the default, and strength);
# - plates of a fixed size (W = H = 16 m, a = 2 and 4 m) at l = 0.1 m (and 0.05 m with
#   FINE=yes), where l_ch is resolved;
# - un-notched strips (32 l x 48 l) at l = 1, 0.5, 0.25, 0.1 m, both rules.
# Runs NP at a time (default 2), writes results.txt (one line per run) and prints the
# table of examples/fracture/README.md.
#
#   sh run.sh                       # about 1 min on 2 cores
#   FINE=yes sh run.sh              # adds l = 0.05 m, a = 2 and 4 m (about 4 more minutes)
#   MATERIAL=../../potentials/freshwater_ice_gf.brittle sh run.sh
set -eu
cd "$(dirname "$0")"
LMP=${LMP:-../../build/lmp_ice}
NP=${NP:-2}
MATERIAL=${MATERIAL:-../../potentials/sea_ice_gf.brittle}
mkdir -p work
# name | variables (emax: about 3 x the failure strain that LEFM or sigma_t gives sea ice)
{
  for rule in toughness strength; do
    for l in 1 0.5 0.25 0.125; do
      W=$(awk "BEGIN{print 64*$l}")
      echo "${rule}_plate_l${l}_a8 -var ice_rule $rule -var l $l -var W $W -var H $W -var a $(awk "BEGIN{print 8*$l}") -var emax $(awk "BEGIN{printf \"%.4g\", 1.25e-4/sqrt($l)}")"
      echo "${rule}_plate_l${l}_a16 -var ice_rule $rule -var l $l -var W $W -var H $W -var a $(awk "BEGIN{print 16*$l}") -var emax $(awk "BEGIN{printf \"%.4g\", 0.77e-4/sqrt($l)}")"
    done
    for l in 1 0.5 0.25 0.1; do
      echo "${rule}_strip_l${l} -var ice_rule $rule -var l $l -var a 0 -var W $(awk "BEGIN{print 32*$l}") -var H $(awk "BEGIN{print 48*$l}") -var emax 6e-4"
    done
  done
  [ "${FINE:-no}" = yes ] && echo "plate16_l0.05_a2 -var l 0.05 -var a 2 -var W 16 -var H 16 -var emax 1.6e-4" && echo "plate16_l0.05_a4 -var l 0.05 -var a 4 -var W 16 -var H 16 -var emax 1.1e-4"
  echo "plate16_l0.1_a2 -var l 0.1 -var a 2 -var W 16 -var H 16 -var emax 2.0e-4"
  echo "plate16_l0.1_a4 -var l 0.1 -var a 4 -var W 16 -var H 16 -var emax 1.5e-4"
} | sed 's/[[:space:]]*$//' > work/cases.txt
: > work/results.txt
# shellcheck disable=SC2016
xargs -L 1 -P "$NP" sh -c 'name=$1; shift; start=$(date +%s); "$0" -in in.plate -var material '"$MATERIAL"' -var out work/$name.dat "$@" -log work/$name.log -screen none; end=$(date +%s); line=$(grep "^ICELATTICE plate: \(W =\|failure\|LEFM\|K_IC\)" work/$name.log | tr "\n" " "); echo "$name wall_s=$((end-start)) $line" >> work/results.txt' "$LMP" < work/cases.txt
sort work/results.txt > results.txt
/usr/bin/python3 - <<'PY'
import re
print("| run | l (m) | l_ch / l | a (m) | Ft (N) | failure stress (kPa) | LEFM (kPa) | ratio to LEFM | ratio to sigma_t | broken | wall (s) |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for line in open("results.txt"):
    name = line.split()[0]
    l = float(re.search(r"l = ([0-9.e+-]+) m, dt", line).group(1))
    a = float(re.search(r"a = ([0-9.e+-]+) m", line).group(1))
    ft = float(re.search(r"Ft = ([0-9.e+-]+) N", line).group(1))
    lch = re.search(r"l_ch = E G_F / sigma_t\^2 = ([0-9.e+-]+) m", line)
    wall = re.search(r"wall_s=(\d+)", line).group(1)
    s = float(re.search(r"failure stress = ([-0-9.e+]+)", line).group(1))
    m = re.search(r"LEFM .* = ([-0-9.e+]+) Pa; ratio", line)
    rt = float(re.search(r"sigma_t = [0-9.e+]+ Pa, ratio ([0-9.]+)", line).group(1))
    nb = re.search(r"broken (\d+)", line).group(1)
    ratio = f"{float(lch.group(1)) / l:.2f}" if lch else "-"
    if m:
        lefm = float(m.group(1))
        print(f"| {name} | {l:g} | {ratio} | {a:g} | {ft:.4g} | {s/1e3:.1f} | {lefm/1e3:.1f} | {s/lefm:.3f} | {rt:.3f} | {nb} | {wall} |")
    else:
        print(f"| {name} | {l:g} | {ratio} | - | {ft:.4g} | {s/1e3:.1f} | - | - | {rt:.3f} | {nb} | {wall} |")
PY
