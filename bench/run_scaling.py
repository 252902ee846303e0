#!/usr/bin/python3
"""Scale and cost benchmark of IceLattice.

One invocation measures, each case interleaved with its baseline and repeated
(--repeats, default 3; minimum and median reported):

 1. styles x sizes (1 rank, lmp_ice = Debian's LAMMPS 29 Sep 2021 + IceLattice):
    bench/in.bondbench (intact periodic triangular lattice, small random velocities,
    fix nve) on 100 x 100 = 1e4, 316 x 316 = 1e5 and 1000 x 1000 = 1e6 nodes (3 bonds
    per node), the same nodes x steps per run (--nodesteps, default 1e8), with
      harmonic            bond_style harmonic (LAMMPS; the baseline)
      harmonic/break      harmonic + fix bond/break every step (MC package)
      quartic             bond_style quartic (breakable; WCA lj/cut below the spacing,
                          special_bonds 1 1 1 as the style requires)
      ice/brittle b=0     dashpot off (its templated branch without the dashpot)
      ice/brittle b=2.8e4 dashpot on (the paper's b)
      ice/viscoelastic    B = 1.9e7, n = 3
    Bond-section ns per bond-step (LAMMPS's timing breakdown, avg over ranks), loop
    ns per node-step and node-steps per second (the whole step: bonds, fix nve,
    enforce2d, communication, fix bond/break's own work, quartic's pair), ratios to
    harmonic of the same size and repeat; cost per node-step at 1e6 against 1e4.
 2. memory: max RSS (/usr/bin/time) of each style at the largest size minus that of a
    10 x 10 run of the same style, per node; and LAMMPS's "Per MPI rank memory" / node.
 3. parallel efficiency at the largest size: 1 against 2 MPI ranks
    (mpirun --allow-run-as-root -np 2), T1 / (2 T2) of the loop time; and the machine's
    ceiling for it: two independent 1-rank runs at once (no communication), T1 / T1(two
    at once) (the slower of the two), and the efficiency divided by that ceiling.
 4. LAMMPS 4 Feb 2025 (tools/build-lammps2025.sh; BPM package): bond_style bpm/spring
    (smooth yes, its default, and smooth no) against harmonic in that binary, both with
    newton bond off (bpm/spring requires it), and ice/brittle loaded as a plugin
    (--plugin2025, built from this repository against that LAMMPS) when it exists.
 5. "model only what a scene requires": the example decks (examples/indentation,
    examples/uniaxial) with each feature on and off, loop ns per node-step relative to
    the paper's indentation.

Prints Markdown tables, writes them to <work>/scaling.md, the raw runs to
<work>/scaling.json, the figure doc/figures/speed-scaling.png.

  /usr/bin/python3 bench/run_scaling.py            # everything (about 10 min on 2 cores)
  /usr/bin/python3 bench/run_scaling.py --quick    # 1e4 and 1e5 only, 1 repeat, short runs (about 1-2 min)

Timings on small shared machines are bimodal (runs can fall ~1.5x apart at random):
compare ratios from one invocation only. Standard library only, except the figure
(matplotlib; skipped when missing).
"""

import argparse
import json
import math
import os
import re
import shlex
import statistics
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DECK = os.path.join(HERE, "in.bondbench")
IND = os.path.join(ROOT, "examples", "indentation", "in.indentation")
UNI = os.path.join(ROOT, "examples", "uniaxial", "in.uniaxial")
POT = os.path.join(ROOT, "potentials")

SECTION = re.compile(r"^(Pair|Bond|Neigh|Comm|Output|Modify|Other)\s+\|\s*([0-9.eE+-]*)\s*\|\s*([0-9.eE+-]+)\s*\|", re.M)
NBONDS = re.compile(r"Added\s+(\d+)\s+bonds,\s+new total\s*=\s*(\d+)")
LOOP = re.compile(r"^Loop time of\s+([0-9.eE+-]+)\s+on\s+(\d+)\s+procs\s+for\s+(\d+)\s+steps\s+with\s+(\d+)\s+atoms", re.M)
MEM = re.compile(r"Per MPI rank memory allocation \(min/avg/max\) = (\S+) \| (\S+) \| (\S+) Mbytes")
RSS = re.compile(r"MAXRSS (\d+)")

STYLES = [
    ("harmonic", {"style": "harmonic"}),
    ("harmonic/break", {"style": "harmonic/break"}),
    ("quartic", {"style": "quartic"}),
    ("ice/brittle b=0", {"style": "ice/brittle", "b": 0}),
    ("ice/brittle b=2.8e4", {"style": "ice/brittle", "b": 2.8e4}),
    ("ice/viscoelastic", {"style": "ice/viscoelastic", "b": 0}),
]


def run(cmd, cwd, env=None):
    """run a LAMMPS command line under /usr/bin/time; parsed timings."""
    with tempfile.NamedTemporaryFile(prefix="rss-", suffix=".txt", delete=False) as tf:
        rssfile = tf.name
    full = ["/usr/bin/time", "-f", "MAXRSS %M", "-o", rssfile] + cmd
    t0 = time.perf_counter()
    proc = subprocess.run(full, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          universal_newlines=True, env=env)
    wall = time.perf_counter() - t0
    out = proc.stdout
    rss = RSS.search(open(rssfile).read())
    os.unlink(rssfile)
    if proc.returncode != 0:
        sys.exit("run_scaling.py: failed (%d): %s\n%s" % (proc.returncode, " ".join(cmd), out[-3000:]))
    loops = LOOP.findall(out)
    if not loops:
        sys.exit("run_scaling.py: no loop time in the output of %s\n%s" % (" ".join(cmd), out[-3000:]))
    r = {"wall": wall, "rss_kb": int(rss.group(1)) if rss else None,
         "loop": sum(float(x[0]) for x in loops), "np": int(loops[0][1]),
         "nodesteps": sum(int(x[2]) * int(x[3]) for x in loops),
         "steps": sum(int(x[2]) for x in loops), "nodes": int(loops[-1][3])}
    sec = {}
    for name, _, avg in SECTION.findall(out):
        sec[name] = sec.get(name, 0.0) + float(avg)
    r["sec"] = sec
    nb = NBONDS.findall(out)
    r["nbonds"] = int(nb[-1][1]) if nb else None
    mem = MEM.findall(out)
    r["mem_mb"] = max(float(m[2]) for m in mem) if mem else None
    return r


class Bench:
    def __init__(self, args):
        self.args = args
        self.lmp = os.path.abspath(args.lmp if os.path.isabs(args.lmp) or os.path.exists(args.lmp)
                                   else os.path.join(ROOT, args.lmp))
        self.work = tempfile.mkdtemp(prefix="scaling-")
        self.runs = []

    def cmd(self, lmp, np_, deck, variables, pre=None):
        c = []
        if np_ > 1:
            c += shlex.split(self.args.mpirun) + ["-np", str(np_)]
        c += [lmp, "-in", deck, "-log", "none", "-nocite"]   # the timing breakdown comes on the screen
        for k, v in variables.items():
            c += ["-var", k, str(v)]
        return c

    def bond(self, label, variables, nx, ny, steps, np_=1, binary="2021", tag=""):
        v = dict(variables, nx=nx, ny=ny, steps=steps)
        env = None
        deck = DECK
        lmp = self.lmp
        if binary == "2025":
            lmp = os.path.join(self.args.lammps2025, "lmp")
            env = dict(os.environ, LD_LIBRARY_PATH=self.args.lammps2025 + ":" + os.environ.get("LD_LIBRARY_PATH", ""))
            if variables.get("style", "").startswith("ice/"):
                deck = os.path.join(self.work, "plugin2025.in")
                with open(deck, "w") as f:
                    f.write("plugin load %s\ninclude %s\n" % (self.args.plugin2025, DECK))
        r = run(self.cmd(lmp, np_, deck, v), self.work, env)
        r.update(kind="bond", label=label, nx=nx, ny=ny, binary=binary, tag=tag, vars=v)
        self.runs.append(r)
        return r


def ns_bond(r):
    return 1e9 * r["sec"].get("Bond", float("nan")) / (r["nbonds"] * r["steps"])


def ns_node(r):
    return 1e9 * r["loop"] / r["nodesteps"]


def mm(xs):
    return (min(xs), statistics.median(xs)) if xs else (float("nan"), float("nan"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--lmp", default="build/lmp_ice")
    ap.add_argument("--lammps2025", default=os.path.expanduser("~/.cache/icelattice/lammps-2025-build"),
                    help="build directory of LAMMPS 4 Feb 2025 (tools/build-lammps2025.sh); '' = skip")
    ap.add_argument("--plugin2025", default=os.path.join(ROOT, "build-bench-2025", "icelatticeplugin.so"),
                    help="IceLattice plugin built against that LAMMPS (skipped when missing)")
    ap.add_argument("--mpirun", default="mpirun --allow-run-as-root")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--sizes", default="100x100,316x316,1000x1000")
    ap.add_argument("--nodesteps", type=float, default=1e8, help="nodes x steps per run (default 1e8)")
    ap.add_argument("--size2025", default="316x316")
    ap.add_argument("--parts", default="styles,memory,parallel,bpm,scene")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--work", default=os.path.join(HERE, "work-scaling"))
    ap.add_argument("--figdir", default=os.path.join(ROOT, "doc", "figures"))
    ap.add_argument("--breakdown", metavar="JSON", help="only print the section breakdown of a scaling.json")
    args = ap.parse_args()
    if args.breakdown:
        breakdown(json.load(open(args.breakdown)), print)
        return
    if args.quick:
        args.sizes, args.repeats, args.nodesteps, args.size2025 = "100x100,316x316", 1, 1e7, "100x100"
        if args.work == os.path.join(HERE, "work-scaling"):
            args.work = os.path.join(HERE, "work-scaling-quick")
            args.figdir = args.work
    os.makedirs(args.work, exist_ok=True)
    parts = args.parts.split(",")
    sizes = [tuple(int(x) for x in s.split("x")) for s in args.sizes.split(",")]
    B = Bench(args)
    if not os.path.isfile(B.lmp):
        sys.exit("run_scaling.py: no LAMMPS binary at %s" % B.lmp)
    lines = []

    def p(s=""):
        print(s, flush=True)
        lines.append(s)

    t0 = time.perf_counter()
    p("# run_scaling.py %s: %s, %d repeats, sizes %s, %.3g nodes x steps per run; started %s (load average %s)" % (
        " ".join(sys.argv[1:]), B.lmp, args.repeats, args.sizes, args.nodesteps,
        time.strftime("%Y-%m-%d %H:%M:%S"), " ".join(open("/proc/loadavg").read().split()[:3])))

    def steps_for(nx, ny):
        return max(10, int(round(args.nodesteps / (nx * ny))))

    # 1. styles x sizes, 1 rank
    res = {}
    if "styles" in parts:
        for rep in range(args.repeats):
            for (nx, ny) in sizes:
                k = rep % len(STYLES)
                order = STYLES[k:] + STYLES[:k]
                for label, v in order:
                    r = B.bond(label, v, nx, ny, steps_for(nx, ny), tag="styles")
                    res.setdefault((nx, ny, label), []).append(r)
                    print("#   rep %d %4dx%-4d %-20s bond %7.3f ns/bond-step, loop %7.2f ns/node-step, rss %d MB" % (
                        rep + 1, nx, ny, label, ns_bond(r), ns_node(r), (r["rss_kb"] or 0) // 1024), flush=True)
        p("")
        p("### 1. Cost per bond-step and per node-step, 1 rank (%s)" % os.path.basename(B.lmp))
        p("")
        p("| nodes | bonds | style | Bond ns/bond-step min (median) | ratio to harmonic min (median) | loop ns/node-step min (median) | loop ratio to harmonic | node-steps/s (min time) |")
        p("| --- | --- | --- | --- | --- | --- | --- | --- |")
        for (nx, ny) in sizes:
            h = res[(nx, ny, "harmonic")]
            hb, hl = mm([ns_bond(r) for r in h]), mm([ns_node(r) for r in h])
            for label, _ in STYLES:
                rs = res[(nx, ny, label)]
                b_, l_ = mm([ns_bond(r) for r in rs]), mm([ns_node(r) for r in rs])
                p("| %d | %d | %s | %.3f (%.3f) | %.3f (%.3f) | %.2f (%.2f) | %.3f (%.3f) | %.3g |" % (
                    nx * ny, rs[0]["nbonds"], label, b_[0], b_[1], b_[0] / hb[0], b_[1] / hb[1],
                    l_[0], l_[1], l_[0] / hl[0], l_[1] / hl[1], 1e9 / l_[0]))
        if len(sizes) > 1:
            s0, s1 = sizes[0], sizes[-1]
            p("")
            p("Cost per node-step at %d nodes relative to %d nodes (loop time, min (median) over the repeats; target: within 20 %%):" % (
                s1[0] * s1[1], s0[0] * s0[1]))
            p("")
            p("| style | loop ns/node-step %d | loop ns/node-step %d | ratio | Bond ns/bond-step ratio |" % (s0[0] * s0[1], s1[0] * s1[1]))
            p("| --- | --- | --- | --- | --- |")
            for label, _ in STYLES:
                a, b = mm([ns_node(r) for r in res[(s0[0], s0[1], label)]]), mm([ns_node(r) for r in res[(s1[0], s1[1], label)]])
                ab, bb = mm([ns_bond(r) for r in res[(s0[0], s0[1], label)]]), mm([ns_bond(r) for r in res[(s1[0], s1[1], label)]])
                p("| %s | %.2f (%.2f) | %.2f (%.2f) | %.3f (%.3f) | %.3f (%.3f) |" % (
                    label, a[0], a[1], b[0], b[1], b[0] / a[0], b[1] / a[1], bb[0] / ab[0], bb[1] / ab[1]))

        breakdown(B.runs, p)

    # 2. memory
    if "memory" in parts and "styles" in parts:
        nx, ny = sizes[-1]
        p("")
        p("### 2. Memory per node (%d nodes, 1 rank)" % (nx * ny))
        p("")
        p("| style | max RSS (MB) | max RSS of a 10 x 10 run (MB) | (RSS - tiny) / node (bytes) | LAMMPS 'Per MPI rank memory' / node (bytes) |")
        p("| --- | --- | --- | --- | --- |")
        for label, v in STYLES:
            tiny = B.bond(label, v, 10, 10, 10, tag="memory")
            big = min(r["rss_kb"] for r in res[(nx, ny, label)])
            mem = min(r["mem_mb"] for r in res[(nx, ny, label)])
            p("| %s | %.1f | %.1f | %.0f | %.0f |" % (label, big / 1024, tiny["rss_kb"] / 1024,
                                                    (big - tiny["rss_kb"]) * 1024 / (nx * ny - 100),
                                                    mem * 1024 * 1024 / (nx * ny)))

    # 3. parallel efficiency
    if "parallel" in parts:
        nx, ny = sizes[-1]
        par = {}
        pstyles = [s for s in STYLES if s[0] in ("harmonic", "ice/brittle b=0", "ice/brittle b=2.8e4", "ice/viscoelastic")]
        for rep in range(args.repeats):
            for label, v in (pstyles if rep % 2 == 0 else pstyles[::-1]):
                for np_ in ((1, 2, "pair") if rep % 2 == 0 else ("pair", 2, 1)):
                    if np_ == "pair":
                        # the machine's ceiling: two independent 1-rank runs at once (no
                        # communication at all; what the shared caches and memory allow)
                        with ThreadPoolExecutor(max_workers=2) as ex:
                            two = list(ex.map(lambda _: B.bond(label, v, nx, ny, steps_for(nx, ny), tag="pair"), (0, 1)))
                        r = dict(two[0], loop=max(x["loop"] for x in two))
                    else:
                        r = B.bond(label, v, nx, ny, steps_for(nx, ny), np_=np_, tag="parallel")
                    par.setdefault((label, np_), []).append(r)
                    print("#   rep %d np %s %-20s loop %.3f s, bond %.3f s" % (rep + 1, np_, label, r["loop"], r["sec"].get("Bond", 0)), flush=True)
        p("")
        p("### 3. Parallel efficiency, %d nodes, 1 vs 2 MPI ranks (target >= 85 %%)" % (nx * ny))
        p("")
        p("| style | loop 1 rank (s) min (median) | loop 2 ranks (s) min (median) | efficiency T1/(2 T2) min-based (median-based) | Bond section efficiency | two 1-rank runs at once: loop (s) min (median) | ceiling T1/T1(two at once) min (median) | efficiency / ceiling min (median) | max RSS per rank, 2 ranks (MB) |")
        p("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
        for label, _ in pstyles:
            a, b, c = par[(label, 1)], par[(label, 2)], par[(label, "pair")]
            t1, t2, tc = mm([r["loop"] for r in a]), mm([r["loop"] for r in b]), mm([r["loop"] for r in c])
            b1, b2 = mm([r["sec"]["Bond"] for r in a]), mm([r["sec"]["Bond"] for r in b])
            e, em = t1[0] / (2 * t2[0]), t1[1] / (2 * t2[1])
            cl, clm = t1[0] / tc[0], t1[1] / tc[1]
            p("| %s | %.3f (%.3f) | %.3f (%.3f) | %.1f %% (%.1f %%) | %.1f %% | %.3f (%.3f) | %.1f %% (%.1f %%) | %.1f %% (%.1f %%) | %.0f |" % (
                label, t1[0], t1[1], t2[0], t2[1], 100 * e, 100 * em,
                100 * b1[0] / (2 * b2[0]), tc[0], tc[1], 100 * cl, 100 * clm, 100 * e / cl, 100 * em / clm,
                min(r["rss_kb"] for r in b) / 1024))

    # 4. LAMMPS 2025: bpm/spring
    if "bpm" in parts and args.lammps2025:
        if not os.path.exists(os.path.join(args.lammps2025, "lmp")):
            p("")
            p("### 4. skipped: no %s/lmp (sh tools/build-lammps2025.sh)" % args.lammps2025)
        else:
            nx, ny = [int(x) for x in args.size2025.split("x")]
            cases = [("harmonic (newton bond off)", {"style": "harmonic", "newton": "off"}),
                     ("bpm/spring smooth yes (default), gamma=2.8e4", {"style": "bpm/spring", "b": 2.8e4, "newton": "off"}),
                     ("bpm/spring smooth no, gamma=2.8e4", {"style": "bpm/spring", "b": 2.8e4, "newton": "off", "bpmsmooth": "no"}),
                     ("harmonic (newton bond on)", {"style": "harmonic", "newton": "on"})]
            if os.path.exists(args.plugin2025):
                cases += [("ice/brittle b=2.8e4 (plugin, newton bond off)", {"style": "ice/brittle", "b": 2.8e4, "newton": "off"}),
                          ("ice/brittle b=2.8e4 (plugin, newton bond on)", {"style": "ice/brittle", "b": 2.8e4, "newton": "on"})]
            bp = {}
            for rep in range(args.repeats):
                k = rep % len(cases)
                for label, v in cases[k:] + cases[:k]:
                    r = B.bond(label, v, nx, ny, steps_for(nx, ny), binary="2025", tag="bpm")
                    bp.setdefault(label, []).append(r)
                    print("#   rep %d 2025 %-48s bond %7.3f ns/bond-step" % (rep + 1, label, ns_bond(r)), flush=True)
            p("")
            p("### 4. LAMMPS 4 Feb 2025 (%s), %d nodes, 1 rank" % (args.lammps2025, nx * ny))
            p("")
            p("| style | Bond ns/bond-step min (median) | ratio to harmonic (newton bond off) min (median) | loop ns/node-step min (median) | loop ratio |")
            p("| --- | --- | --- | --- | --- |")
            h = bp[cases[0][0]]
            hb, hl = mm([ns_bond(r) for r in h]), mm([ns_node(r) for r in h])
            for label, _ in cases:
                b_, l_ = mm([ns_bond(r) for r in bp[label]]), mm([ns_node(r) for r in bp[label]])
                p("| %s | %.3f (%.3f) | %.3f (%.3f) | %.2f (%.2f) | %.3f (%.3f) |" % (
                    label, b_[0], b_[1], b_[0] / hb[0], b_[1] / hb[1], l_[0], l_[1], l_[0] / hl[0], l_[1] / hl[1]))

    # 5. scenes
    if "scene" in parts:
        matdir = os.path.join(B.work, "mat")
        os.makedirs(matdir, exist_ok=True)
        b0 = os.path.join(matdir, "sea_ice_b0.brittle")
        with open(b0, "w") as f:
            f.write(re.sub(r"(?m)^variable ice_bh .*$", "variable ice_bh   equal 0.0",
                           open(os.path.join(POT, "sea_ice.brittle")).read()))
        dmax = "0.05" if args.quick else "0.2"
        ind = {"material": os.path.join(POT, "sea_ice.brittle"), "dmax": dmax, "out": "ind.dat",
               "contacts": "no", "water": "no", "clear": "no", "budget": "no"}    # the paper's scene
        uni = {"material": os.path.join(POT, "sea_ice.brittle"), "out": "uni.dat"}
        scenes = [
            ("indentation, paper (ice/brittle b=2.8e4, indentor no friction, ice/drive, ice/cracks every 10 steps)", IND, ind),
            ("indentation, b = 0 (dashpot branch off)", IND, dict(ind, material=b0)),
            ("indentation, indentor friction mu = 0.3", IND, dict(ind, mu=0.3)),
            ("indentation, output and ice/cracks every step", IND, dict(ind, outevery=1)),
            ("indentation, output and ice/cracks every 100 steps", IND, dict(ind, outevery=100)),
            ("indentation, ice/viscoelastic (sea_ice.viscoelastic)", IND, dict(ind, material=os.path.join(POT, "sea_ice.viscoelastic"))),
            ("uniaxial, brittle, no fracture (in.uniaxial defaults)", UNI, uni),
            ("uniaxial, brittle, energy balance on (compute ice/energy tallies)", UNI, dict(uni, energy="yes")),
        ]
        sc = {}
        for rep in range(args.repeats):
            k = rep % len(scenes)
            for label, deck, v in scenes[k:] + scenes[:k]:
                d = os.path.join(B.work, "scene")
                os.makedirs(d, exist_ok=True)
                cmd = [B.lmp, "-in", deck, "-log", "none", "-nocite"]
                for kk, vv in v.items():
                    cmd += ["-var", kk, str(vv)]
                r = run(cmd, d)
                r.update(kind="scene", label=label)
                B.runs.append(r)
                sc.setdefault(label, []).append(r)
                print("#   rep %d scene %-70s %.2f ns/node-step" % (rep + 1, label[:70], ns_node(r)), flush=True)
        p("")
        p("### 5. Model only what a scene requires (1 rank; indentation: 3000 nodes to d = %s m; uniaxial: 3000 nodes, load and hold)" % dmax)
        p("")
        p("| scene | node-steps | loop ns/node-step min (median) | relative to the paper's indentation min (median) | Bond share of the loop | Modify share |")
        p("| --- | --- | --- | --- | --- | --- |")
        ref = mm([ns_node(r) for r in sc[scenes[0][0]]])
        for label, _, _ in scenes:
            rs = sc[label]
            l_ = mm([ns_node(r) for r in rs])
            r0 = min(rs, key=ns_node)
            p("| %s | %.3g | %.2f (%.2f) | %.3f (%.3f) | %.0f %% | %.0f %% |" % (
                label, r0["nodesteps"], l_[0], l_[1], l_[0] / ref[0], l_[1] / ref[1],
                100 * r0["sec"].get("Bond", 0) / r0["loop"], 100 * r0["sec"].get("Modify", 0) / r0["loop"]))

    total = time.perf_counter() - t0
    p("")
    p("run_scaling.py: %.0f s in all; finished %s (load average %s)" % (
        total, time.strftime("%Y-%m-%d %H:%M:%S"), " ".join(open("/proc/loadavg").read().split()[:3])))
    with open(os.path.join(args.work, "scaling.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(args.work, "scaling.json"), "w") as f:
        json.dump(B.runs, f)
    if "styles" in parts:
        try:
            figure(res, sizes, args.figdir)
        except ImportError:
            print("# no matplotlib: no figure")


def breakdown(runs, p):
    """loop time per node-step by section of LAMMPS's timing breakdown, per style and size
    (the repeat with the smallest loop time)."""
    styles = [l for l, _ in STYLES]
    sizes = sorted({(r["nx"], r["ny"]) for r in runs if r.get("tag") == "styles"}, key=lambda x: x[0] * x[1])
    p("")
    p("Where the time goes: ns per node-step by section (Bond, Modify = fix nve + enforce2d "
      "(+ fix bond/break), Comm, Neigh, Pair, Other), the repeat with the smallest loop time:")
    p("")
    p("| nodes | style | loop | Bond | Modify | Comm | Neigh | Pair | Other |")
    p("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for (nx, ny) in sizes:
        for label in styles:
            rs = [r for r in runs if r.get("tag") == "styles" and r["label"] == label and (r["nx"], r["ny"]) == (nx, ny)]
            if not rs:
                continue
            r = min(rs, key=lambda r: r["loop"])
            ns = 1e9 / r["nodesteps"]
            p("| %d | %s | %.2f | %s |" % (nx * ny, label, r["loop"] * ns, " | ".join(
                "%.2f" % (r["sec"].get(k, 0.0) * ns) for k in ("Bond", "Modify", "Comm", "Neigh", "Pair", "Other"))))


def figure(res, sizes, figdir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(figdir, exist_ok=True)
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    n = [nx * ny for nx, ny in sizes]
    for label, _ in STYLES:
        ax[0].plot(n, [min(ns_node(r) for r in res[(nx, ny, label)]) for nx, ny in sizes], "o-", label=label)
        ax[1].plot(n, [min(ns_bond(r) for r in res[(nx, ny, label)]) /
                       min(ns_bond(r) for r in res[(nx, ny, "harmonic")]) for nx, ny in sizes], "o-", label=label)
    ax[0].set_xscale("log")
    ax[0].set_yscale("log")
    ax[0].set_xlabel("nodes")
    ax[0].set_ylabel("loop time per node-step (ns), min over repeats")
    ax[0].set_title("whole step, 1 rank")
    ax[1].set_xscale("log")
    ax[1].axhline(1.15, color="k", ls=":", lw=0.8)
    ax[1].axhline(1.6, color="k", ls="--", lw=0.8)
    ax[1].set_xlabel("nodes")
    ax[1].set_ylabel("Bond time / harmonic's")
    ax[1].set_title("bond style cost relative to harmonic (targets 1.15, 1.6)")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    fig.tight_layout()
    path = os.path.join(figdir, "speed-scaling.png")
    fig.savefig(path, dpi=90)
    plt.close(fig)
    print("# figure: %s" % path)


if __name__ == "__main__":
    main()
