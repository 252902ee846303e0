#!/bin/sh
# A 1e6-node brittle plane indentation: examples/indentation/in.indentation
# with 1000 x 1000 nodes at l = 1 m (a sheet 1000 m wide and 866 m long) against a 40 m
# flat structure, sea ice 0.4 MPa, the paper's dt, b and v, run to an indentation of DMAX
# (default 0.4 m; the peak comes before it) on NP MPI ranks (default 2). Prints the peak,
# the wall time and the memory, and writes them to $WORK/large.txt.
#
#   DMAX=0.2 sh bench/run_large_indentation.sh        # to the peak: about 4 min on 2 cores
#   NP=1 DMAX=0.3 sh bench/run_large_indentation.sh
#
# Settings (environment): LMP (default build/lmp_ice), NP (2), NX (1000), NY (1000), W (40),
# DMAX (0.4), V (0.11), SEED (4871), WORK (bench/work-large), MPIRUN (mpirun --allow-run-as-root),
# RUN (no: only the figure from the data file there), FIG (default doc/figures/speed-large.png).
# Results: doc/performance.md ("A 1e6-node brittle indentation").
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
LMP=${LMP:-$root/build/lmp_ice}
NP=${NP:-2}
NX=${NX:-1000}
NY=${NY:-1000}
W=${W:-40}
DMAX=${DMAX:-0.4}
V=${V:-0.11}
SEED=${SEED:-4871}
WORK=${WORK:-$root/bench/work-large}
MPIRUN=${MPIRUN:-mpirun --allow-run-as-root}
mkdir -p "$WORK"
cd "$WORK"
name="large_nx${NX}_ny${NY}_w${W}_np${NP}"
echo "run_large_indentation.sh: $NX x $NY nodes, w = $W m, dmax = $DMAX m, v = $V m/s, $NP rank(s), $LMP; started $(date '+%F %T'), load average $(cut -d' ' -f1-3 /proc/loadavg)"
if [ "$NP" -gt 1 ]; then launch="$MPIRUN -np $NP"; else launch=""; fi
if [ "${RUN:-yes}" != no ]; then
t0=$(date +%s.%N)
/usr/bin/time -v -o "time.$name" $launch "$LMP" -in "$root/examples/indentation/in.indentation" \
    -log "log.$name" -screen none -nocite \
    -var material "$root/potentials/sea_ice.brittle" -var nx "$NX" -var ny "$NY" -var w "$W" \
    -var dmax "$DMAX" -var v "$V" -var seed "$SEED" -var out "$name.dat" \
    -var contacts no -var water no -var clear no -var budget no
t1=$(date +%s.%N)
{
  echo "# run_large_indentation.sh: $NX x $NY nodes, w = $W m, dmax = $DMAX m, v = $V m/s, seed $SEED, $NP rank(s), finished $(date '+%F %T')"
  grep "^ICELATTICE indentation: peak" "log.$name"
  grep -E "^Loop time|^Per MPI rank memory|^Bond  |^Modify|^Comm  |^Other" "log.$name"
  grep -E "Maximum resident set size|Elapsed \(wall clock\)" "time.$name"
  echo "wall time (s): $(echo "$t0 $t1" | awk '{printf "%.1f", $2 - $1}')"
  tail -n 1 "$name.dat" | awk '{printf "at the end: d = %.4f m, crack length per area %.5f 1/m, %d broken bonds\n", $3, $5, $6}'
} | tee large.txt
fi
# stress and crack length per area against displacement (FIG, default doc/figures/speed-large.png)
/usr/bin/python3 - "$name.dat" "${FIG:-$root/doc/figures/speed-large.png}" "$W" <<'PY'
import sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
a = np.loadtxt(sys.argv[1], comments="#")
fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
ax[0].plot(a[:, 2], a[:, 3] / 1e6, lw=0.8)
ax[0].set_ylabel("mean indentor stress (MPa)")
ax[1].plot(a[:, 2], a[:, 4], lw=0.8)
ax[1].set_ylabel("crack length per unit area (1/m)")
for x in ax:
    x.set_xlabel("displacement (m)")
    x.grid(alpha=0.3)
fig.suptitle("1000 x 1000 nodes, w = %s m, 0.4 MPa" % sys.argv[3])
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=90)
print("figure:", sys.argv[2])
PY
