#!/bin/sh
# The level-ice sheet on the 45-degree slope without and with ice-structure friction
# (two runs side by side, about 4 min on 2 cores), then on the 45-degree cone (2 MPI
# ranks, about 6 min), then the table against Croasdale's breaking term and the figure
# slope-forces.png and the cone's frames cone-frames.png, in this folder (doc/figures keeps
# the committed copies: cp slope-forces.png cone-frames.png ../../doc/figures/ to refresh).
set -eu
cd "$(dirname "$0")"
LMP=${LMP:-../../build/lmp_ice}
MPIRUN=${MPIRUN:-mpirun --allow-run-as-root -np 2}
for mu in 0.0 0.1; do
  "$LMP" -in in.slope -var mu $mu -var dist 7.0 -var out slope_mu$mu.dat -log log.slope_mu$mu -screen none &
done
wait
$MPIRUN "$LMP" -in in.slope -var shape cone -var dist 3.0 -var out cone_mu0.0.dat -log log.cone_mu0.0 -screen none \
    -var images yes -var imgevery 20000 -var imgprefix cone
grep -h "^ICELATTICE slope: peak" log.slope_mu0.0 log.slope_mu0.1 log.cone_mu0.0
/usr/bin/python3 summary.py slope_mu0.0.dat:0.0 slope_mu0.1.dat:0.1 cone_mu0.0.dat:0.0:cone slope-forces.png
