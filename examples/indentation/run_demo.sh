#!/bin/sh
# The indentation demo (Sayed & Timco 1998, section 4.1, Figs 8-10):
#  1. the paper's Fig 8 case: brittle sea ice, sigma_t = 0.4 MPa, the full 50 x 60
#     sheet pushed at 0.11 m/s against a 6 m flat indentor, with dump-image frames
#     (demo_img.<step>.png every IMGEVERY steps) and the data file demo.dat;
#  2. tools/fig8_montage.py: six of the frames in a 2 x 3 montage, fig8_montage.png;
#  3. run_sweep.sh (unless SWEEP=no): the brittle runs at 0.2 ... 1.0 MPa and Figs 9
#     and 10 (fig9_brittle.png, fig10_brittle.png);
#  4. Figs 11-13 from the visco-elastic runs when they are there (run_viscoelastic.sh
#     makes them; about 3 minutes, so the demo does not run it).
#
#   sh run_demo.sh                       (from any directory; about 1 minute)
#   SWEEP=no sh run_demo.sh              (the 0.4 MPa run and Fig 8 only)
#   LMP="mpirun -np 2 ../../build/lmp_ice" sh run_demo.sh
#
# Settings (environment): DMAX (m, default 0.3), IMGEVERY (default 500 steps),
# STEPS (the six frames of the montage, default "1000 2000 3000 4000 5000 6000":
# first cracks at step ~850, peak at step 4000, load gone by step ~5200 for the
# default lattice), SWEEP (yes/no).
set -e
cd "$(dirname "$0")"
LMP=${LMP:-../../build/lmp_ice}
# the paper's scene up to the first peak: no contacts, water drag or clearing (the
# deck's defaults for the record after it: run_sustained.sh); SCENE="" uses the defaults
SCENE=${SCENE-"-var contacts no -var water no -var clear no -var budget no"}
PYTHON=${PYTHON:-/usr/bin/python3}
DMAX=${DMAX:-0.3}
IMGEVERY=${IMGEVERY:-500}
STEPS=${STEPS:-"1000 2000 3000 4000 5000 6000"}
SWEEP=${SWEEP:-yes}
now() { date +%s.%N; }
since() { echo "$1 $(now)" | awk '{printf "%.1f", $2 - $1}'; }

t0=$(now)
echo "ICELATTICE indentation demo 1/4: brittle sea ice, 0.4 MPa, 50 x 60 nodes, v = 0.11 m/s to $DMAX m, frames every $IMGEVERY steps"
rm -f demo_img.*.png
$LMP -in in.indentation -log log.demo -screen none $SCENE \
    -var material ../../potentials/sea_ice.brittle -var sigt 0.4e6 \
    -var dmax "$DMAX" -var out demo.dat -var images yes -var imgevery "$IMGEVERY" -var imgprefix demo_img
grep "^ICELATTICE indentation: peak" log.demo
nimg=$(ls demo_img.*.png | wc -l)
echo "ICELATTICE indentation demo: $nimg frames demo_img.*.png, data demo.dat ($(since "$t0") s)"

t1=$(now)
echo "ICELATTICE indentation demo 2/4: Fig 8 montage"
set --
for s in $STEPS; do
    f=$(printf "demo_img.%06d.png" "$s")
    if [ ! -f "$f" ]; then
        echo "ICELATTICE indentation demo: no frame $f; picking six frames over t <= 1.1 s"
        set --
        break
    fi
    set -- "$@" "$s"
done
if [ $# -eq 6 ]; then
    $PYTHON ../../tools/fig8_montage.py demo_img.*.png --data demo.dat --steps "$@" -o fig8_montage.png
else
    $PYTHON ../../tools/fig8_montage.py demo_img.*.png --data demo.dat --tmax 1.1 -o fig8_montage.png
fi
echo "ICELATTICE indentation demo: fig8_montage.png ($(since "$t1") s)"

if [ "$SWEEP" = yes ]; then
    t2=$(now)
    echo "ICELATTICE indentation demo 3/4: brittle sweep 0.2 ... 1.0 MPa and Figs 9, 10"
    LMP="$LMP" PYTHON="$PYTHON" DMAX="$DMAX" sh run_sweep.sh
    echo "ICELATTICE indentation demo: fig9_brittle.png, fig10_brittle.png ($(since "$t2") s)"
else
    echo "ICELATTICE indentation demo 3/4: skipped (SWEEP=no)"
fi

sea=""
fresh=""
for v in 0.11 0.056 0.011; do
    [ -f "visco_sea_s0.4_v${v}_seed4871.dat" ] && sea="$sea visco_sea_s0.4_v${v}_seed4871.dat"
    [ -f "visco_fresh_s1.0_v${v}_seed4871.dat" ] && fresh="$fresh visco_fresh_s1.0_v${v}_seed4871.dat"
done
if [ -n "$sea" ] && [ -n "$fresh" ]; then
    echo "ICELATTICE indentation demo 4/4: Figs 11-13 from the visco-elastic runs there"
    $PYTHON ../../tools/indentation_figures.py --fig11 $sea --fig13 $sea \
        --fig12 "sea ice, 0.4 MPa" $sea --fig12 "freshwater ice, 1.0 MPa" $fresh \
        --fig11-out fig11_visco.png --fig12-out fig12_visco.png --fig13-out fig13_visco.png
else
    echo "ICELATTICE indentation demo 4/4: no visco-elastic runs here; sh run_viscoelastic.sh makes them and Figs 11-13"
fi
echo "ICELATTICE indentation demo: done in $(since "$t0") s"
