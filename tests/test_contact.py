"""pair_style ice/contact: contacts between unbonded nodes (disks in 2-D).
- head-on collision of two disks with a linear spring-dashpot: the restitution coefficient
  equals e = exp(-pi zeta / sqrt(1 - zeta^2)) within 1% (zeta = C / (2 sqrt(kn m_eff)),
  m_eff = m/2), for two values of zeta; without damping energy is conserved; with damping
  the initial kinetic energy = final kinetic energy + the dashpot dissipation (pvector[1]);
- a node on an inclined rigid segment (fix ice/indenter, mu, kt) under fix gravity: it
  sticks when tan(angle) < mu (friction force = m g sin), slides with acceleration
  g (sin - mu cos) otherwise, within 1%;
- oblique collisions: the pair's own tangential force never exceeds mu F_n and reaches it
  (slip); initial KE = final KE + dissipation (pvector) + stored energy within 1e-5,
  during the contact too;
- a rubble-like scene of unbonded disks of two sizes: 1 and 2 MPI ranks (newton on and
  off) give the same result, and its energy balances;
- restart: write_restart / read_restart (or a restart file written during the run) in the
  middle of contacts continues exactly as the continuous run: the tangential springs and
  the dashpot's last normal velocity are carried by the neighbour history;
- the keyword grammar of pair_coeff (the contact law's, shared with fix ice/indenter):
  kt defaults to kn/2, is used only with mu > 0, keywords in any order; limit_damping
  clips F_n at 0;
- bad input stops with an error naming the command and the argument (also a pair_coeff
  without the contact distance d, i.e. without a radius, and no pair_coeff at all).
"""
import math
import os
from icetest import check, finish, run, thermo, workdir

wd = workdir("contact")

# compute reduce over local values: LAMMPS 4 Feb 2025 needs 'inputs local', which
# 29 Sep 2021 does not know
_, _probe = run("units si\n", wd)
LOCAL = "" if "29 Sep 2021" in _probe else " inputs local"

M = 788.0          # node mass (kg)
KN = 1.0e6         # normal spring (N/m)
D = 1.0            # contact distance = 2 radii (m)
MEFF = M / 2


def two_disks(coeff, y2=0.0, v=1.0, dt=2.0e-5, steps=8000, every=100, extra=""):
    """Two disks approaching each other along x (disk 2 offset by y2 in y)."""
    return f"""
units si
dimension 2
boundary f f p
atom_style bond
atom_modify map array
comm_modify vel yes
region box block -5 5 -5 5 -0.5 0.5
create_box 1 box
create_atoms 1 single -0.55 0.0 0.0 units box
create_atoms 1 single 0.55 {y2} 0.0 units box
mass 1 {M}
special_bonds lj 0.0 1.0 1.0
pair_style ice/contact
pair_coeff 1 1 {coeff}
set atom 1 vx {v} vy 0.0
set atom 2 vx {-v} vy 0.0
neighbor 0.2 bin
neigh_modify delay 0 every 1 check yes
fix 1 all nve
fix 2 all enforce2d
compute cp all pair ice/contact
compute pl all pair/local p1 p2 p3 p4
compute fn all reduce sum c_pl[1]{LOCAL}
compute ft all reduce sum c_pl[2]{LOCAL}
variable dvx equal vx[2]-vx[1]
variable dvy equal vy[2]-vy[1]
{extra}
timestep {dt}
thermo {every}
thermo_style custom step ke pe c_cp[1] c_cp[2] c_fn c_ft v_dvx v_dvy
thermo_modify norm no format float %.15g
run {steps}
"""


# --- 1. restitution of a head-on collision ---------------------------------------------
for zeta in (0.0, 0.1, 0.3):
    C = 2 * zeta * math.sqrt(KN * MEFF)
    _, out = run(two_disks(f"kn {KN} damp {C} mu 0.3 kt 3.0e5 d {D}", every=20), wd)
    rows = thermo(out)
    first, last = rows[0], rows[-1]
    ke0 = first["KinEng"]
    touched = max(r["PotEng"] for r in rows)
    check(touched > 0.1 * ke0 and last["PotEng"] == 0.0 and last["c_fn"] == 0.0,
          f"zeta {zeta}: the disks collide (peak spring energy {touched:.4g} J) and separate")
    e = last["v_dvx"] / -first["v_dvx"]
    e_th = math.exp(-math.pi * zeta / math.sqrt(1 - zeta * zeta))
    check(abs(e / e_th - 1) < 0.01, f"zeta {zeta}: restitution {e:.6f}, analytic {e_th:.6f} "
          f"(relative {e / e_th - 1:+.2e}, within 1%)")
    if zeta == 0.0:
        drift = max(abs(r["KinEng"] + r["PotEng"] - ke0) for r in rows) / ke0
        check(drift < 1e-5 and last["c_cp[1]"] == 0.0,
              f"zeta 0: energy conserved through the collision, ke+pe within {drift:.1e} of KE0")
    else:
        bal = (last["KinEng"] + last["c_cp[1]"] + last["c_cp[2]"] - ke0) / ke0
        check(abs(bal) < 1e-5, f"zeta {zeta}: KE0 {ke0:.6f} J = KE {last['KinEng']:.6f} J + dashpot "
              f"{last['c_cp[1]']:.6f} J (relative {bal:+.1e})")

# --- 2. a node on an incline (fix ice/indenter friction) ---------------------------------
G, MU, KW, R = 9.81, 0.5, 1.0e6, 0.5
TR = 4.0     # gravity ramped up over TR s (many tangential periods: no overshoot)


def incline(tan_theta):
    th = math.atan(tan_theta)
    c, s = math.cos(th), math.sin(th)
    # the node touches the segment (through the origin, along (c, s)) from above
    x0, y0 = -s * (R - 1e-6), c * (R - 1e-6)
    cw = 2 * 0.5 * math.sqrt(KW * M)    # normal damping ratio 0.5
    deck = f"""
units si
dimension 2
boundary s s p
atom_style atomic
atom_modify map array
region box block -30 30 -30 30 -0.5 0.5
create_box 1 box
create_atoms 1 single {x0} {y0} 0.0 units box
mass 1 {M}
comm_modify cutoff 2.0
variable g equal {G}*((time<{TR})*time/{TR}+(time>={TR}))
fix grav all gravity v_g vector 0 -1 0
fix wall all ice/indenter segment {-200 * c} {-200 * s} {200 * c} {200 * s} kn {KW} radius {R} damp {cw} mu {MU}
fix 1 all nve
fix 2 all enforce2d
variable s equal x[1]*{c}+y[1]*{s}
variable ft equal f_wall[1]*{c}+f_wall[2]*{s}
timestep 1.0e-3
thermo 100
thermo_style custom step time v_s v_ft
thermo_modify norm no format float %.15g
run 7000
"""
    _, out = run(deck, wd)
    return th, [r for r in thermo(out) if r["Time"] >= TR + 0.5]


th, rows = incline(0.8 * MU)
span = max(r["v_s"] for r in rows) - min(r["v_s"] for r in rows)
fric = sum(r["v_ft"] for r in rows) / len(rows)    # the force on the structure along the incline
check(span < 1e-4, f"tan(angle) = 0.8 mu: the node sticks (moves {span:.2e} m along the incline in 2.5 s)")
check(abs(-fric / (M * G * math.sin(th)) - 1) < 0.01,
      f"tan(angle) = 0.8 mu: friction force {-fric:.2f} N = m g sin {M * G * math.sin(th):.2f} N")
for ratio in (1.25, 2.0):
    th, rows = incline(ratio * MU)
    # s(t) = s0 + v0 t + a t^2 / 2 fitted by least squares
    ts = [r["Time"] for r in rows]
    ss = [r["v_s"] for r in rows]
    n = len(ts)
    tm = sum(ts) / n
    A = [[sum((t - tm) ** (i + j) for t in ts) for j in range(3)] for i in range(3)]
    b = [sum(s * (t - tm) ** i for s, t in zip(ss, ts)) for i in range(3)]
    # solve the 3x3 normal equations (Cramer)
    def det(m):
        return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))
    A2 = [row[:2] + [bb] for row, bb in zip(A, b)]
    a = 2 * det(A2) / det(A)
    a_th = -G * (math.sin(th) - MU * math.cos(th))    # down the incline: s decreases
    check(abs(a / a_th - 1) < 0.01, f"tan(angle) = {ratio} mu: slides with acceleration {-a:.5f} m/s^2, "
          f"g (sin - mu cos) = {-a_th:.5f} m/s^2 (relative {a / a_th - 1:+.1e})")

# --- 3. the pair's own friction: oblique collisions -------------------------------------
for zeta in (0.0, 0.2):
    C = 2 * zeta * math.sqrt(KN * MEFF)
    mu = 0.3
    _, out = run(two_disks(f"kn {KN} damp {C} mu {mu} kt 3.0e5 d {D}", y2=0.5, steps=16000, every=10), wd)
    rows = thermo(out)
    first, last = rows[0], rows[-1]
    ke0 = first["KinEng"]
    inside = [r for r in rows if r["c_fn"] != 0.0]
    worst = max(r["c_ft"] / (mu * abs(r["c_fn"])) for r in inside)
    check(len(inside) > 50 and last["c_fn"] == 0.0, f"oblique collision, zeta {zeta}: in contact at {len(inside)} outputs, then apart")
    if zeta == 0.0:    # without dashpot F_n depends on positions only: exact at the output
        check(worst <= 1 + 1e-12 and worst > 0.999,
              f"oblique collision, zeta 0: |F_t| <= mu F_n throughout and reaches it (max |F_t|/(mu F_n) = {worst:.12f})")
    check(last["c_cp[2]"] > 0.01 * ke0, f"oblique collision, zeta {zeta}: friction dissipates {last['c_cp[2]']:.4f} J")
    bal = (last["KinEng"] + last["PotEng"] + last["c_cp[1]"] + last["c_cp[2]"] - ke0) / ke0
    check(abs(bal) < 1e-5, f"oblique collision, zeta {zeta}: KE0 {ke0:.6f} J = KE {last['KinEng']:.6f} + dashpot "
          f"{last['c_cp[1]']:.6f} + friction {last['c_cp[2]']:.6f} + stored {last['PotEng']:.1e} J (relative {bal:+.1e})")
    # during the contact too: pe holds both spring energies
    drift = max(abs(r["KinEng"] + r["PotEng"] + r["c_cp[1]"] + r["c_cp[2]"] - ke0) for r in rows) / ke0
    check(drift < 1e-5, f"oblique collision, zeta {zeta}: ke + pe + dissipated within {drift:.1e} of KE0 at every output")

# --- 4. rubble: 1 vs 2 MPI ranks ----------------------------------------------------------
# unbonded disks of two sizes in a periodic box, random velocities; type pairs with their
# own coefficients (d = sum of the radii 0.5 and 0.4 m; ice-ice mu 0.3, others 0.1)
# integration and output of the rubble runs, fresh and after read_restart
RUN = """fix 1 all nve
fix 2 all enforce2d
compute cp all pair ice/contact
compute pl all pair/local p1 p2 p4
compute xi all reduce max c_pl[3]""" + LOCAL + """
timestep 5.0e-4
thermo 500
thermo_style custom step ke pe c_cp[1] c_cp[2] press c_xi
thermo_modify norm no format float %.15g
"""
RUBBLE = """
variable newton index on
variable zeta index 0.2
units si
dimension 2
boundary p p p
atom_style bond
atom_modify map array
comm_modify vel yes
newton ${newton}
lattice sq 1.06
region box block 0 9 0 8 -0.5 0.5 units lattice
create_box 2 box
create_atoms 1 box
# (by position: atom IDs depend on the number of ranks)
variable small atom (floor(x/1.06+0.5)+9*floor(y/1.06+0.5))%3==0
group small variable small
set group small type 2
mass 1 788.0
mass 2 504.0
special_bonds lj 0.0 1.0 1.0
variable c11 equal 2*${zeta}*sqrt(1.0e6*394)
variable c12 equal 2*${zeta}*sqrt(1.0e6*307)
variable c22 equal 2*${zeta}*sqrt(1.0e6*252)
pair_style ice/contact
pair_coeff 1 1 kn 1.0e6 damp ${c11} mu 0.3 kt 3.0e5 d 1.0
pair_coeff 1 2 kn 1.0e6 damp ${c12} mu 0.1 kt 3.0e5 d 0.9
pair_coeff 2 2 kn 1.0e6 damp ${c22} mu 0.1 kt 3.0e5 d 0.8
variable vx atom 2.0*sin(1.7*x+2.9*y+0.3)
variable vy atom 2.0*cos(2.3*x-1.3*y)
velocity all set v_vx v_vy 0.0 units box
neighbor 0.2 bin
neigh_modify delay 0 every 1 check yes
""" + RUN
res = {}
for newton in ("on", "off"):
    for np in (1, 2):
        _, out = run(RUBBLE + "run 3000\n", wd, {"newton": newton}, np=np)
        res[newton, np] = thermo(out)[-1]
        res[newton, np]["ke0"] = thermo(out)[0]["KinEng"]
    a, b = res[newton, 1], res[newton, 2]
    ke0 = a["ke0"]
    check(a["ke0"] == b["ke0"], f"rubble, newton {newton}: the same start on 1 and 2 ranks (KE0 {a['ke0']:.10g} J)")
    rel = max(abs(a[k] - b[k]) / ke0 for k in ("KinEng", "PotEng", "c_cp[1]", "c_cp[2]"))
    check(a["c_cp[1]"] > 0.05 * ke0 and a["c_cp[2]"] > 0.01 * ke0,
          f"rubble, newton {newton}: collisions dissipate {a['c_cp[1]']:.2f} J (dashpots) and {a['c_cp[2]']:.2f} J "
          f"(friction) of {ke0:.2f} J")
    check(rel < 1e-8, f"rubble, newton {newton}: 2 ranks vs 1 rank: ke {b['KinEng']:.10g} vs {a['KinEng']:.10g} J, "
          f"dissipated {b['c_cp[1]'] + b['c_cp[2]']:.10g} vs {a['c_cp[1]'] + a['c_cp[2]']:.10g} J (max difference {rel:.1e} of KE0)")
    bal = (a["KinEng"] + a["PotEng"] + a["c_cp[1]"] + a["c_cp[2]"] - ke0) / ke0
    check(abs(bal) < 1e-4, f"rubble, newton {newton}: KE0 = ke + pe + dissipated within {bal:+.1e}")
check(abs(res["on", 1]["KinEng"] / res["off", 1]["KinEng"] - 1) < 1e-8, "rubble: newton on and off agree")

# --- 5. restart in the middle of contacts --------------------------------------------------
# 1 rank, velocities and types by atom ID: a scene where a contact across the periodic
# boundary is open at the restart (LAMMPS's own FixNeighHistory loses its history at the
# write_restart command, lammps/lammps#3022; ice/contact's does not)
SCENE = (RUBBLE.replace("2.0*sin(1.7*x+2.9*y+0.3)", "2.0*sin(1.7*id+0.3)")
         .replace("2.0*cos(2.3*x-1.3*y)", "2.0*cos(2.3*id)")
         .replace("(floor(x/1.06+0.5)+9*floor(y/1.06+0.5))%3==0", "(id%3)==0"))
DUMP = "write_dump all custom {} id x y vx vy modify sort id format float %.17g\n"
AFTER = """
read_restart ${file}
neighbor 0.2 bin
neigh_modify delay 0 every 1 check yes
""" + RUN


def again(zeta):
    return "pair_style ice/contact\n" + "\n".join(
        f"pair_coeff {t} kn 1.0e6 damp {2 * zeta * math.sqrt(1.0e6 * m)!r} mu {mu} kt 3.0e5 d {d}"
        for t, m, mu, d in (("1 1", 394, 0.3, 1.0), ("1 2", 307, 0.1, 0.9), ("2 2", 252, 0.1, 0.8))) + "\n"


def load(name):
    with open(os.path.join(wd, name)) as f:
        lines = f.read().splitlines()
    i = lines.index([l for l in lines if l.startswith("ITEM: ATOMS")][0])
    return {int(w[0]): [float(x) for x in w[1:]] for w in (l.split() for l in lines[i + 1:])}


def differ(a, b):
    return max(abs(a[i][k] - b[i][k]) for i in a for k in range(4))


for zeta in (0.0, 0.2):
    v = {"zeta": zeta}
    # the continuous run also writes a restart file during the run (restart command)
    _, oc = run(SCENE + "restart 1500 mid.*.restart\nrun 3000\n" + DUMP.format("cont.dump"), wd, v)
    _, oa = run(SCENE + "run 1500\nwrite_restart rubble.restart\n", wd, v)
    _, ob = run(AFTER + "run 1500\n" + DUMP.format("rest.dump"), wd, {"file": "rubble.restart"})
    _, om = run(AFTER + "run 1500\n" + DUMP.format("mid.dump"), wd, {"file": "mid.1500.restart"})
    _, o2 = run(AFTER + "run 1500\n" + DUMP.format("np2.dump"), wd, {"file": "rubble.restart"}, np=2)
    # pair_style given again after read_restart: the springs are still found (fixed fix ID)
    _, og = run(AFTER + again(zeta) + "run 1500\n" + DUMP.format("again.dump"), wd, {"file": "rubble.restart"})
    c = load("cont.dump")
    mid = thermo(oa)[-1]
    check(mid["c_xi"] > 1e-3, f"restart, zeta {zeta}: contacts at the restart hold tangential springs "
          f"(largest |xi| {mid['c_xi']:.3e} m)")
    for label, name in (("write_restart, read_restart", "rest.dump"),
                        ("a restart file written during the run, read_restart", "mid.dump"),
                        ("write_restart, read_restart, pair_style and pair_coeff again", "again.dump")):
        d = differ(c, load(name))
        check(d < 1e-10, f"restart, zeta {zeta}: 1500 steps, {label}, 1500 steps = 3000 steps: "
              f"positions and velocities within {d:.1e}")
    d = differ(c, load("np2.dump"))
    check(d < 1e-9, f"restart, zeta {zeta}: the same, continued on 2 ranks: positions and velocities within {d:.1e}")
    ce = thermo(oc)[-1]
    for label, o in (("write_restart", ob), ("restart during the run", om), ("continued on 2 ranks", o2)):
        re = thermo(o)[-1]
        rel = max(abs(re[k] - ce[k]) / ce[k] for k in ("c_cp[1]", "c_cp[2]") if ce[k] > 0)
        check(rel < 1e-10, f"restart, zeta {zeta}, {label}: the dissipated energies continue: at step 3000 "
              f"{re['c_cp[1]']:.10g} J + {re['c_cp[2]']:.10g} J, continuous run {ce['c_cp[1]']:.10g} J + "
              f"{ce['c_cp[2]']:.10g} J")

# --- 6. the contact law's grammar (shared with fix ice/indenter) ---------------------------
def rows_of(coeff, **kw):
    _, out = run(two_disks(coeff, **kw), wd)
    return thermo(out)


OBLIQUE = dict(y2=0.5, steps=16000, every=500)
ref = rows_of(f"kn {KN} damp 200.0 mu 0.3 kt {0.5 * KN} d {D}", **OBLIQUE)
check(rows_of(f"kn {KN} damp 200.0 mu 0.3 d {D}", **OBLIQUE) == ref,
      "kt defaults to kn/2: the same oblique collision as with kt = 5e5 given, bit for bit")
check(rows_of(f"d {D} mu 0.3 damp 200.0 kn {KN}", **OBLIQUE) == ref, "the keywords in any order: the same run")
nofric = rows_of(f"kn {KN} damp 200.0 d {D}", **OBLIQUE)
check(all(r["c_ft"] == 0.0 for r in nofric) and any(r["c_fn"] > 0.0 for r in nofric),
      "without mu (default 0): no tangential force")
check(rows_of(f"kn {KN} damp 200.0 mu 0 kt 3.0e5 d {D}", **OBLIQUE) == nofric,
      "mu 0 with a kt given: the same run as without friction (kt is used only with mu > 0)")
# limit_damping: the normal force is clipped at 0 (a strongly damped head-on collision)
C3 = 2 * 0.3 * math.sqrt(KN * MEFF)
free = rows_of(f"kn {KN} damp {C3} d {D}", every=5)
clip = rows_of(f"kn {KN} damp {C3} limit_damping d {D}", every=5)
check(min(r["c_fn"] for r in free) < 0.0 and min(r["c_fn"] for r in clip) >= 0.0 and max(r["c_fn"] for r in clip) > 0.0,
      f"limit_damping: F_n >= 0 throughout (without it the dashpot pulls, down to {min(r['c_fn'] for r in free):.4g} N)")
e_free, e_clip = (x[-1]["v_dvx"] / -x[0]["v_dvx"] for x in (free, clip))
check(e_clip > e_free, f"limit_damping: the collision ends when F_n reaches 0, restitution {e_clip:.4f} "
      f"(unclipped {e_free:.4f})")

# --- 7. bad input --------------------------------------------------------------------------
GOOD = "kn 1.0e6 damp 100.0 mu 0.3 kt 3.0e5 d 1.0"
PC = "Pair_coeff ice/contact: "
USAGE = "'pair_coeff I J kn K [damp C] [mu MU] [kt KT] [limit_damping] d D'"
bad = [
    ("pair_coeff 1 1 kn -1.0e6 damp 100.0 mu 0.3 kt 3.0e5 d 1.0", PC + "kn (normal spring, N/m) must be > 0, got -1.0e6"),
    ("pair_coeff 1 1 kn 0 d 1.0", PC + "kn (normal spring, N/m) must be > 0, got 0"),
    ("pair_coeff 1 1 kn 1.0e6 damp -5 mu 0.3 kt 3.0e5 d 1.0", PC + "damp (normal dashpot, N s/m) must be >= 0, got -5"),
    ("pair_coeff 1 1 kn 1.0e6 damp 100.0 mu -0.3 kt 3.0e5 d 1.0", PC + "mu (friction coefficient) must be >= 0, got -0.3"),
    ("pair_coeff 1 1 kn 1.0e6 damp 100.0 mu 0.3 kt -1 d 1.0", PC + "kt (tangential spring, N/m) must be >= 0, got -1"),
    ("pair_coeff 1 1 kn 1.0e6 damp 100.0 mu 0.3 kt 3.0e5 d 0.0", PC + "d (contact distance, m) must be > 0, got 0.0"),
    ("pair_coeff 1 1 kn 1.0e6 damp 100.0 mu 0.3 kt 3.0e5 d -1", PC + "d (contact distance, m) must be > 0, got -1"),
    ("pair_coeff 1 1 kn abc damp 100.0 mu 0.3 kt 3.0e5 d 1.0", PC + "kn (normal spring, N/m) must be a number, got 'abc'"),
    ("pair_coeff 1 1 kn 1.0e6 damp 100.0 mu 0.3 kt", PC + "keyword kt needs 1 value(s)"),
    ("pair_coeff 1 1 kn 1.0e6 damp 100.0 mu 0.3 kt 3.0e5 d 1.0 kappa 7", PC + "unknown keyword 'kappa' (expected " + USAGE + ")"),
    ("pair_coeff 1 1 damp 100.0 mu 0.3 kt 3.0e5 d 1.0", PC + "the contact law needs its normal spring 'kn K': expected " + USAGE),
    # the positional form of earlier versions
    ("pair_coeff 1 1 1.0e6 100.0 0.3 3.0e5 1.0", PC + "expected a keyword, got the number '1.0e6': the coefficients are keywords"),
]
for coeff, msg in bad:
    deck = two_disks(GOOD, steps=10).replace(f"pair_coeff 1 1 {GOOD}", coeff)
    rc, out = run(deck, wd, expect_ok=False)
    check(rc != 0 and msg in out, f"'{coeff}' stops: {msg}")
others = [
    ("pair_style ice/contact 1.2", two_disks(GOOD, steps=10).replace("pair_style ice/contact", "pair_style ice/contact 1.2"),
     "Illegal pair_style ice/contact command: it takes no arguments, got 1"),
    ("special_bonds lj 1 1 1", two_disks(GOOD, steps=10).replace("special_bonds lj 0.0 1.0 1.0", "special_bonds lj 1.0 1.0 1.0"),
     "Pair style ice/contact requires 'special_bonds lj 0.0 1.0 1.0' (got lj 1 1 1)"),
    ("LAMMPS's default special_bonds", two_disks(GOOD, steps=10).replace("special_bonds lj 0.0 1.0 1.0", ""),
     "Pair style ice/contact requires 'special_bonds lj 0.0 1.0 1.0' (got lj 0 0 0)"),
    ("no comm_modify vel yes", two_disks(GOOD, steps=10).replace("comm_modify vel yes", ""),
     "Pair style ice/contact needs the velocities of ghost atoms: add 'comm_modify vel yes'"),
    ("two atom types, pair_coeff 1 2 missing", two_disks(GOOD, steps=10).replace("create_box 1 box", "create_box 2 box")
     .replace("mass 1 788.0", "mass * 788.0") + "", "Pair style ice/contact: no pair_coeff for atom types 1 2"),
]
for label, deck, msg in others:
    if "pair_coeff 1 2" in label:
        deck = deck.replace(f"pair_coeff 1 1 {GOOD}", f"pair_coeff 1 1 {GOOD}\npair_coeff 2 2 {GOOD}")
    rc, out = run(deck, wd, expect_ok=False)
    check(rc != 0 and msg in out, f"{label} stops: {msg}")
# contacts without a radius: the contact distance d (the sum of the two radii) is a
# keyword of pair_coeff, there is no default (the atom style has no radius: atomic or bond)
for label, deck, msg in [
    ("pair_coeff * * without d (the contact distance = the sum of the radii)",
     two_disks(GOOD, steps=10).replace(f"pair_coeff 1 1 {GOOD}", "pair_coeff * * kn 1.0e6 damp 100.0 mu 0.3 kt 3.0e5"),
     PC + "the contact distance 'd D' (the sum of the two radii, m) is required, it has no default"),
    ("atom_style atomic, pair_coeff without d",
     two_disks(GOOD, steps=10).replace("atom_style bond", "atom_style atomic").replace("special_bonds lj 0.0 1.0 1.0", "")
     .replace(f"pair_coeff 1 1 {GOOD}", "pair_coeff 1 1 kn 1.0e6 damp 100.0 mu 0.3 kt 3.0e5"),
     PC + "the contact distance 'd D' (the sum of the two radii, m) is required, it has no default"),
    ("no pair_coeff at all (no contact distance)",
     two_disks(GOOD, steps=10).replace(f"pair_coeff 1 1 {GOOD}", ""), "All pair coeffs are not set"),
]:
    rc, out = run(deck, wd, expect_ok=False)
    err = [x for x in out.splitlines() if x.startswith("ERROR")]
    crashed = rc < 0 or "Segmentation" in out
    check(rc != 0 and not crashed and err and msg in err[0], f"{label} stops: {err[0] if err else '(no ERROR line)'}")
# atom_style atomic (no bonds): no special_bonds needed
rc, out = run(two_disks(GOOD, steps=10).replace("atom_style bond", "atom_style atomic").replace("special_bonds lj 0.0 1.0 1.0", ""),
              wd, expect_ok=False)
check(rc == 0, "atom_style atomic without special_bonds runs")

finish()
