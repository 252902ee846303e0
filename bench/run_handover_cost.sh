#!/bin/sh
# The hand-over of broken bonds to contacts, before and after it became rank-local:
# the 1e6-node brittle indentation of run_large_indentation.sh (1000 x 1000
# nodes, w = 40 m, sea ice 0.4 MPa) with contacts (pair ice/contact, undamped, as the
# earlier deck had them), to d = DMAX, on 1 and 2 ranks, with this checkout's lmp_ice and
# with the one of commit OLD (default 1f9bfd5: the store edited the special lists after an
# MPI_Allgatherv of the handed-over bonds at every reneighbouring), built in a git worktree
# under $WORK. The two 1-rank runs go side by side (one core each), then the 2-rank runs
# one after the other. Prints wall time, timing sections, peak and broken bonds per run.
#
#   sh bench/run_handover_cost.sh            # about 35 min on 2 cores
#   DMAX=0.16 NX=500 NY=500 W=20 sh bench/run_handover_cost.sh
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
OLD=${OLD:-1f9bfd5}
NX=${NX:-1000}
NY=${NY:-1000}
W=${W:-40}
DMAX=${DMAX:-0.2}
WORK=${WORK:-$root/bench/work-handover}
MPIRUN=${MPIRUN:-mpirun --allow-run-as-root}
NEW=${LMP:-$root/build/lmp_ice}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$WORK"
WORK=$(cd "$WORK" && pwd)
if [ ! -x "$WORK/old/build/lmp_ice" ]; then
  [ -d "$WORK/old" ] || git -C "$root" worktree add --detach "$WORK/old" "$OLD"
  cmake -S "$WORK/old" -B "$WORK/old/build" > "$WORK/old-build.log"
  cmake --build "$WORK/old/build" -j2 --target lmp_ice >> "$WORK/old-build.log"
fi
OLDLMP=$WORK/old/build/lmp_ice
cd "$WORK"
common="-var nx $NX -var ny $NY -var w $W -var dmax $DMAX -var seed 4871 -var contacts yes"
run() {  # name np lmp deck extra...
  name=$1; np=$2; lmp=$3; deck=$4; shift 4
  if [ "$np" -gt 1 ]; then launch="$MPIRUN -np $np"; else launch=""; fi
  mkdir -p "$WORK/ompi-$name"
  ( cd "$(dirname "$deck")" && OMPI_MCA_orte_tmpdir_base="$WORK/ompi-$name" \
    /usr/bin/time -f "%e s wall, %M kB max resident" -o "$WORK/time.$name" \
    $launch "$lmp" -in "$deck" -log "$WORK/log.$name" -screen none -nocite \
      -var out "$WORK/$name.dat" $common "$@" )
}
report() {
  name=$1
  echo "== $name: $(cat "time.$name")"
  grep -E "^ICELATTICE indentation: peak|^Loop time" "log.$name"
  grep -E "^(Pair|Bond|Neigh|Comm|Modify|Other) +\|" "log.$name"
  tail -n 1 "$name.dat" | awk '{printf "at the end: d = %.4f m, %d broken bonds\n", $3, $6}'
}
olddeck=$WORK/old/examples/indentation/in.indentation
newdeck=$root/examples/indentation/in.indentation
newvars="-var erest 1.0 -var water no -var clear no -var budget no"
echo "run_handover_cost.sh: $NX x $NY nodes, w = $W m, d to $DMAX m; old $OLD, new $(git -C "$root" rev-parse --short HEAD); load average $(cut -d' ' -f1-3 /proc/loadavg)"
run old_np1 1 "$OLDLMP" "$olddeck" & p1=$!
run new_np1 1 "$NEW" "$newdeck" $newvars & p2=$!
wait $p1; wait $p2
run old_np2 2 "$OLDLMP" "$olddeck"
run new_np2 2 "$NEW" "$newdeck" $newvars
{
  for n in old_np1 new_np1 old_np2 new_np2; do report $n; done
  for v in old new; do
    awk -v v=$v '/^Loop time/ {t[FILENAME] = $4} END {
      t1 = t["log." v "_np1"]; t2 = t["log." v "_np2"]
      printf "%s: loop time 1 rank %.1f s, 2 ranks %.1f s, 2-rank efficiency %.3f\n", v, t1, t2, t1 / (2 * t2) }' \
      log.${v}_np1 log.${v}_np2
  done
} | tee handover_cost.txt
