#!/usr/bin/python3
"""Is the paper's 0.11 m/s quasi-static? ("halving the velocity changes the
brittle peak stress by less than 5 %").

The peak of one lattice is chaotic (bench/speed_accuracy.py, study `floor`: a time step
longer by 1e-4 moves it by about 12 % RMS), so one pair of runs cannot show a 5 % effect.
This script runs the brittle indentation (examples/indentation/in.indentation through
bench/speed_accuracy.py's settings: sea ice, sigma_t = 0.4 MPa, the paper's l, dt, b) at
v = 0.11 and 0.055 m/s on N lattice seeds (the jitter), the two velocities of one seed one
after the other, and prints, over the seeds:
- the mean peak at each velocity and the relative change of the mean, with its standard
  error from the paired per-seed differences (delta method: the differences of the peaks
  over the mean of the reference) and the 95 % interval (+- 1.96 s.e.);
- the same for the displacement at the peak;
- how the interval narrows as seeds are added (after 25, 50, 100, ... seeds).

  /usr/bin/python3 bench/inertia.py                       # 400 seeds, 2 runs at once: 13.5 min on 2 cores
  /usr/bin/python3 bench/inertia.py --ramp 0.1 --seeds 200   # the drive ramped up over 0.1 s
  /usr/bin/python3 bench/inertia.py --v 0.055 --seeds 200    # 0.055 against 0.0275 m/s
  /usr/bin/python3 bench/inertia.py --seeds 20 --jobs 1   # fewer
  /usr/bin/python3 bench/inertia.py --no-run              # the table from <work>/runs.json

Options: --lmp (default build/lmp_ice), --work (default bench/work-inertia), --sigt (Pa),
--v (m/s: the faster velocity, default 0.11; the other is v/2), --ramp (s: the drive's
velocity ramp, default 0), --b (N s/m: the dashpot, default 2.8e4),
--dmax (m, default 0.15: every peak of the 0.4 MPa sheet is before 0.15 m), --first
(the first seed, default 1), --jitter (l: the lattice irregularity, default the deck's
0.15). The runs are kept in <work>/runs.json; a run already there is not repeated.
"""

import argparse
import json
import os
import statistics
import sys
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import speed_accuracy as sa  # noqa: E402


def run_key(seed, v, sigt, dmax, ramp, b, jitter=sa.JITTER_DECK):
    """how runs.json tells runs apart (dmax, ramp, jitter of runs stored without them: 0.2, 0, 0.15)"""
    return (seed, v, sigt, dmax, ramp, b, jitter)


def paired(runs, seeds, field, V_REF, V_HALF):
    """mean at each velocity, relative change of the mean and its standard error."""
    a = [runs[(s, V_REF)][field] for s in seeds]
    b = [runs[(s, V_HALF)][field] for s in seeds]
    d, se = sa.paired_change(a, b)
    return statistics.mean(a), statistics.mean(b), d, se


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lmp", default=os.path.join(sa.ROOT, "build", "lmp_ice"))
    ap.add_argument("--work", default=os.path.join(sa.HERE, "work-inertia"))
    ap.add_argument("--seeds", type=int, default=400)
    ap.add_argument("--first", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--sigt", type=float, default=sa.SIGT)
    ap.add_argument("--dmax", type=float, default=0.15)
    ap.add_argument("--ramp", type=float, default=0.0, help="velocity ramp-up time of the drive (s; default 0)")
    ap.add_argument("--v", type=float, default=sa.V_PAPER,
                    help="the faster velocity (m/s; default the paper's 0.11); the other is half of it")
    ap.add_argument("--b", type=float, default=sa.B_PAPER, help="dashpot constant (N s/m; default the paper's 2.8e4)")
    ap.add_argument("--jitter", type=float, default=sa.JITTER_DECK, help="lattice irregularity (l; default the deck's 0.15)")
    ap.add_argument("--no-run", action="store_true")
    a = ap.parse_args()
    V_REF, V_HALF = a.v, a.v / 2.0
    os.makedirs(os.path.join(a.work, "runs"), exist_ok=True)
    store = os.path.join(a.work, "runs.json")
    done = {}
    if os.path.exists(store):
        for r in json.load(open(store)):
            done[run_key(r["seed"], r["v"], r["sigt"], r.get("dmax", 0.2), r.get("ramp", 0.0), r["b"], r.get("jitter", sa.JITTER_DECK))] = r
    seeds = list(range(a.first, a.first + a.seeds))
    todo = [(s, v) for s in seeds for v in (V_REF, V_HALF) if run_key(s, v, a.sigt, a.dmax, a.ramp, a.b, a.jitter) not in done]
    if todo and not a.no_run:
        print(f"inertia.py: {len(todo)} runs ({a.jobs} at once), lmp {a.lmp}", flush=True)

        def one(sv):
            s, v = sv
            st = sa.setting(v=v, sigt=a.sigt, b=a.b)
            st["dmax"] = a.dmax              # part of the run's file name
            if a.ramp > 0:
                st.setdefault("extra", {})["ramp"] = a.ramp
            if a.jitter != sa.JITTER_DECK:
                st.setdefault("extra", {})["jitter"] = a.jitter
            r = sa.run_one(a.lmp, a.work, st, s)
            r["dmax"], r["ramp"], r["jitter"] = a.dmax, a.ramp, a.jitter
            return r
        with ThreadPoolExecutor(max_workers=a.jobs) as ex:
            for k, r in enumerate(ex.map(one, todo)):
                if r["failed"]:
                    sys.exit(f"inertia.py: run {r['key']} failed: {r['error']}")
                r.pop("curve", None)
                done[run_key(r["seed"], r["v"], r["sigt"], r["dmax"], r["ramp"], r["b"], r["jitter"])] = r
                if (k + 1) % 20 == 0 or k + 1 == len(todo):
                    json.dump(list(done.values()), open(store, "w"))
                    print(f"  {k + 1} of {len(todo)} runs", flush=True)
    runs = {(k[0], k[1]): r for k, r in done.items() if k[2:] == (a.sigt, a.dmax, a.ramp, a.b, a.jitter)}
    seeds = [s for s in seeds if (s, V_REF) in runs and (s, V_HALF) in runs]
    if len(seeds) < 2:
        sys.exit("inertia.py: fewer than 2 seeds with both runs")
    print(f"\nBrittle indentation, sigma_t = {a.sigt / 1e6:g} MPa, v = {V_REF:g} and {V_HALF:g} m/s, "
          f"b {a.b:g} N s/m, ramp {a.ramp:g} s, jitter {a.jitter:g} l, seeds {seeds[0]}-{seeds[-1]} ({len(seeds)}), lmp {a.lmp}\n")
    print(f"| seeds | mean peak at {V_REF:g} m/s (MPa) | at {V_HALF:g} m/s | change of the mean | s.e. | 95 % interval | displacement at the peak: change (s.e.) |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    ns = sorted({n for n in (10, 25, 50, 100, 150, 200, 300, 400) if n < len(seeds)} | {len(seeds)})
    for n in ns:
        ma, mb, d, se = paired(runs, seeds[:n], "peak", V_REF, V_HALF)
        _, _, dd, sed = paired(runs, seeds[:n], "dpeak", V_REF, V_HALF)
        print(f"| {n} | {ma / 1e6:.3f} | {mb / 1e6:.3f} | {100 * d:+.1f} % | {100 * se:.1f} % | "
              f"{100 * (d - 1.96 * se):+.1f} % .. {100 * (d + 1.96 * se):+.1f} % | {100 * dd:+.1f} % ({100 * sed:.1f} %) |")
    per = [(runs[(s, V_HALF)]["peak"] / runs[(s, V_REF)]["peak"] - 1.0) for s in seeds]
    wall = [runs[(s, V_HALF)]["wall"] / runs[(s, V_REF)]["wall"] for s in seeds]
    print(f"\nper seed: {min(per):+.0%} .. {max(per):+.0%}, {sum(p < 0 for p in per)} of {len(per)} lower at {V_HALF:g} m/s; "
          f"wall time {V_HALF:g} / {V_REF:g} m/s: median {statistics.median(wall):.2f}")
    ma, mb, d, se = paired(runs, seeds, "peak", V_REF, V_HALF)
    ok = abs(d) + 1.96 * se < 0.05
    print(f"|change| + 1.96 s.e. = {100 * (abs(d) + 1.96 * se):.1f} % {'<' if ok else '>='} 5 %: "
          f"{'halving v changes the mean peak by less than 5 % (95 %)' if ok else 'not resolved at 5 %'}")


if __name__ == "__main__":
    main()
