#!/bin/sh
# Brittle plane indentation over a range of tensile strengths (Sayed & Timco 1998,
# section 4.1, Figs 9 and 10): one run of in.indentation per strength and seed, then
# the peak mean indentor stress per run and per strength (mean and range over the
# seeds), and Figs 9 and 10 (tools/indentation_figures.py; with several seeds the
# mean curve per strength, the range over the seeds shaded).
#
#   sh run_sweep.sh                                   (from any directory)
#   SEEDS="4871 11 22" sh run_sweep.sh                (3 lattices per strength)
#   BH=0 sh run_sweep.sh                              (no dashpot: b = 0)
#   BREAK=spring sh run_sweep.sh                      (the spring's force alone breaks a bond)
#   SIGTS="0.4" V=0.055 TAG=half sh run_sweep.sh      (half the velocity)
#   JITTER=0.2 SEEDS="1 2 3 4 5 6 7 8" sh run_sweep.sh (a more irregular lattice)
#   LMP="mpirun -np 2 ../../build/lmp_ice" sh run_sweep.sh
#
# Settings (environment):
#   SIGTS  tensile strengths in MPa          (default "0.2 0.4 0.6 0.8 1.0")
#   SEEDS  lattice seeds                     (default 4871, the deck's)
#   DMAX   indentation displacement, m       (default 0.3; every peak is before 0.2 m)
#   V      ice velocity, m/s                 (default 0.11, the paper's)
#   RAMP   velocity ramp-up time, s          (default 0)
#   W      indentor width, m                 (default 6, the paper's)
#   JITTER lattice irregularity, l            (default 0.15, the deck's; 0.2: see
#          doc/paper.md, "Why the peak grows less than the strength")
#   BH     dashpot constant b per metre of thickness, N s/m (default: that of
#          MATERIAL, 28e3); when set, a temporary copy of MATERIAL with ice_bh = BH
#          is used (and removed at the end)
#   BREAK  total/spring: what ice/brittle's breaking test compares with Ft, the
#          spring plus the dashpot (default, the paper's "normal force") or the
#          spring alone (bond_style keyword break)
#   MATERIAL  (default ../../potentials/sea_ice.brittle; sigma_t is set by SIGTS)
#   TAG    prefix of the output files       (default brittle, with _bh<BH>, _break<BREAK>
#          and _jitter<JITTER> for each setting that differs from the deck's)
#   FIGS   yes/no: make Figs 9 and 10       (default yes)
#   RUN    yes/no: no = make the figures from the data files already there
#
# Writes <TAG>_s<sigma>_seed<seed>.dat and log.<TAG>_s<sigma>_seed<seed> per run,
# <TAG>_peaks.dat (one line per run: sigma_t (MPa), seed, peak (Pa), displacement at
# the peak (m), broken bonds and crack length per area (1/m) at the end, wall time (s)),
# and fig9_<TAG>.png, fig10_<TAG>.png.
set -e
cd "$(dirname "$0")"
LMP=${LMP:-../../build/lmp_ice}
# the paper's scene up to the first peak: no contacts, water drag or clearing (the
# deck's defaults for the record after it: run_sustained.sh); SCENE="" uses the defaults
SCENE=${SCENE-"-var contacts no -var water no -var clear no -var budget no"}
PYTHON=${PYTHON:-/usr/bin/python3}
SIGTS=${SIGTS:-"0.2 0.4 0.6 0.8 1.0"}
SEEDS=${SEEDS:-4871}
DMAX=${DMAX:-0.3}
V=${V:-0.11}
RAMP=${RAMP:-0}
W=${W:-6.0}
JITTER=${JITTER:-0.15}
MATERIAL=${MATERIAL:-../../potentials/sea_ice.brittle}
FIGS=${FIGS:-yes}
if [ -n "$BH" ]; then
    mat=$(mktemp "${TMPDIR:-/tmp}/icelattice_bh.XXXXXX")
    trap 'rm -f "$mat"' EXIT
    sed "s/^variable ice_bh .*/variable ice_bh   equal $BH   # N s\/m per metre of thickness (run_sweep.sh BH)/" \
        "$MATERIAL" > "$mat"
    grep -q "^variable ice_bh   equal $BH " "$mat" || { echo "run_sweep.sh: no ice_bh line in $MATERIAL" >&2; exit 1; }
    echo "ICELATTICE indentation sweep: b = $BH N s/m per m of thickness (copy of $MATERIAL in $mat)"
    MATERIAL=$mat
fi
BREAK=${BREAK:-total}
# the default tag names every setting that differs from the deck's
tag=brittle
[ -n "$BH" ] && tag=${tag}_bh$BH
[ "$BREAK" = total ] || tag=${tag}_break$BREAK
[ "$JITTER" = 0.15 ] || tag=${tag}_jitter$JITTER
TAG=${TAG:-$tag}

nrun=0
for s in $SIGTS; do for seed in $SEEDS; do nrun=$((nrun + 1)); done; done
echo "ICELATTICE indentation sweep $TAG: $nrun runs, sigma_t = $SIGTS MPa, seeds $SEEDS, v = $V m/s, w = $W m, jitter $JITTER l, dmax = $DMAX m, break $BREAK, material $MATERIAL"

if [ "${RUN:-yes}" != no ]; then
    t0=$(date +%s.%N)
    i=0
    echo "# sigma_t(MPa) seed peak(Pa) d_at_peak(m) broken_bonds_end crack_per_area_end(1/m) wall(s)" > "${TAG}_peaks.dat"
    for s in $SIGTS; do
        for seed in $SEEDS; do
            i=$((i + 1))
            name="${TAG}_s${s}_seed${seed}"
            ts=$(date +%s.%N)
            $LMP -in in.indentation -log "log.$name" -screen none $SCENE \
                -var material "$MATERIAL" -var sigt "${s}e6" -var seed "$seed" \
                -var v "$V" -var ramp "$RAMP" -var w "$W" -var dmax "$DMAX" -var breakon "$BREAK" -var jitter "$JITTER" \
                -var out "$name.dat"
            te=$(date +%s.%N)
            line=$(grep "^ICELATTICE indentation: peak" "log.$name" || true)
            if [ -z "$line" ]; then
                echo "run $i/$nrun: $name: no peak line in log.$name" >&2
                exit 1
            fi
            # peak (Pa), displacement at the peak (m); broken bonds and crack length per
            # area at the end, from the last line of the data file
            set -- $(echo "$line" | sed 's/.*= \([^ ]*\) Pa at displacement \([^ ]*\) m.*/\1 \2/') \
                   $(tail -n 1 "$name.dat" | awk '{print $6, $5}')
            echo "$s $seed $1 $2 $3 $4 $ts $te" | awk '{
                printf "%s %s %.6g %.6g %d %.6g %.2f\n", $1, $2, $3, $4, $5, $6, $8 - $7 }' >> "${TAG}_peaks.dat"
            awk -v i="$i" -v n="$nrun" -v s="$s" -v seed="$seed" -v p="$1" -v d="$2" -v nb="$3" -v c="$4" \
                -v w="$(echo "$ts $te" | awk '{print $2 - $1}')" 'BEGIN {
                printf "run %d/%d: sigma_t %s MPa, seed %s: peak %.3f MPa at %.4f m; at the end %d broken bonds, crack length per area %.4f 1/m (%.1f s)\n",
                       i, n, s, seed, p / 1.0e6, d, nb, c, w }'
        done
    done
    t1=$(date +%s.%N)

    echo "ICELATTICE indentation sweep $TAG: peak mean indentor stress (MPa) per strength"
    echo "| sigma_t (MPa) | runs | mean | min | max |"
    echo "| --- | --- | --- | --- | --- |"
    awk '!/^#/ { n[$1]++; sum[$1] += $3; if (!($1 in mn) || $3 < mn[$1]) mn[$1] = $3; if (!($1 in mx) || $3 > mx[$1]) mx[$1] = $3 }
         END { for (s in n) printf "| %s | %d | %.2f | %.2f | %.2f |\n", s, n[s], sum[s] / n[s] / 1e6, mn[s] / 1e6, mx[s] / 1e6 }' \
        "${TAG}_peaks.dat" | sort -t '|' -k 2 -g
    echo "ICELATTICE indentation sweep $TAG: $nrun runs in $(echo "$t0 $t1" | awk '{printf "%.1f", $2 - $1}') s"
fi

if [ "$FIGS" = yes ]; then
    # one seed: a curve per strength; several: the mean over the seeds per strength,
    # the range shaded (the tables list every run)
    set -- $SEEDS
    mean=""
    [ $# -gt 1 ] && mean=--seed-mean
    files=""
    for s in $SIGTS; do for seed in $SEEDS; do files="$files ${TAG}_s${s}_seed${seed}.dat"; done; done
    $PYTHON ../../tools/indentation_figures.py --w "$W" $mean --fig9 $files --fig10 $files \
        --fig9-out "fig9_$TAG.png" --fig10-out "fig10_$TAG.png"
fi
