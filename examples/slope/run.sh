#!/bin/sh
# The level-ice sheet on the 45-degree slope without and with ice-structure friction
# (two runs side by side, about 4 min on 2 cores), then the table against Croasdale's
# breaking term and the figure (doc/figures/slope-forces.png).
set -eu
cd "$(dirname "$0")"
LMP=${LMP:-../../build/lmp_ice}
for mu in 0.0 0.1; do
  "$LMP" -in in.slope -var mu $mu -var dist 7.0 -var out slope_mu$mu.dat -log log.slope_mu$mu -screen none &
done
wait
grep -h "^ICELATTICE slope: peak" log.slope_mu0.0 log.slope_mu0.1
/usr/bin/python3 summary.py slope_mu0.0.dat:0.0 slope_mu0.1.dat:0.1 ../../doc/figures/slope-forces.png
