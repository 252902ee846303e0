#!/bin/sh
# The pressure-ridge scenes (Sayed & Timco 1998, section 5): Ridge 1 (in.ridge1: ridge with
# sail, consolidated layer and keel against a pier with an ice cone) and Ridge 2 (in.ridge2:
# triangular keel under a rigid moving top boundary against a vertical structure), then
# tools/ridge_figures.py: fig15_ridge1_fx.png, fig16_ridge1_fy.png, fig17_ridge1_pressure.png,
# fig19_ridge2_forces.png, fig20_ridge2_pressure.png and a table of the peaks.
#
#   sh run.sh                       (from any directory; about 10 s of runs on 1 core)
#   TEND=3 sh run.sh                (shorter runs)
#   RUN=no sh run.sh                (figures only, from the files there)
#   LMP="mpirun -np 2 ../../build/lmp_ice" sh run.sh
set -e
cd "$(dirname "$0")"
LMP=${LMP:-../../build/lmp_ice}
PYTHON=${PYTHON:-/usr/bin/python3}
TEND=${TEND:-12.0}
RUN=${RUN:-yes}
now() { date +%s.%N; }
since() { echo "$1 $(now)" | awk '{printf "%.1f", $2 - $1}'; }

if [ "$RUN" = yes ]; then
    for r in 1 2; do
        t0=$(now)
        echo "ICELATTICE ridge $r: $LMP -in in.ridge$r -var tend $TEND"
        $LMP -in in.ridge$r -log log.ridge$r -screen none -var tend "$TEND"
        grep "^ICELATTICE ridge: before impact" log.ridge$r
        grep "^ICELATTICE ridge: ridge$r: peak" log.ridge$r
        echo "ICELATTICE ridge $r: ridge$r.forces, ridge$r.dat, ridge$r.dump ($(since "$t0") s)"
    done
fi
$PYTHON ../../tools/ridge_figures.py --ridge1 ridge1 --ridge2 ridge2
