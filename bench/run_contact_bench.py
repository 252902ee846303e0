#!/usr/bin/python3
"""Contact benchmark of IceLattice: pair_style ice/contact against LAMMPS's gran/hooke/history.

Runs bench/in.contactbench (a periodic 2-D rubble of unbonded disks of diameter 1 m,
default 200 x 200 = 40,000 disks at area fraction 0.55, random velocities of rms 1 m/s,
2000 steps; contacts form and break all the time) for

  ice/contact                pair_style ice/contact, atom_style atomic, fix nve (no rotation)
  gran/hooke/history         LAMMPS's pair_style gran/hooke/history (GRANULAR package; the
                             baseline), atom_style sphere, fix nve/sphere disc (rotating disks)
  gran/hooke/history norot   the same with fix nve: omega stays 0, as in ice/contact
                             (--no-norot leaves it out)

with the same positions, velocities and contact parameters (kn, C = meff gamma_n,
mu, kt; gamma_t = 0), interleaved, --repeats times, all in this one invocation. For
each run it takes the Pair line of LAMMPS's timing breakdown (avg column: the mean over
ranks) and the Loop time, and divides them by atoms x steps. It prints ns per atom-step,
minimum and median over the repeats, and the ratio to gran/hooke/history (nve/sphere) of
the same invocation; and the mean number of contacts per atom (compute coord/atom with
cutoff 1 m = the contact distance, sampled every 200 steps, mean over the samples after
step 0; a contact counts for both atoms) and the kinetic energy at the end, so that one
sees that the styles do the same work.

With --np N each run goes under `mpirun --allow-run-as-root -np N`; the figures are then
wall time per atom-step of the whole system (not per rank).

Timings on small shared machines are bimodal: compare only ratios from one invocation.

  /usr/bin/python3 bench/run_contact_bench.py [--np 2] [--lmp build/lmp_ice] [--repeats 5]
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
DECK = os.path.join(HERE, "in.contactbench")

PAIR_LINE = re.compile(r"^Pair\s+\|\s*([0-9.eE+-]+)\s*\|\s*([0-9.eE+-]+)\s*\|\s*([0-9.eE+-]+)\s*\|", re.M)
NEIGH_LINE = re.compile(r"^Neigh\s+\|\s*([0-9.eE+-]+)\s*\|\s*([0-9.eE+-]+)\s*\|\s*([0-9.eE+-]+)\s*\|", re.M)
LOOP = re.compile(r"^Loop time of\s+([0-9.eE+-]+)\s+on\s+(\d+)\s+procs\s+for\s+(\d+)\s+steps\s+with\s+(\d+)\s+atoms",
                  re.M)


def find_lmp(path):
    for cand in (path, os.path.join(ROOT, path)):
        if os.path.isfile(cand) and os.access(cand, os.X_OK):
            return os.path.abspath(cand)
    sys.exit(f"run_contact_bench: no executable LAMMPS binary at '{path}' "
             f"(build it: cmake -S . -B build && cmake --build build -j2, or pass --lmp)")


def thermo_rows(out):
    """(step, ke, nc) rows of the deck's thermo block"""
    rows, on = [], False
    for line in out.splitlines():
        w = line.split()
        if w[:3] == ["Step", "KinEng", "c_nc"]:
            on = True
            continue
        if on:
            try:
                rows.append((int(w[0]), float(w[1]), float(w[2])))
            except (ValueError, IndexError):
                on = False
    return rows


def run_one(args, lmp, variables, workdir):
    cmd = []
    if args.np > 1:
        cmd += shlex.split(args.mpirun) + ["-np", str(args.np)]
    cmd += [lmp, "-in", DECK, "-log", "none", "-nocite", "-echo", "none"]
    for name, value in variables.items():
        cmd += ["-var", name, str(value)]
    proc = subprocess.run(cmd, cwd=workdir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          universal_newlines=True)
    out = proc.stdout
    if proc.returncode != 0:
        sys.exit(f"run_contact_bench: failed ({proc.returncode}): {' '.join(cmd)}\n" + out[-3000:])
    pair, neigh, loop = PAIR_LINE.search(out), NEIGH_LINE.search(out), LOOP.search(out)
    rows = thermo_rows(out)
    if not (pair and neigh and loop and rows):
        sys.exit(f"run_contact_bench: could not read Pair / Loop time / contacts from the output of\n"
                 f"  {' '.join(cmd)}\n" + out[-3000:])
    natoms, nsteps = int(loop.group(4)), int(loop.group(3))
    per = 1e9 / (natoms * nsteps)
    samples = [nc for step, _, nc in rows if step > 0]
    return {"pair": float(pair.group(2)) * per, "neigh": float(neigh.group(2)) * per,
            "loop": float(loop.group(1)) * per, "natoms": natoms, "nsteps": nsteps,
            "contacts": statistics.mean(samples) if samples else 0.0, "ke0": rows[0][1], "ke": rows[-1][1]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--lmp", default="build/lmp_ice", help="LAMMPS binary with IceLattice and GRANULAR "
                    "(default build/lmp_ice, relative to the current directory or the repository root)")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks (default 1: no mpirun)")
    ap.add_argument("--mpirun", default="mpirun --allow-run-as-root",
                    help="MPI launcher, without -np (default '%(default)s')")
    ap.add_argument("--repeats", "-n", type=int, default=5, help="repeats of each case (default 5)")
    ap.add_argument("--nx", type=int, default=200, help="disks per row (default 200)")
    ap.add_argument("--ny", type=int, default=200, help="rows (default 200)")
    ap.add_argument("--steps", type=int, default=2000, help="MD steps per run (default 2000)")
    ap.add_argument("--atom-style", default="atomic", choices=("atomic", "bond"),
                    help="atom style of the ice/contact runs (default atomic)")
    ap.add_argument("--no-norot", action="store_true",
                    help="leave out gran/hooke/history with fix nve (no rotation)")
    args = ap.parse_args()
    if args.np < 1 or args.repeats < 1 or args.nx < 2 or args.ny < 2 or args.steps < 400:
        sys.exit("run_contact_bench: need --np >= 1, --repeats >= 1, --nx, --ny >= 2, --steps >= 400")

    lmp = find_lmp(args.lmp)
    base = "gran/hooke/history"
    cases = [
        ("ice/contact", {"style": "ice/contact", "atomstyle": args.atom_style}),
        (base, {"style": "gran/hooke/history", "gintegrate": "nve/sphere"}),
    ]
    if not args.no_norot:
        cases.append((base + " norot", {"style": "gran/hooke/history", "gintegrate": "nve"}))
    common = {"nx": args.nx, "ny": args.ny, "steps": args.steps}
    res = {name: [] for name, _ in cases}
    print(f"# {lmp}, {args.np} rank(s), {args.nx} x {args.ny} disks, {args.steps} steps, "
          f"{args.repeats} repeats, interleaved", flush=True)
    with tempfile.TemporaryDirectory(prefix="contactbench-") as workdir:
        for rep in range(args.repeats):
            # rotate the order so that no case always runs first (or after the same one)
            order = cases[rep % len(cases):] + cases[:rep % len(cases)]
            for name, variables in order:
                r = run_one(args, lmp, dict(common, **variables), workdir)
                res[name].append(r)
                print(f"#   repeat {rep + 1}: {name:<25s} Pair {r['pair']:7.2f}  Loop {r['loop']:7.2f} "
                      f"ns/atom-step, contacts/atom {r['contacts']:.4f}", flush=True)

    natoms, nsteps = res[base][0]["natoms"], res[base][0]["nsteps"]
    wall = " (wall, whole system)" if args.np > 1 else ""
    print(f"# {natoms} disks, {nsteps} steps; time per atom per step{wall}, ns; "
          f"ratio = to {base} (nve/sphere) of this invocation")
    print(f"{'style':<26s} {'section':<6s} {'min':>8s} {'median':>8s} {'ratio(min)':>11s} {'ratio(med)':>11s}")
    for section in ("pair", "neigh", "loop"):
        bmin = min(r[section] for r in res[base])
        bmed = statistics.median(r[section] for r in res[base])
        for name, _ in cases:
            vals = [r[section] for r in res[name]]
            tmin, tmed = min(vals), statistics.median(vals)
            print(f"{name:<26s} {section.capitalize():<6s} {tmin:8.2f} {tmed:8.2f} "
                  f"{tmin / bmin:11.3f} {tmed / bmed:11.3f}")
    print("# the same work: mean contacts per atom over the run (samples every 200 steps), "
          "kinetic energy at the start and the end (J)")
    print(f"{'style':<26s} {'contacts/atom':>14s} {'KE start':>14s} {'KE end':>14s}")
    for name, _ in cases:
        r = res[name][0]
        same = all(abs(x["contacts"] - r["contacts"]) < 1e-12 and x["ke"] == r["ke"] for x in res[name])
        print(f"{name:<26s} {r['contacts']:14.4f} {r['ke0']:14.6g} {r['ke']:14.6g}"
              + ("" if same else "   (differs between repeats)"))


if __name__ == "__main__":
    main()
