#!/bin/sh
# Run the uniaxial compression example on the regular and on the jittered lattice,
# then plot both with tools/plot_uniaxial.py.
#   sh run.sh                  (from any directory)
#   LMP="mpirun -np 2 ../../build/lmp_ice" sh run.sh
set -e
cd "$(dirname "$0")"
LMP=${LMP:-../../build/lmp_ice}
PYTHON=${PYTHON:-/usr/bin/python3}
$LMP -in in.uniaxial -var jitter 0 -var out uniaxial_regular.dat -log log.regular
$LMP -in in.uniaxial -var out uniaxial_jittered.dat -log log.jittered
grep "^ICELATTICE" log.regular log.jittered
$PYTHON ../../tools/plot_uniaxial.py uniaxial_regular.dat uniaxial_jittered.dat \
    --labels "regular lattice" "jittered +-0.15 l" -o uniaxial.png
