"""fix ice/indenter's 3-D shapes.

1. plane: the force on nodes near an inclined plane equals that of LAMMPS's own
   fix wall/region (harmonic, epsilon = K/2, cutoff R) on a region plane with the same
   point and normal, node by node within 1e-9 (the issue asks 1 %).
2. cone: the force on single nodes against the analytic overlap of a sphere of
   radius R with the truncated cone (beside the side, above the top cap, inside it),
   direction and magnitude.
3. Bad input: negative radii, z1 = z2, both radii 0, a zero normal, 3-D shapes in 2-D.
"""
import math
from icetest import check, finish, run, thermo, workdir

wd = workdir("indenter3d")
K, R = 1.0e9, 0.5
N = (0.3, -0.2, 0.9)
nl = math.sqrt(sum(c * c for c in N))
n = tuple(c / nl for c in N)
P = (1.0, 2.0, 0.5)
# nodes at distances 0.45, 0.3, 0.1, -0.2 (passed the plane) and 0.7 (free) from it, spread along it
t1 = (n[1], -n[0], 0.0)
t1l = math.sqrt(sum(c * c for c in t1))
t1 = tuple(c / t1l for c in t1)
dists = [0.45, 0.3, 0.1, -0.2, 0.7]
atoms = [tuple(P[k] + d * n[k] + (i - 2) * 1.3 * t1[k] for k in range(3)) for i, d in enumerate(dists)]
BASE = """
units si
dimension 3
boundary f f f
atom_style atomic
atom_modify map array
region box block -10 10 -10 10 -10 10
create_box 1 box
""" + "".join(f"create_atoms 1 single {a[0]!r} {a[1]!r} {a[2]!r} units box\n" for a in atoms) + """
mass 1 788.0
"""


def printout(natoms):
    """run 0, then print the force on each of atoms 1..natoms"""
    out = "".join(f"variable f{i}x equal fx[{i}]\nvariable f{i}y equal fy[{i}]\nvariable f{i}z equal fz[{i}]\n" for i in range(1, natoms + 1))
    return out + "run 0\n" + "".join(f'print "F{i} = $(v_f{i}x:%.15g) $(v_f{i}y:%.15g) $(v_f{i}z:%.15g)"\n' for i in range(1, natoms + 1))


def forces(out, natoms):
    fs = []
    for i in range(1, natoms + 1):
        line = [ln for ln in out.splitlines() if ln.startswith(f"F{i} = ")][0]
        fs.append(tuple(map(float, line.split()[2:5])))
    return fs


ours = BASE + f"fix ind all ice/indenter plane {P[0]} {P[1]} {P[2]} {N[0]} {N[1]} {N[2]} kn {K} radius {R}\n" + printout(5)
_, o1 = run(ours, wd, name="in.ours")
fo = forces(o1, 5)
# atoms 1-3 overlap; atom 4 has passed the plane: LAMMPS's wall/region stops there
# ("Particle outside surface of region"), so it is compared with the analytic force only
theirs_ok = BASE.replace(f"create_atoms 1 single {atoms[3][0]!r} {atoms[3][1]!r} {atoms[3][2]!r} units box\n", "")
_, o2 = run(theirs_ok + f"region rp plane {P[0]} {P[1]} {P[2]} {N[0]} {N[1]} {N[2]}\nfix w all wall/region rp harmonic {K/2} 1.0 {R}\n" + printout(4), wd, name="in.theirs")
ft = forces(o2, 4)
# our atoms 1, 2, 3, 5 are their atoms 1, 2, 3, 4
worst = 0.0
for a, b in zip([fo[0], fo[1], fo[2], fo[4]], ft):
    scale = max(1.0, max(abs(c) for c in b))
    worst = max(worst, max(abs(x - y) for x, y in zip(a, b)) / scale)
print("ours  :", fo)
print("theirs:", ft)
check(worst < 1e-9, f"plane: node forces equal fix wall/region's (harmonic, eps = K/2, cutoff R) to {worst:.1e} of the largest")
f4 = K * (R - dists[3])
check(all(abs(fo[3][k] - f4 * n[k]) < 1e-9 * f4 for k in range(3)), f"plane: a node past the plane is pushed back along the normal with K (R - d) = {f4:.4g} N")
check(all(c == 0.0 for c in fo[4]), "plane: a node farther than R feels nothing")

# --- cone ---------------------------------------------------------------------
z1, r1, z2, r2 = -2.0, 3.0, 2.0, 1.0
ln_ = math.hypot(r2 - r1, z2 - z1)
ns = ((z2 - z1) / ln_, -(r2 - r1) / ln_)    # outward normal of the side in (rho, z)
phi = math.radians(30.0)
cases = []
# beside the side at z = 0 (side radius 2), 0.3 outward along its normal: overlap 0.2
q = (2.0 + 0.3 * ns[0], 0.0 + 0.3 * ns[1])
cases.append(((q[0] * math.cos(phi), q[0] * math.sin(phi), q[1]), 0.2, (ns[0] * math.cos(phi), ns[0] * math.sin(phi), ns[1])))
# above the top cap, inside its rim: overlap 0.1, along +z
cases.append(((0.3, 0.2, 2.4), 0.1, (0.0, 0.0, 1.0)))
# below the bottom cap: overlap 0.25, along -z
cases.append(((-1.0, 0.5, -2.25), 0.25, (0.0, 0.0, -1.0)))
# inside, 0.1 below the top cap: depth 0.1 (the side is farther), pushed up by R + 0.1
cases.append(((0.2, -0.1, 1.9), R + 0.1, (0.0, 0.0, 1.0)))
# off the rim of the top cap, diagonally: nearest point the rim (1, 2)
rim = (1.0 + 0.3 / math.sqrt(2), 2.0 + 0.3 / math.sqrt(2))
cases.append(((0.0, rim[0], rim[1]), 0.2, (0.0, 1 / math.sqrt(2), 1 / math.sqrt(2))))
for j, (x, ov, dirn) in enumerate(cases):
    deck = f"""
units si
dimension 3
boundary f f f
atom_style atomic
atom_modify map array
region box block -10 10 -10 10 -10 10
create_box 1 box
create_atoms 1 single {x[0]!r} {x[1]!r} {x[2]!r} units box
mass 1 788.0
fix ind all ice/indenter cone 0.0 0.0 {z1} {r1} {z2} {r2} kn {K} radius {R}
variable fx equal fx[1]
variable fy equal fy[1]
variable fz equal fz[1]
thermo_style custom step f_ind[1] f_ind[2] f_ind[3] f_ind[4]
run 0
print "F = $(v_fx:%.15g) $(v_fy:%.15g) $(v_fz:%.15g)"
"""
    _, out = run(deck, wd, name=f"in.cone{j}")
    f = tuple(map(float, [ln for ln in out.splitlines() if ln.startswith("F = ")][0].split()[2:5]))
    want = tuple(K * ov * c for c in dirn)
    err = max(abs(a - b) for a, b in zip(f, want)) / (K * ov)
    check(err < 1e-9, f"cone case {j + 1}: force {tuple(round(c, 3) for c in f)} N = K x overlap {ov:.3g} m along {tuple(round(c, 4) for c in dirn)} ({err:.1e})")

# --- bad input ------------------------------------------------------------------
B2 = "units si\ndimension {dim}\nboundary f f {zb}\natom_style atomic\nregion box block -10 10 -10 10 -1 1\ncreate_box 1 box\ncreate_atoms 1 single 0 0 0\nmass 1 1.0\n"
bad = [
    ("cone with a negative radius", 3, "fix i all ice/indenter cone 0 0 -1 -2 1 1 kn 1e9 radius 0.5\n", ["radii must be >= 0"]),
    ("cone with z1 = z2", 3, "fix i all ice/indenter cone 0 0 1 2 1 1 kn 1e9 radius 0.5\n", ["needs z1 < z2"]),
    ("cone with both radii 0", 3, "fix i all ice/indenter cone 0 0 -1 0 1 0 kn 1e9 radius 0.5\n", ["r1 = r2 = 0"]),
    ("plane with a zero normal", 3, "fix i all ice/indenter plane 0 0 0 0 0 0 kn 1e9 radius 0.5\n", ["normal", "non-zero"]),
    ("plane in a 2-D run", 2, "fix i all ice/indenter plane 0 0 0 0 1 0 kn 1e9 radius 0.5\nrun 0\n", ["plane is 3-D", "dimension 3"]),
    ("cone in a 2-D run", 2, "fix i all ice/indenter cone 0 0 -1 1 1 1 kn 1e9 radius 0.5\nrun 0\n", ["cone is 3-D", "dimension 3"]),
    ("unknown shape", 3, "fix i all ice/indenter sphere 0 0 0 1 kn 1e9 radius 0.5\n", ["expected", "segment", "plane", "cone"]),
]
for what, dim, cmd, words in bad:
    rc, out = run(B2.format(dim=dim, zb="p" if dim == 2 else "f") + cmd, wd, expect_ok=False, name="in.bad")
    err = [ln for ln in out.splitlines() if "ERROR" in ln]
    check(rc != 0 and err and all(w in err[0] for w in words), f"bad input, {what}: {err[0] if err else 'no error'}")
finish()
