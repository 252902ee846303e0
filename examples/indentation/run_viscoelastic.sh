#!/bin/sh
# Visco-elastic plane indentation (Sayed & Timco 1998, section 4.2, Figs 11-13): the
# full 50 x 60 sheet of in.indentation with the Glen's-law element (B = 19 MN
# s^(1/3) m^(-1/3), n = 3) of potentials/sea_ice.viscoelastic (sigma_t = 0.4 MPa) and
# potentials/freshwater_ice.viscoelastic (1.0 MPa), each at the paper's three ice
# velocities 0.11, 0.056 and 0.011 m/s (nominal strain rates v/(4 w) = 4.6e-3,
# 2.3e-3 and 4.6e-4 1/s for w = 6 m): 6 runs, then Figs 11, 12 and 13
# (tools/indentation_figures.py, which also prints the tables).
#
#   sh run_viscoelastic.sh                       (from any directory; about 3 min)
#   SEEDS="4871 11 22" sh run_viscoelastic.sh    (3 lattices: 18 runs, about 9 min; mean curves)
#   VS="0.11 0.011" DMAX=0.2 sh run_viscoelastic.sh
#   LMP="mpirun -np 2 ../../build/lmp_ice" sh run_viscoelastic.sh
#
# Settings (environment): VS (velocities, m/s), SEEDS (default 4871), DMAX (m,
# default 0.3), ICES (default "sea fresh"), FIGS (yes/no), PEAKS (the table file,
# default visco_peaks.dat).
# RUN=no makes the figures from the data files already there, without running.
# Writes visco_<ice>_s<sigma>_v<v>_seed<seed>.dat and log.visco_... per run,
# $PEAKS (default visco_peaks.dat; one line per run: ice, sigma_t (MPa), v (m/s), v/(4w) (1/s), seed,
# peak (Pa), displacement at the peak (m), broken bonds and crack length per area at
# the end, wall time (s)), fig11_visco.png, fig12_visco.png, fig13_visco.png.
set -e
cd "$(dirname "$0")"
LMP=${LMP:-../../build/lmp_ice}
# the paper's scene up to the first peak: no contacts, water drag or clearing (the
# deck's defaults for the record after it: run_sustained.sh); SCENE="" uses the defaults
SCENE=${SCENE-"-var contacts no -var water no -var clear no -var budget no"}
PYTHON=${PYTHON:-/usr/bin/python3}
VS=${VS:-"0.11 0.056 0.011"}
SEEDS=${SEEDS:-4871}
DMAX=${DMAX:-0.3}
ICES=${ICES:-"sea fresh"}
PEAKS=${PEAKS:-visco_peaks.dat}
FIGS=${FIGS:-yes}
W=6.0

nrun=0
for ice in $ICES; do for v in $VS; do for seed in $SEEDS; do nrun=$((nrun + 1)); done; done; done
echo "ICELATTICE visco-elastic indentation: $nrun runs, ices $ICES, v = $VS m/s, seeds $SEEDS, dmax = $DMAX m"

if [ "${RUN:-yes}" != no ]; then
    t0=$(date +%s.%N)
    i=0
    echo "# ice sigma_t(MPa) v(m/s) v/(4w)(1/s) seed peak(Pa) d_at_peak(m) broken_bonds_end crack_per_area_end(1/m) wall(s)" > "$PEAKS"
    for ice in $ICES; do
        case $ice in
            sea)   mat=../../potentials/sea_ice.viscoelastic; s=0.4 ;;
            fresh) mat=../../potentials/freshwater_ice.viscoelastic; s=1.0 ;;
            *) echo "run_viscoelastic.sh: unknown ice '$ice' (sea or fresh)" >&2; exit 1 ;;
        esac
        for v in $VS; do
            for seed in $SEEDS; do
                i=$((i + 1))
                name="visco_${ice}_s${s}_v${v}_seed${seed}"
                ts=$(date +%s.%N)
                # sigma_t is passed explicitly: the deck's sigt (default 0.4e6) replaces
                # the strength of the material file
                $LMP -in in.indentation -log "log.$name" -screen none $SCENE \
                    -var material "$mat" -var sigt "${s}e6" -var seed "$seed" \
                    -var v "$v" -var dmax "$DMAX" -var out "$name.dat"
                te=$(date +%s.%N)
                line=$(grep "^ICELATTICE indentation: peak" "log.$name" || true)
                if [ -z "$line" ]; then
                    echo "run $i/$nrun: $name: no peak line in log.$name" >&2
                    exit 1
                fi
                set -- $(echo "$line" | sed 's/.*= \([^ ]*\) Pa at displacement \([^ ]*\) m.*/\1 \2/') \
                       $(tail -n 1 "$name.dat" | awk '{print $6, $5}')
                echo "$ice $s $v $seed $1 $2 $3 $4 $ts $te" | awk -v w="$W" '{
                    printf "%s %s %s %.3g %s %.6g %.6g %d %.6g %.2f\n", $1, $2, $3, $3 / (4 * w), $4, $5, $6, $7, $8, $10 - $9 }' >> "$PEAKS"
                awk -v i="$i" -v n="$nrun" -v ice="$ice" -v s="$s" -v v="$v" -v seed="$seed" -v p="$1" -v d="$2" \
                    -v nb="$3" -v c="$4" -v w="$W" -v wall="$(echo "$ts $te" | awk '{print $2 - $1}')" 'BEGIN {
                    printf "run %d/%d: %s ice, sigma_t %s MPa, v %s m/s (v/(4w) = %.2g 1/s), seed %s: peak %.3f MPa at %.4f m; at the end %d broken bonds, crack length per area %.4f 1/m (%.1f s)\n",
                           i, n, ice, s, v, v / (4 * w), seed, p / 1.0e6, d, nb, c, wall }'
            done
        done
    done
    t1=$(date +%s.%N)
    echo "ICELATTICE visco-elastic indentation: $nrun runs in $(echo "$t0 $t1" | awk '{printf "%.1f", $2 - $1}') s"
fi

if [ "$FIGS" = yes ]; then
    set -- $SEEDS
    mean=""
    [ $# -gt 1 ] && mean=--seed-mean
    sea=""
    fresh=""
    for v in $VS; do
        for seed in $SEEDS; do
            [ -f "visco_sea_s0.4_v${v}_seed$seed.dat" ] && sea="$sea visco_sea_s0.4_v${v}_seed$seed.dat"
            [ -f "visco_fresh_s1.0_v${v}_seed$seed.dat" ] && fresh="$fresh visco_fresh_s1.0_v${v}_seed$seed.dat"
        done
    done
    # Figs 11 and 13: the sea-ice runs as in the paper (the freshwater ones when
    # only those were run); Fig 12: both. Several seeds: mean curves (Figs 11, 13)
    # and mean points with the range as error bars (Fig 12)
    main=${sea:-$fresh}
    set -- $mean --fig11 $main --fig13 $main
    [ -n "$sea" ] && set -- "$@" --fig12 "sea ice, 0.4 MPa" $sea
    [ -n "$fresh" ] && set -- "$@" --fig12 "freshwater ice, 1.0 MPa" $fresh
    $PYTHON ../../tools/indentation_figures.py "$@" --w "$W" \
        --fig11-out fig11_visco.png --fig12-out fig12_visco.png --fig13-out fig13_visco.png
fi
