#!/bin/sh
# Indentation beyond the first failure: long records with the deck's defaults (damped
# contacts, water drag, clearing), the energy budget, and the first peak over several
# lattices with and without those mechanisms. Figures and tables from
# tools/sustained_figures.py (Debian /usr/bin/python3, numpy, matplotlib).
#
#   sh run_sustained.sh            (from any directory; about 4 min on 2 cores)
#   RUN=no sh run_sustained.sh     (figures and tables from the files already there)
#
# Settings (environment): LMP (default ../../build/lmp_ice), SEEDS (long records,
# default "4871 11 22 33"), PSEEDS (first-peak study, default "1 2 3 4 5 6 7 8"),
# WSEEDS (first peak with and without water drag alone, 0.4 MPa, default 1-24),
# NPAR (runs at a time, default 2).
# Writes sus_*.dat and log.sus_* (long records), peak_*.dat (first-peak study),
# fig_sustained_record.png, fig_sustained_budget.png, fig_sustained_speeds.png and
# sustained_summary.md; a 16 m record (long_d16.dat, 145 s at 0.11 m/s, with bond dumps
# every 20000 steps) and, from tools/standoff.py, where the rigid sheet is against the
# indentor: fig_sustained_standoff.png and standoff.md.
set -e
cd "$(dirname "$0")"
LMP=${LMP:-../../build/lmp_ice}
PYTHON=${PYTHON:-/usr/bin/python3}
SEEDS=${SEEDS:-"4871 11 22 33"}
PSEEDS=${PSEEDS:-"1 2 3 4 5 6 7 8"}
NPAR=${NPAR:-2}
WSEEDS=${WSEEDS:-"$(seq -s ' ' 1 24)"}
OFF="-var contacts no -var water no -var clear no"
jobs=$(mktemp "${TMPDIR:-/tmp}/icelattice_sus.XXXXXX")
trap 'rm -f "$jobs"' EXIT

if [ "${RUN:-yes}" = yes ]; then
    : > "$jobs"
    # long records: 18.2 s at 0.11 m/s (d = 2 m), several lattices
    for s in $SEEDS; do
        echo "sus_v0.11_w6_seed$s -var v 0.11 -var dmax 2.0 -var seed $s" >> "$jobs"
    done
    # the same time at 0.02 and 0.3 m/s, a 12 m indentor, and the plain deck
    echo "sus_v0.02_w6_seed4871 -var v 0.02 -var dmax 0.364" >> "$jobs"
    echo "sus_v0.3_w6_seed4871 -var v 0.3 -var dmax 5.46" >> "$jobs"
    echo "sus_v0.11_w12_seed4871 -var v 0.11 -var dmax 2.0 -var w 12.0" >> "$jobs"
    echo "sus_plain_v0.11_w6_seed4871 -var v 0.11 -var dmax 2.0 $OFF -var erest 1.0" >> "$jobs"
    # 16 m of indentation (145 s), with the bonds dumped: the stand-off of the rigid sheet
    echo "long_d16 -var v 0.11 -var dmax 16.0 -var fdump yes -var imgevery 20000 -var fdumpfile long_d16.bonds" >> "$jobs"
    # first peak: 8 lattices, 0.4 and 1.0 MPa; plain deck, defaults, and the other
    # reading of the paper's +-0.15 l (exactly +-0.15 l, random sign)
    for s in $PSEEDS; do
        for sig in 0.4 1.0; do
            echo "peak_plain_s${sig}_seed$s -var sigt ${sig}e6 -var dmax 0.3 -var seed $s -var budget no $OFF -var erest 1.0" >> "$jobs"
            echo "peak_default_s${sig}_seed$s -var sigt ${sig}e6 -var dmax 0.3 -var seed $s -var budget no" >> "$jobs"
            echo "peak_sign_s${sig}_seed$s -var sigt ${sig}e6 -var dmax 0.3 -var seed $s -var budget no -var jittermode sign" >> "$jobs"
        done
    done
    # water drag alone against the plain deck, paired by lattice
    for s in $WSEEDS; do
        echo "peak_water_s0.4_seed$s -var sigt 0.4e6 -var dmax 0.3 -var seed $s -var budget no -var contacts no -var clear no" >> "$jobs"
        case " $PSEEDS " in *" $s "*) ;; *)
            echo "peak_plain_s0.4_seed$s -var sigt 0.4e6 -var dmax 0.3 -var seed $s -var budget no $OFF -var erest 1.0" >> "$jobs" ;;
        esac
    done
    # no trailing blanks: xargs -L 1 would join such a line to the next
    sed -i 's/[[:space:]]*$//' "$jobs"
    # shellcheck disable=SC2016
    xargs -P "$NPAR" -L 1 sh -c 'name=$1; shift; t0=$(date +%s); '"$LMP"' -in in.indentation -var out $name.dat -log log.$name -echo none -screen none "$@"; echo "$name: $(($(date +%s)-t0)) s"' sh < "$jobs"
fi
"$PYTHON" ../../tools/sustained_figures.py .
"$PYTHON" ../../tools/standoff.py long_d16.bonds long_d16.dat --l 1.0 --w 6.0 --fig fig_sustained_standoff.png > standoff.md
cat standoff.md
