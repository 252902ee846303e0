#!/usr/bin/python3
"""Bond-loop benchmark of IceLattice: bond ice/brittle and ice/viscoelastic against LAMMPS's harmonic.

Runs bench/in.bondbench (an intact 2-D triangular lattice, default 240 x 200 =
48,000 nodes, 144,000 bonds, 2000 steps) for

  harmonic          bond_style harmonic (built into LAMMPS; the baseline)
  brittle b=0       bond_style ice/brittle, dashpot off
  brittle b=2.8e4   bond_style ice/brittle, dashpot on (needs ghost velocities)
  softening b=0     bond_style ice/softening, Ft = 4e5 N, W = 200 J (elastic throughout)
  coulomb b=0       bond_style ice/coulomb, sea_ice.coulomb's strengths (elastic throughout;
                    with the node and patch stresses it reads)
  viscoelastic      bond_style ice/viscoelastic, k = 1e9, B = 19 MN s^(1/3) m^(-1/3), n = 3,
                    at its default tol (1e-6) and at each tol of --tols (default 1e-12 1e-9)

interleaved, --repeats times, all in this one invocation. For each run it takes
the Bond time of LAMMPS's timing breakdown ('Bond    |' line, avg column: the
mean over ranks of each rank's wall time in the bond style) and divides it by
the number of bonds (from create_bonds) and steps. It prints ns per bond per
step, minimum and median over the repeats, and the ratio to harmonic.
With --np N each run goes under `mpirun --allow-run-as-root -np N`; the figure
is then wall time per bond-step of the whole lattice (not per rank).

With --baseline OTHER_LMP every IceLattice case runs with that binary too (another build
of the package, say), interleaved with the first, and the table gets the ratio of each
case's time to the same case with the baseline binary.

Timings on small shared machines are bimodal: compare only ratios from one
invocation.

  /usr/bin/python3 bench/run_bond_bench.py [--np 2] [--lmp build/lmp_ice] [--baseline OTHER] [--repeats 5]
"""

import argparse
import os
import re
import shlex
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DECK = os.path.join(HERE, "in.bondbench")

BOND_LINE = re.compile(r"^Bond\s+\|\s*([0-9.eE+-]+)\s*\|\s*([0-9.eE+-]+)\s*\|\s*([0-9.eE+-]+)\s*\|",
                       re.M)
NBONDS = re.compile(r"Added\s+(\d+)\s+bonds,\s+new total\s*=\s*(\d+)")
LOOP = re.compile(r"^Loop time of\s+([0-9.eE+-]+)\s+on\s+(\d+)\s+procs\s+for\s+(\d+)\s+steps", re.M)


def find_lmp(path):
    for cand in (path, os.path.join(ROOT, path)):
        if os.path.isfile(cand) and os.access(cand, os.X_OK):
            return os.path.abspath(cand)
    sys.exit(f"run_bond_bench: no executable LAMMPS binary at '{path}' "
             f"(build it: cmake -S . -B build && cmake --build build -j2, or pass --lmp)")


def run_one(args, lmp, variables, workdir):
    cmd = []
    if args.np > 1:
        cmd += shlex.split(args.mpirun) + ["-np", str(args.np)]
    cmd += [lmp, "-in", DECK, "-log", "none", "-nocite"]
    for name, value in variables.items():
        cmd += ["-var", name, str(value)]
    proc = subprocess.run(cmd, cwd=workdir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          universal_newlines=True)
    out = proc.stdout
    if proc.returncode != 0:
        sys.exit(f"run_bond_bench: failed ({proc.returncode}): {' '.join(cmd)}\n" + out[-3000:])
    bond = BOND_LINE.search(out)
    nb = NBONDS.search(out)
    loop = LOOP.search(out)
    if not (bond and nb and loop):
        sys.exit(f"run_bond_bench: could not read Bond time / bond count / steps from the output of\n"
                 f"  {' '.join(cmd)}\n" + out[-3000:])
    t_bond = float(bond.group(2))    # avg over ranks
    nbonds = int(nb.group(2))
    nsteps = int(loop.group(3))
    return 1e9 * t_bond / (nbonds * nsteps), nbonds, nsteps


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--lmp", default="build/lmp_ice", help="LAMMPS binary (default build/lmp_ice, "
                    "relative to the current directory or the repository root)")
    ap.add_argument("--baseline", default=None, help="a second binary: every IceLattice case runs with it "
                    "too, and the table gives the ratio to it")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks (default 1: no mpirun)")
    ap.add_argument("--mpirun", default="mpirun --allow-run-as-root",
                    help="MPI launcher, without -np (default '%(default)s')")
    ap.add_argument("--repeats", "-n", type=int, default=5, help="repeats of each case (default 5)")
    ap.add_argument("--nx", type=int, default=240, help="nodes per row (default 240)")
    ap.add_argument("--ny", type=int, default=200, help="rows, even (default 200)")
    ap.add_argument("--steps", type=int, default=2000, help="MD steps per run (default 2000)")
    ap.add_argument("--tols", default="1e-12 1e-9",
                    help="further tol values of ice/viscoelastic to time (default '1e-12 1e-9'; '' for none)")
    ap.add_argument("--b", default="2.8e4", help="dashpot of the 'b on' case, N s/m (default 2.8e4)")
    args = ap.parse_args()
    if args.np < 1 or args.repeats < 1 or args.ny % 2:
        sys.exit("run_bond_bench: need --np >= 1, --repeats >= 1 and an even --ny")

    lmp = find_lmp(args.lmp)
    cases = [
        ("harmonic", {"style": "harmonic"}),
        ("ice/brittle b=0", {"style": "ice/brittle", "b": 0}),
        (f"ice/brittle b={args.b}", {"style": "ice/brittle", "b": args.b}),
        ("ice/softening b=0", {"style": "ice/softening", "b": 0}),
        ("ice/coulomb b=0", {"style": "ice/coulomb", "b": 0}),
        ("ice/viscoelastic B=1.9e7", {"style": "ice/viscoelastic", "b": 0}),
    ] + [(f"ice/viscoelastic tol {t}", {"style": "ice/viscoelastic", "b": 0, "tol": t})
         for t in args.tols.split()]
    binary = {name: lmp for name, _ in cases}
    if args.baseline:
        base = find_lmp(args.baseline)
        cases += [(name + " [baseline]", v) for name, v in cases if v["style"] not in ("harmonic", "ice/coulomb")]
        binary.update({name: base for name, _ in cases if name.endswith(" [baseline]")})
    common = {"nx": args.nx, "ny": args.ny, "steps": args.steps}
    times = {name: [] for name, _ in cases}
    nbonds = None
    print(f"# {lmp}" + (f" against the baseline {base}" if args.baseline else "") + f", {args.np} rank(s), {args.nx} x {args.ny} nodes, {args.steps} steps, "
          f"{args.repeats} repeats, interleaved", flush=True)
    with tempfile.TemporaryDirectory(prefix="bondbench-") as workdir:
        for rep in range(args.repeats):
            # rotate the order so that no case always runs first (or after the same one)
            order = cases[rep % len(cases):] + cases[:rep % len(cases)]
            for name, variables in order:
                ns, nb, _ = run_one(args, binary[name], dict(common, **variables), workdir)
                if nbonds is None:
                    nbonds = nb
                elif nb != nbonds:
                    sys.exit(f"run_bond_bench: bond count changed between runs ({nbonds} vs {nb})")
                times[name].append(ns)
                print(f"#   repeat {rep + 1}: {name:<36s} {ns:7.3f} ns/bond-step", flush=True)

    print(f"# {nbonds} bonds; Bond-section time per bond per step"
          + (" (wall, whole lattice)" if args.np > 1 else ""))
    label = "ns/bond-step" if args.np == 1 else "wall ns/bond-step"
    extra = f" {'/baseline(min)':>15s} {'/baseline(med)':>15s}" if args.baseline else ""
    print(f"{'style':<36s} {'min ' + label:>22s} {'median':>9s} {'ratio(min)':>11s} {'ratio(med)':>11s}" + extra)
    hmin = min(times["harmonic"])
    hmed = statistics.median(times["harmonic"])
    for name, _ in cases:
        tmin = min(times[name])
        tmed = statistics.median(times[name])
        line = f"{name:<36s} {tmin:22.3f} {tmed:9.3f} {tmin / hmin:11.3f} {tmed / hmed:11.3f}"
        bname = name + " [baseline]"
        if args.baseline and bname in times:
            line += f" {tmin / min(times[bname]):15.3f} {tmed / statistics.median(times[bname]):15.3f}"
        print(line)


if __name__ == "__main__":
    main()
