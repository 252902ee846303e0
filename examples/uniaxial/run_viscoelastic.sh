#!/bin/sh
# Visco-elastic uniaxial compression (Sayed & Timco 1998, section 3.2, Figs 5 and 6).
#
# The full 60 x 50 node jittered lattice of in.uniaxial with the Glen's-law element
# of potentials/sea_ice.viscoelastic (B = 19 MN s^(1/3) m^(-1/3), n = 3), no
# fracture, no hold. One run per strain rate, loaded to axial strain EMAX in NSTEPS
# steps; slow rates use mass scaling (as tests/test_viscoelastic_lattice.py does):
#     dt        = EMAX / rate / NSTEPS
#     massscale = max(1, (dt / (0.25 dtcrit))^2),  dtcrit = sqrt(2/3) sqrt(788 kg / 1e9 N/m)
# so that dt stays at 1/4 of the critical step of the scaled mass and every scaled
# run has the same number of wave transits during the loading (quasi-static).
# Rates at which dt <= 0.25 dtcrit (here 1e-1 1/s) run with the real mass.
#
# Fig 5 (stress-strain curves) uses the runs at 1e-3 and 1e-2 1/s of the sweep,
# Fig 6 (plateau stress vs strain rate) all of them; tools/plot_viscoelastic.py
# makes both PNGs and prints the table.
#
#   sh run_viscoelastic.sh                       (from any directory)
#   RATES="1e-4 1e-3" EMAX=0.03 NSTEPS=6000 sh run_viscoelastic.sh
#   LMP="mpirun -np 2 ../../build/lmp_ice" sh run_viscoelastic.sh
#
# Writes ve_<rate>.dat and log.ve_<rate> per rate, fig5_viscoelastic_stress_strain.png
# and fig6_strength_vs_rate.png.
set -e
cd "$(dirname "$0")"
LMP=${LMP:-../../build/lmp_ice}
PYTHON=${PYTHON:-/usr/bin/python3}
RATES=${RATES:-"1e-5 3e-5 1e-4 3e-4 1e-3 3e-3 1e-2 3e-2 1e-1"}
EMAX=${EMAX:-0.05}
NSTEPS=${NSTEPS:-10000}
MATERIAL=../../potentials/sea_ice.viscoelastic

nrun=0
for r in $RATES; do nrun=$((nrun + 1)); done
echo "ICELATTICE visco-elastic uniaxial: $nrun runs, 60 x 50 jittered lattice, emax = $EMAX, $NSTEPS loading steps each"

t0=$(date +%s)
i=0
files=""
for r in $RATES; do
    i=$((i + 1))
    set -- $(awk -v r="$r" -v e="$EMAX" -v n="$NSTEPS" 'BEGIN {
        dtc = sqrt(2.0 / 3.0) * sqrt(788.0 / 1.0e9)
        dt = e / r / n
        s = (dt / (0.25 * dtc)) ^ 2
        if (s < 1.0) s = 1.0
        printf "%.10g %.10g\n", dt, s }')
    dt=$1
    ms=$2
    ts=$(date +%s)
    $LMP -in in.uniaxial -log "log.ve_$r" -screen none \
        -var material "$MATERIAL" -var thold 0 -var rate "$r" -var emax "$EMAX" \
        -var dt "$dt" -var massscale "$ms" -var out "ve_$r.dat"
    te=$(date +%s)
    stress=$(sed -n 's/^ICELATTICE uniaxial: end of loading: stress = \([^ ]*\).*/\1/p' "log.ve_$r")
    if [ -z "$stress" ]; then
        echo "run $i/$nrun: rate $r 1/s: no end-of-loading line in log.ve_$r" >&2
        exit 1
    fi
    awk -v i="$i" -v n="$nrun" -v r="$r" -v dt="$dt" -v ms="$ms" -v s="$stress" -v w=$((te - ts)) 'BEGIN {
        printf "run %d/%d: rate %s 1/s, dt = %.4g s, massscale = %.4g: stress at end of loading = %.4f MPa (%d s)\n",
               i, n, r, dt, ms, s / 1.0e6, w }'
    files="$files ve_$r.dat"
done
t1=$(date +%s)
echo "ICELATTICE visco-elastic uniaxial: $nrun runs in $((t1 - t0)) s"

# Fig 5: the two rates of the paper's figure, when they were run
fig5=""
for r in 1e-3 1e-2; do
    case " $RATES " in *" $r "*) fig5="$fig5 ve_$r.dat" ;; esac
done
set --
[ -n "$fig5" ] && set -- --fig5 $fig5
$PYTHON ../../tools/plot_viscoelastic.py "$@" --fig6 $files \
    --fig5-out fig5_viscoelastic_stress_strain.png --fig6-out fig6_strength_vs_rate.png
echo "ICELATTICE visco-elastic uniaxial: done in $(($(date +%s) - t0)) s"
