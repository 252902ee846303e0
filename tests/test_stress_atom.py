"""compute ice/stress/atom against lattice theory: on the regular triangular lattice of
central springs k (in-plane E h = 2k/sqrt(3), nu = 1/3) a biaxial stretch eps gives
sigma_xx = sigma_yy = sqrt(3) k eps / h at every interior node, a uniaxial strain
sigma_xx = E/(1-nu^2) eps = 9/(4 sqrt 3) k eps / h and sigma_yy = nu sigma_xx, xy = 0
(to first order in eps: the virial over the reference area takes the bonds' current
vectors, so the exact lattice value is computed bond by bond and the first-order
formula checked to O(eps)); the thickness divides; newton_bond on and off agree; 1 and
2 MPI ranks agree on a fracturing jittered lattice."""
import math
import os
from icetest import FRACTURE, LATTICE, check, finish, run, workdir

wd = workdir("stress_atom")
K = 1.0e9
EPS = 1.0e-3


def read_dump(path):
    rows = {}
    with open(path) as f:
        lines = f.read().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: ATOMS"):
            cols = lines[i].split()[2:]
            i += 1
            while i < len(lines) and not lines[i].startswith("ITEM"):
                w = lines[i].split()
                rows[int(w[0])] = {c: float(v) for c, v in zip(cols, w)}
                i += 1
        else:
            i += 1
    return rows


def stretched(sx, sy, newton, thickness, edges=False):
    dump = os.path.join(wd, f"s_{sx}_{sy}_{newton}_{thickness}.dump")
    deck = LATTICE + f"""
fix 1 all nve
fix 2 all enforce2d
compute s all ice/stress/atom thickness {thickness}
run 0
variable xs atom x*{sx}
variable ys atom y*{sy}
set group all x v_xs
set group all y v_ys
dump d all custom 1 {dump} id x y c_s[1] c_s[2] c_s[3]
dump_modify d format float %.17g
run 0
"""
    run(deck, wd, {"jitter": 0.0, "newton": newton, "k": K, "ft": "inf", "nx": 12, "ny": 12})
    rows = read_dump(dump)
    xs = [r["x"] for r in rows.values()]
    ys = [r["y"] for r in rows.values()]
    # interior: at least 1.2 lattice spacings from every edge (6 full bonds)
    inner = [r for r in rows.values() if min(xs) + 1.2 < r["x"] < max(xs) - 1.2 and min(ys) + 1.2 < r["y"] < max(ys) - 1.2]
    if edges:    # the nodes of the bottom and top rows, away from the ends
        return inner, [r for r in rows.values() if min(xs) + 1.2 < r["x"] < max(xs) - 1.2
                       and (r["y"] < min(ys) + 0.1 or r["y"] > max(ys) - 0.1)]
    return inner


def exact(sx, sy):
    """sigma_xx, sigma_yy of an interior node of the affinely stretched regular lattice
    (l = 1): -1/A0 sum over its six bonds of (1/2) d (x) f, A0 = sqrt(3)/2"""
    sxx = syy = 0.0
    for j in range(6):
        th = math.pi / 3 * j
        dx, dy = sx * math.cos(th), sy * math.sin(th)
        r = math.hypot(dx, dy)
        f = K * (r - 1.0)
        sxx += 0.5 * f * dx * dx / r
        syy += 0.5 * f * dy * dy / r
    a0 = math.sqrt(3.0) / 2.0
    return sxx / a0, syy / a0


for newton in ("on", "off"):
    inner = stretched(1 + EPS, 1 + EPS, newton, 1.0)
    want = exact(1 + EPS, 1 + EPS)[0]
    first = math.sqrt(3.0) * K * EPS
    err = max(max(abs(r["c_s[1]"] - want), abs(r["c_s[2]"] - want)) for r in inner) / want
    xy = max(abs(r["c_s[3]"]) for r in inner) / want
    print(f"newton_bond {newton}: biaxial {EPS}: {len(inner)} interior nodes, sigma_xx = {inner[0]['c_s[1]']:.8g} Pa, "
          f"lattice {want:.8g} Pa (largest relative error {err:.2e}), first order sqrt(3) k eps = {first:.8g} Pa, "
          f"|xy|/sigma {xy:.1e}")
    check(len(inner) > 20 and err < 1e-9 and xy < 1e-9,
          f"newton_bond {newton}: biaxial stretch: the lattice's sigma_xx = sigma_yy within 1e-9 at every interior node")
    check(abs(want / first - 1) < 2 * EPS, f"newton_bond {newton}: and sqrt(3) k eps to O(eps) ({want / first - 1:.2e})")

inner = stretched(1 + EPS, 1.0, "on", 1.0)
sxx, syy = exact(1 + EPS, 1.0)
fxx, fyy = 9.0 / (4.0 * math.sqrt(3.0)) * K * EPS, 3.0 / (4.0 * math.sqrt(3.0)) * K * EPS
err = max(max(abs(r["c_s[1]"] - sxx) / sxx, abs(r["c_s[2]"] - syy) / syy) for r in inner)
print(f"uniaxial strain {EPS}: sigma_xx = {inner[0]['c_s[1]']:.8g} (lattice {sxx:.8g}, E/(1-nu^2) eps = {fxx:.8g}), "
      f"sigma_yy = {inner[0]['c_s[2]']:.8g} (lattice {syy:.8g}, nu sigma_xx = {fyy:.8g}) Pa, largest relative error {err:.2e}")
check(err < 1e-9, "uniaxial strain: the lattice's sigma_xx, sigma_yy within 1e-9 at every interior node")
check(abs(sxx / fxx - 1) < 2 * EPS and abs(syy / fyy - 1) < 2 * EPS,
      "uniaxial strain: sigma_xx = E/(1-nu^2) eps, sigma_yy = nu sigma_xx to O(eps) (E h = 2k/sqrt(3), nu = 1/3)")

# uniaxial stress along the free edges (e_yy = -nu e_xx, nu = 1/3): the edge nodes, with
# 4 of 6 bonds, have the stress of the nodes inside (their cell is a whole cell)
inner, edge = stretched(1 + EPS, 1 - EPS / 3.0, "on", 1.0, edges=True)
ref = sum(r["c_s[1]"] for r in inner) / len(inner)
err = max(abs(r["c_s[1]"] - ref) for r in edge) / ref
yy = max(abs(r["c_s[2]"]) for r in edge + inner) / ref
print(f"uniaxial stress {EPS} along the edges: sigma_xx inside {ref:.8g} Pa (E eps = {2 / math.sqrt(3) * K * EPS:.8g}), "
      f"{len(edge)} edge nodes within {err:.1e} of it, |sigma_yy| <= {yy:.1e} of it")
check(len(edge) > 10 and err < EPS and yy < EPS, "uniaxial stress along a free edge: the edge nodes have the stress inside (to O(eps))")

thin = stretched(1 + EPS, 1 + EPS, "on", 0.5)
want = 2.0 * exact(1 + EPS, 1 + EPS)[0]
err = max(abs(r["c_s[1]"] - want) for r in thin) / want
check(err < 1e-9, f"thickness 0.5 doubles the stress (relative error {err:.1e})")

# 1 and 2 ranks: a jittered lattice pulled until it fractures
dumps = {}
for np in (1, 2):
    dump = os.path.join(wd, f"frac_{np}.dump")
    deck = FRACTURE + f"""
compute s all ice/stress/atom
dump d all custom 1500 {dump} id x y c_s[1] c_s[2] c_s[3]
dump_modify d format float %.17g
run 1500
"""
    _, out = run(deck, wd, {"ft": 2.0e5, "b": 2.8e4, "steps": 1500}, np=np)
    # atom IDs depend on the ranks that made the atoms: nodes by their position
    dumps[np] = {(round(r["x"], 6), round(r["y"], 6)): r for r in read_dump(dump).values()}
a, b = dumps[1], dumps[2]
scale = max(abs(r["c_s[2]"]) for r in a.values())
diff = max(abs(a[i][c] - b[i][c]) for i in a for c in ("c_s[1]", "c_s[2]", "c_s[3]")) / scale
print(f"fracturing lattice, 1500 steps: largest |sigma| {scale:.4g} Pa, 1 vs 2 ranks largest difference {diff:.2e} of it")
check(set(a) == set(b) and diff < 1e-9, "1 and 2 MPI ranks give the same node stresses (to 1e-9 of the largest)")
finish()
