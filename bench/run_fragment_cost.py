#!/usr/bin/python3
"""Cost of compute ice/fragments and ice/fragment/atom per invocation, against the step time.

Runs two scenes, each as the plain deck and with one of the computes evaluated at every
step (fix ave/time 1 1 1 on it, into /dev/null), interleaved (the order rotates),
--repeats times, in this one invocation, with one binary:

  indentation  examples/indentation/in.indentation (brittle sea ice, 50 x 60 nodes, to
               --dmax, default 0.6 m: the sheet breaks into fragments and crushed nodes)
  ridge1       examples/ridge/in.ridge1 (804 nodes, keel rubble and consolidated layer, 12 s)

The computes do not change the run (the same states in every variant), so the
difference of the Loop times over the steps of the last run is the cost of one
invocation, averaged over the run (intact sheet to fragments). It prints, per scene,
the plain step time and, per compute, its cost per invocation (min and median over the
repeats) and that cost in steps: invoked every N steps, a compute adds (cost in steps) / N
to the run time.

Timings on small shared machines are bimodal: compare only ratios from one invocation.

  /usr/bin/python3 bench/run_fragment_cost.py [--repeats 3] [--dmax 0.6] [--lmp build/lmp_ice]
"""
import argparse
import os
import re
import statistics
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
LOOP = re.compile(r"^Loop time of\s+([0-9.eE+-]+)\s+on\s+(\d+)\s+procs\s+for\s+(\d+)\s+steps")
SCENES = {
    "indentation": ("examples/indentation", "in.indentation", "run             ${nsteps}"),
    "ridge1": ("examples/ridge", "in.ridge1", "run             $(round(v_tend/v_dt))"),
}
VARIANTS = {
    "plain": "",
    "ice/fragments": "compute zfrag all ice/fragments\nfix zfragout all ave/time 1 1 1 c_zfrag[1] file /dev/null\n",
    "ice/fragment/atom": "compute zfa all ice/fragment/atom\ncompute zfamax all reduce max c_zfa\n"
                         "fix zfaout all ave/time 1 1 1 c_zfamax file /dev/null\n",
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--dmax", type=float, default=0.6)
    ap.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp_ice"))
    a = ap.parse_args()
    names = list(VARIANTS)
    with tempfile.TemporaryDirectory() as tmp:
        for scene, (folder, deck, last_run) in SCENES.items():
            text = open(os.path.join(ROOT, folder, deck)).read()
            assert last_run in text, f"{deck}: no line '{last_run}'"
            head, tail = text.rsplit(last_run, 1)
            times, steps = {k: [] for k in names}, 0
            for r in range(a.repeats):
                for name in names[r % len(names):] + names[:r % len(names)]:
                    path = os.path.join(tmp, f"{scene}_{name.replace('/', '_')}.in")
                    with open(path, "w") as f:
                        f.write(head + VARIANTS[name] + last_run + tail)
                    cmd = [a.lmp, "-in", path, "-log", "none", "-echo", "none", "-var", "out", os.path.join(tmp, scene)]
                    if scene == "indentation":
                        cmd += ["-var", "dmax", str(a.dmax)]
                    else:
                        cmd += ["-var", "dumpdt", "0"]
                    out = subprocess.run(cmd, cwd=os.path.join(ROOT, folder), stdout=subprocess.PIPE,
                                         stderr=subprocess.STDOUT, text=True, check=True).stdout
                    m = [x for x in (LOOP.match(line) for line in out.splitlines()) if x][-1]
                    steps = int(m.group(3))
                    times[name].append(float(m.group(1)))
            plain_min, plain_med = min(times["plain"]), statistics.median(times["plain"])
            print(f"\n{scene}: {steps} steps, plain step time {plain_min / steps * 1e6:.1f} us (min), "
                  f"{plain_med / steps * 1e6:.1f} us (median); {a.repeats} repeats, {a.lmp}")
            print("| compute | cost per invocation, min (us) | median (us) | in steps (min / min) | "
                  "in steps (median / median) |")
            print("| --- | --- | --- | --- | --- |")
            for name in names[1:]:
                cmin = (min(times[name]) - plain_min) / steps
                cmed = (statistics.median(times[name]) - plain_med) / steps
                print(f"| {name} | {cmin * 1e6:.1f} | {cmed * 1e6:.1f} | {cmin / (plain_min / steps):.2f} | "
                      f"{cmed / (plain_med / steps):.2f} |")


if __name__ == "__main__":
    main()
