#!/bin/sh
# Heterogeneous ice (fix ice/field): the validation runs and the figures of
# examples/heterogeneous/README.md and doc/beyond.md ("Heterogeneous ice and the size effect"). About 12 min on 2 cores.
#
#   sh run.sh                 (from any directory)
#   RUN=no sh run.sh          (tables and figures from the files already there)
#
# Parts (environment PARTS, default "picture tension cov width"):
#   picture  the brittle indentation on a Weibull (m = 5, corr 2 m) sheet: the strength
#            field and the cracks (fig_field_cracks.png), and the field's correlation
#            (lognormal 0.3, corr 4 m, Gaussian and exponential) against the request
#            (fig_field_correlation.png)
#   tension  weakest link: strips of 10 x 12, 20 x 24, 40 x 48 nodes in tension,
#            Weibull m = 5 and 10 (corr 0) and homogeneous, SEEDS lattices each
#   cov      indentation peak against the CoV of a lognormal strength field (corr 2 m)
#   width    indentation peak against the indentor width w = 3, 6, 12 m, homogeneous and
#            Weibull m = 7.7 and 18.5 (potentials/flaws_aly2019.field), corr 0, and
#            Weibull m = 18.5 with corr 5 m
# Settings: LMP, NPAR (runs at a time, default 2), SEEDS (default "1 2 3 4 5 6"),
# WIDTHS (part width, default "3 6 12"; 24 runs on a 200 x 240 sheet, about 60 s a run,
# 48 on 400 x 480 to d = 0.5 m, 3-7 min a run), SERIES (part width, default
# "h m7.7 m18.5 m18.5c5": homogeneous, Weibull 7.7 and 18.5 uncorrelated, 18.5 with corr 5 m).
# The validation tables used SEEDS="$(seq -s ' ' 1 24)" for 3, 6, 12 m and 1-8 for 24 m.
set -e
cd "$(dirname "$0")"
LMP=${LMP:-../../build/lmp_ice}
PYTHON=${PYTHON:-/usr/bin/python3}
NPAR=${NPAR:-2}
SEEDS=${SEEDS:-"1 2 3 4 5 6"}
PARTS=${PARTS:-"picture tension cov width"}
IND=../indentation/in.indentation
PLAIN="-var contacts no -var water no -var clear no -var budget no"
jobs=$(mktemp "${TMPDIR:-/tmp}/icelattice_het.XXXXXX")
trap 'rm -f "$jobs"' EXIT
if [ "${RUN:-yes}" = yes ]; then
    : > "$jobs"
    for part in $PARTS; do
        case $part in
        picture)
            echo "pic_weibull5 $IND -var dmax 0.3 $PLAIN -var field yes -var fdist weibull -var fvalue 5 -var fcorr 2 -var fdump yes -var fdumpfile pic_weibull5.bonds -var imgevery 1685" >> "$jobs"
            echo "corr_gauss $IND -var dmax 0 $PLAIN -var nx 120 -var ny 140 -var field yes -var fdist lognormal -var fvalue 0.3 -var fcorr 4 -var fdump yes -var fdumpfile corr_gauss.bonds" >> "$jobs"
            ;;
        tension)
            for s in $SEEDS; do for m in 0 5 10; do for n in "10 12" "20 24" "40 48"; do
                set -- $n
                echo "ten_m${m}_n$1_seed$s in.tension -var nx $1 -var ny $2 -var m $m -var seed $s" >> "$jobs"
            done; done; done ;;
        cov)
            for s in $SEEDS 7 8; do for c in 0 0.1 0.2 0.3; do
                f="-var field yes -var fdist lognormal -var fvalue $c -var fcorr 2 -var fseed $s"
                [ "$c" = 0 ] && f=""
                echo "cov_c${c}_seed$s $IND -var dmax 0.3 $PLAIN -var seed $s $f" >> "$jobs"
            done; done ;;
        width)
            for s in $SEEDS; do for w in ${WIDTHS:-3 6 12}; do
                # the sheet grows with the indentor from 12 m on (w / sheet width 0.12)
                d=0.3
                case $w in
                    12) g="-var nx 100 -var ny 120" ;;
                    24) g="-var nx 200 -var ny 240" ;;
                    48) g="-var nx 400 -var ny 480"; d=0.5 ;;    # its peak comes later
                    *) g="" ;;
                esac
                for series in ${SERIES:-h m7.7 m18.5 m18.5c5}; do
                    case $series in
                        h) f="" ;;
                        m7.7|m18.5) f="-var field yes -var fdist weibull -var fvalue ${series#m} -var fseed $s" ;;
                        m18.5c5) f="-var field yes -var fdist weibull -var fvalue 18.5 -var fcorr 5 -var fseed $s" ;;
                        *) echo "run.sh: unknown SERIES entry '$series' (h m7.7 m18.5 m18.5c5)" >&2; exit 1 ;;
                    esac
                    echo "wid_${series}_w${w}_seed$s $IND -var dmax $d $PLAIN -var seed $s -var w $w $g $f" >> "$jobs"
                done
            done; done ;;
        esac
    done
    # no trailing blanks: xargs -L 1 would join such a line to the next
    sed -i 's/[[:space:]]*$//' "$jobs"
    # shellcheck disable=SC2016
    xargs -P "$NPAR" -L 1 sh -c 'name=$1; deck=$2; shift 2; t0=$(date +%s); '"$LMP"' -in $deck -var out $name.dat -log log.$name -echo none -screen none "$@"; echo "$name: $(($(date +%s)-t0)) s"' sh < "$jobs"
fi
"$PYTHON" ../../tools/field_figures.py .
