"""compute ice/fragment/atom and ice/fragments: the fragments of the intact-bond graph.

The strip of issue 31 (20 x 10 nodes, jittered, bottom row held, top row pulled away at
2 m/s for 2 s) breaks into two pieces: ice/fragment/atom gives 2 fragments, each the
smallest atom ID of its nodes, the same nodes on 1 and 2 ranks with newton_bond on and
off, equal to the connected components of the intact bonds that ice/bond/local dumps
(computed here in Python); LAMMPS's own compute fragment/atom still sees 1 (the broken
bonds stay in the 1-2 special lists). A spinning sheet that flies apart into many
fragments and single nodes, on 1 and 2 ranks, over the whole sheet and over a group:
the per-atom IDs against the Python components, and every entry of ice/fragments'
vector and size distribution against the same components."""
import collections
import math
import os
from icetest import FRACTURE, check, finish, run, thermo, workdir

wd = workdir("fragments")


def read_dump_atoms(path):
    """Last snapshot of a dump custom file: {id: row dict}."""
    snaps, cols, rows, mode = [], None, None, None
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM: ATOMS"):
                cols = line.split()[2:]
                rows = {}
                snaps.append(rows)
                mode = "atoms"
                continue
            if line.startswith("ITEM:"):
                mode = None
                continue
            if mode == "atoms":
                w = line.split()
                d = dict(zip(cols, map(float, w)))
                rows[int(d["id"])] = d
    return snaps[-1]


def read_dump_local(path):
    """Last snapshot of a dump local file: list of rows (floats)."""
    snaps, mode = [], None
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM: ENTRIES"):
                snaps.append([])
                mode = "rows"
                continue
            if line.startswith("ITEM:"):
                mode = None
                continue
            if mode == "rows":
                snaps[-1].append([float(x) for x in line.split()])
    return snaps[-1] if snaps else []


def components(nodes, bonds):
    """Connected components of the intact bonds among nodes: {node: smallest id}."""
    parent = {n: n for n in nodes}

    def root(n):
        while parent[n] != n:
            parent[n] = parent[parent[n]]
            n = parent[n]
        return n

    for a, b in bonds:
        if a in parent and b in parent:
            ra, rb = root(a), root(b)
            if ra != rb:
                parent[max(ra, rb)] = min(ra, rb)
    label = {n: root(n) for n in nodes}
    smallest = {}
    for n, r in label.items():
        smallest[r] = min(smallest.get(r, n), n)
    return {n: smallest[label[n]] for n in nodes}


def fragment_sets(ids):
    sets = collections.defaultdict(set)
    for n, f in ids.items():
        sets[f].add(n)
    return sets


# ---------------------------------------------------------------- the strip
STRIP = FRACTURE + """
compute fa all ice/fragment/atom
compute ff all ice/fragments bins 8
compute lf all fragment/atom
compute lfmax all reduce max c_lf
compute bl all ice/bond/local batom1 batom2 broken
fix x0 all store/state 0 x y
thermo_style custom step atoms bonds c_cr[1] c_ff[1] c_ff[2] c_ff[3] c_ff[4] c_lfmax
thermo_modify norm no format float %.15g lost error
fix fsd all ave/time ${steps} 1 ${steps} c_ff[*] mode vector file fsd_${tag}.dat
dump da all custom ${steps} atoms_${tag}.dump id x y c_fa c_lf f_x0[1] f_x0[2]
dump_modify da sort id
dump db all local ${steps} bonds_${tag}.dump c_bl[1] c_bl[2] c_bl[3]
run ${steps}
"""
strip = {"nx": 20, "ny": 10, "ft": 4e5, "vpull": 2.0, "steps": 20000, "every": 2000}
result = {}
for newton in ("on", "off"):
    for np in (1, 2):
        tag = f"strip_{newton}_{np}"
        _, out = run(STRIP, wd, dict(strip, newton=newton, tag=tag), np=np)
        rows = thermo(out)
        atoms = read_dump_atoms(os.path.join(wd, f"atoms_{tag}.dump"))
        bonds = read_dump_local(os.path.join(wd, f"bonds_{tag}.dump"))
        fa = {n: int(r["c_fa"]) for n, r in atoms.items()}
        sets = fragment_sets(fa)
        label = f"strip, newton_bond {newton}, {np} rank(s)"
        intact = [(int(a), int(b)) for a, b, broken in bonds if broken == 0]
        py = components(set(atoms), intact)
        print(f"{label}: {int(rows[-1]['c_cr[1]'])} broken bonds, fragments of "
              f"{sorted(len(s) for s in sets.values())} nodes, IDs {sorted(sets)}")
        check(len(sets) == 2, f"{label}: ice/fragment/atom gives 2 fragments ({len(sets)})")
        check(all(f == min(s) for f, s in sets.items()), f"{label}: each fragment's ID is its smallest atom ID")
        check(fa == py, f"{label}: ice/fragment/atom = the components of the intact bonds in the dump of ice/bond/local")
        lf = {int(r["c_lf"]) for r in atoms.values()}
        check(lf == {1}, f"{label}: LAMMPS's compute fragment/atom sees 1 fragment (IDs {sorted(lf)}): "
                         "the broken bonds are still in the 1-2 special lists")
        check(rows[0]["c_ff[1]"] == 1 and rows[-1]["c_ff[1]"] == 2 and rows[-1]["c_lfmax"] == 1,
              f"{label}: ice/fragments [1] goes from 1 at step 0 to 2 (each thermo output evaluates it anew)")
        lo, hi = sorted(sets.values(), key=lambda s: min(atoms[n]["y"] for n in s))
        gap = min(atoms[n]["y"] for n in hi) - max(atoms[n]["y"] for n in lo)
        check(gap > 3.0, f"{label}: the pieces ({len(lo)} nodes below, {len(hi)} above) are {gap:.2f} m apart")
        sizes = sorted((len(s) for s in sets.values()), reverse=True)
        last = rows[-1]
        check(last["c_ff[2]"] == sizes[0] and last["c_ff[4]"] == 0
              and abs(last["c_ff[3]"] - sum(n * n for n in sizes) / 200.0) < 1e-9,
              f"{label}: ice/fragments [2] largest {last['c_ff[2]']:.0f}, [3] weighted mean {last['c_ff[3]']:.4f} "
              f"= sum n^2 / sum n, [4] no single node")
        # the size distribution through fix ave/time mode vector: rows of 2^k nodes
        table = [r for r in open(os.path.join(wd, f"fsd_{tag}.dat")) if not r.startswith("#")]
        dist = [list(map(float, r.split())) for r in table[-8:]]    # the last output, 8 rows
        want = [sum(1 for n in sizes if 2 ** k <= n < 2 ** (k + 1)) for k in range(8)]
        want[7] += sum(1 for n in sizes if n >= 2 ** 8)
        check([r[2] for r in dist] == want and [r[1] for r in dist] == [2.0 ** k for k in range(8)],
              f"{label}: fix ave/time mode vector writes the size distribution {[int(r[2]) for r in dist]}")
        # the atom IDs depend on the number of ranks (create_atoms): nodes by where they started
        where = {n: (round(r["f_x0[1]"], 6), round(r["f_x0[2]"], 6)) for n, r in atoms.items()}
        result[(newton, np)] = frozenset(frozenset(where[n] for n in s) for s in sets.values())
check(len(set(result.values())) == 1,
      "strip: the same 2 fragments (the same nodes, by their initial positions) on 1 and 2 ranks, newton_bond on and off")

# ------------------------------------------------------- a sheet flying apart
SPIN = FRACTURE.split("variable vpull")[0] + """
variable xc equal xcm(all,x)
variable yc equal xcm(all,y)
variable vx atom -${omega}*(y-v_yc)
variable vy atom ${omega}*(x-v_xc)
velocity all set v_vx v_vy 0.0 units box
region left block INF $(0.45*(bound(all,xmin)+bound(all,xmax))) INF INF INF INF units box
group left region left
fix prop all property/atom rmass
set group all mass 788.0
set group left mass 2000.0
fix 1 all nve
fix 2 all enforce2d
compute cr all ice/cracks
compute fa all ice/fragment/atom
compute fl left ice/fragment/atom
compute fs all ice/fragment/atom single no
compute ff all ice/fragments bins 6 rho 910
compute ffl left ice/fragments bins 6
compute bl all ice/bond/local batom1 batom2 broken
timestep 1.0e-4
thermo 2000
thermo_style custom step atoms bonds c_cr[1] c_ff[*] c_ffl[*]
thermo_modify norm no format float %.15g lost error
fix fsd all ave/time 16000 1 16000 c_ff[*] mode vector format " %.15g" file bins_${tag}.dat
dump da all custom 16000 atoms_${tag}.dump id mass c_fa c_fl c_fs
dump_modify da sort id
dump db all local 16000 bonds_${tag}.dump c_bl[1] c_bl[2] c_bl[3]
run 16000
"""
for np in (1, 2):
    tag = f"spin_{np}"
    _, out = run(SPIN, wd, {"nx": 24, "ny": 20, "b": 2.8e4, "ft": 2.0e5, "omega": 3.0, "tag": tag}, np=np)
    atoms = read_dump_atoms(os.path.join(wd, f"atoms_{tag}.dump"))
    bonds = read_dump_local(os.path.join(wd, f"bonds_{tag}.dump"))
    intact = [(int(a), int(b)) for a, b, broken in bonds if broken == 0]
    label = f"spinning sheet, {np} rank(s)"
    py = components(set(atoms), intact)
    fa = {n: int(r["c_fa"]) for n, r in atoms.items()}
    sets = fragment_sets(py)
    multi = [s for s in sets.values() if len(s) > 1]
    singles = [s for s in sets.values() if len(s) == 1]
    print(f"{label}: {len(multi)} fragments of 2 or more nodes (largest {max(len(s) for s in multi)}), "
          f"{len(singles)} single nodes, from {len(intact)} intact bonds")
    check(len(multi) >= 5 and len(singles) >= 5, f"{label}: the sheet flies apart into fragments and single nodes")
    check(fa == py, f"{label}: ice/fragment/atom = the components of the intact bonds ({len(sets)} in all)")
    fs = {n: int(r["c_fs"]) for n, r in atoms.items()}
    check(all(fs[n] == (0 if len(sets[py[n]]) == 1 else py[n]) for n in atoms),
          f"{label}: single no gives the {len(singles)} single nodes ID 0, as LAMMPS's fragment/atom")
    left = {n for n, r in atoms.items() if r["mass"] == 2000.0}
    pyl = components(left, intact)
    fl = {n: int(r["c_fl"]) for n, r in atoms.items()}
    check(all(fl[n] == (pyl[n] if n in left else 0) for n in atoms),
          f"{label}: over a group ({len(left)} nodes): the components of its intact bonds, 0 outside it")

    for which, nodes, comp, rho in (("all", set(atoms), py, 910.0), ("left", left, pyl, 1.0)):
        fsets = fragment_sets(comp)
        sizes = [len(s) for s in fsets.values()]
        vols = [sum(atoms[n]["mass"] for n in s) / rho for s in fsets.values()]
        big = [n for n in sizes if n > 1]
        imax = max(range(len(sizes)), key=lambda k: (sizes[k], vols[k]))
        want = [len(big), sizes[imax], sum(n * n for n in sizes) / sum(sizes), sizes.count(1), vols[imax]]
        last = thermo(out)[-1]
        got = [last[f"c_{'ff' if which == 'all' else 'ffl'}[{k}]"] for k in range(1, 6)]
        ok = all(abs(g - w) <= 1e-9 * max(1.0, abs(w)) for g, w in zip(got, want))
        check(ok, f"{label}, group {which}: ice/fragments {got} = {want} "
                  "(fragments, largest, weighted mean, singles, largest volume)")
        if which == "all":
            v0 = min(atoms[n]["mass"] for n in nodes) / rho
            table = [r for r in open(os.path.join(wd, f"bins_{tag}.dat")) if not r.startswith("#")]
            bins = [[float(x) for x in r.split()[1:]] for r in table[-6:]]    # the last output, 6 rows
            wn, wv = [[0, 0.0] for _ in range(6)], [[0, 0.0] for _ in range(6)]
            for n, v in zip(sizes, vols):
                kn = min(int(math.floor(math.log2(n * (1 + 1e-12)))), 5)
                kv = min(int(math.floor(math.log2(v / v0 * (1 + 1e-12)))), 5)
                wn[kn][0] += 1
                wn[kn][1] += n
                wv[kv][0] += 1
                wv[kv][1] += v
            ok = all(b[0] == 2 ** k and b[1] == wn[k][0] and b[2] == wn[k][1]
                     and abs(b[3] - v0 * 2 ** k) < 1e-9 * b[3] and b[4] == wv[k][0]
                     and abs(b[5] - wv[k][1]) <= 1e-9 * max(1.0, wv[k][1]) for k, b in enumerate(bins))
            check(len(bins) == 6 and ok,
                  f"{label}: size distribution by nodes {[int(b[1]) for b in bins]} and by volume "
                  f"{[int(b[4]) for b in bins]} (bins of 2^k nodes and of 2^k V0, V0 = {v0:.4f} m^3)")
finish()
