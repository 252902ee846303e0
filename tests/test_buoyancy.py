"""fix ice/buoyancy: hydrostatic buoyancy and water drag below a water line.

Definitions used here (doc/fix_ice_buoyancy.rst): a node of volume V = m/rho_ice is, in
2-D, a disk of area V/h (h = thickness, 1 m), radius R = sqrt(V/(pi h)); in 3-D a sphere
of volume V. Its submerged fraction is the circular-segment area (2-D) or spherical-cap
volume (3-D) below the water line, by the depth d of its centre.

A lattice sheet of `rows` rows of spacing dr = sqrt(3)/2 l is the union of the nodes'
hexagonal cells (area sqrt(3)/2 l^2 = l dr each): its thickness is T = rows * dr (its
volume / width), its bottom surface half a row spacing below the bottom row of nodes,
its draft D = level - (y_bottom_row - dr/2). Archimedes: D/T = rho_ice/rho_w.

1. floating sheet (ice/brittle, k = 10 MN/m, Ft = inf, potentials/consolidated_layer.brittle,
   l = 0.5 m, 20 x 5 nodes, specific gravity 0.9): without drag and dashpot the total
   energy ke + pe (bonds, fix gravity and buoyancy through fix_modify energy yes) stays
   constant; with drag the heave decays, the draft settles at 0.9 T (within 2 %), the
   energy dissipated by drag closes the balance, and the buoyant force equals the weight;
2. single disk (2-D) and sphere (3-D): equilibrium depth = the analytic segment / cap
   answer; small-oscillation period = 2 pi sqrt(m / (rho_w g w)) (w: waterplane width h
   2 sqrt(R^2 - d^2), or area pi (R^2 - d^2) in 3-D) within 1 %;
3. drag: terminal velocity F/CL (linear), sqrt(F/CQ) (quadratic), the root of
   CQ v^2 + CL v = F (both), and F/(CL f) for a half-submerged node (drag scales with f);
4. 1 vs 2 MPI ranks: the floating sheet with drag gives the same output;
5. run in pieces and write_restart/read_restart: the same trajectory and dissipated energy;
6. bad input: clear errors that name the fix and the argument; no fix gravity; a water line
   outside the box that leaves every node fully submerged or dry warns (naming the fix, the
   level and the box bounds), one through the nodes does not.
"""
import math
import os
from icetest import ROOT, check, finish, run, thermo, workdir

wd = workdir("buoyancy")
RHO_W, G = 1000.0, 9.81
POT = os.path.join(ROOT, "potentials", "consolidated_layer.brittle")


def frac(dim, t):
    """submerged fraction of a disk (2-D) / sphere (3-D) whose centre is t radii deep"""
    t = max(-1.0, min(1.0, t))
    if dim == 2:
        return (math.acos(-t) + t * math.sqrt(1.0 - t * t)) / math.pi
    return 0.25 * (1.0 + t) ** 2 * (2.0 - t)


def depth_for(dim, s):
    """t = d/R at which the submerged fraction is s (bisection)"""
    lo, hi = -1.0, 1.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if frac(dim, mid) < s:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


# --- 1. floating sheet ----------------------------------------------------------
SHEET = """
variable nx index 20
variable rows index 5
variable l index 0.5
variable h index 1.0
variable cl index 0.0
variable steps index 30000
variable start index 0.8
include ${pot}
units si
dimension 2
boundary s s p
atom_style bond
atom_modify map array
comm_modify vel yes
variable ay equal sqrt(3.0)
lattice custom ${l} a1 1.0 0.0 0.0 a2 0.0 ${ay} 0.0 a3 0.0 0.0 1.0 basis 0.0 0.0 0.0 basis 0.5 0.5 0.0
region ice block -0.25 $(v_nx-0.25) -0.25 $(v_rows/2-0.25) -0.5 0.5 units lattice
create_box 1 ice bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 10
create_atoms 1 region ice
mass 1 ${ice_mass}
special_bonds lj 0.0 1.0 1.0 coul 0.0 1.0 1.0
pair_style zero $(1.2*v_l)
pair_coeff * *
create_bonds many all all 1 $(0.9*v_l) $(1.1*v_l)
pair_style none
comm_modify cutoff $(3*v_l)
neighbor $(0.3*v_l) bin
neigh_modify delay 0 every 1 check yes
bond_style ice/brittle
bond_coeff 1 ${ice_k} 0.0 inf
variable dr equal sqrt(3)/2*v_l
variable T equal v_rows*v_dr
variable level equal -v_dr/2+${start}*v_T
region rbot block INF INF INF $(0.25*v_dr) INF INF units box
group bot region rbot
variable ybot equal xcm(bot,y)
variable draft equal (v_level-(v_ybot-v_dr/2))/v_T
fix g all gravity 9.81 vector 0 -1 0
fix_modify g energy yes
fix b all ice/buoyancy rho_w 1000 level ${level} rho_ice ${ice_rho} drag ${cl} 0
fix_modify b energy yes
fix 1 all nve
fix 2 all enforce2d
compute ek all ke
variable et equal c_ek+pe
variable bal equal c_ek+pe+f_b[6]
variable wt equal count(all)*mass[1]*9.81
timestep 2.14e-4
thermo 100
thermo_style custom step v_draft c_ek pe v_et v_bal f_b[1] v_wt f_b[5] f_b[6]
thermo_modify norm no format float %.15g
run ${steps}
"""
sv = {"pot": POT}
# heave period of a floating slab (per area: mass rho_i T, stiffness rho_w g)
t_heave = 2 * math.pi * math.sqrt(900.0 * 5 * math.sqrt(3) / 2 * 0.5 / (RHO_W * G))
_, out = run(SHEET, wd, dict(sv, cl=0.0, steps=int(2.2 * t_heave / 2.14e-4)))
rows = thermo(out)
e0 = rows[0]["v_et"]
drift = max(abs(r["v_et"] - e0) for r in rows)
kmax = max(r["c_ek"] for r in rows)
dr = [r["v_draft"] for r in rows]
print(f"free sheet, no drag: draft/T oscillates {min(dr):.4f} ... {max(dr):.4f} (mean of the extremes "
      f"{(min(dr) + max(dr)) / 2:.4f}), peak kinetic energy {kmax:.1f} J")
check(abs(rows[0]["v_draft"] - 0.8) < 1e-3 and max(dr) > 0.98,
      "sheet released at draft 0.8 T heaves up to ~1.0 T (symmetric about 0.9 T)")
check(drift < 1e-5 * kmax,
      f"no drag, no dashpot: total energy ke + pe (bonds, gravity, buoyancy) constant within "
      f"{drift:.2e} J = {drift / kmax:.1e} of the peak kinetic energy (2.2 heave periods, tolerance 1e-5)")
# heave period: the times of the minima of the draft
mins = [rows[i]["Step"] for i in range(1, len(rows) - 1)
        if dr[i] < dr[i - 1] and dr[i] <= dr[i + 1] and dr[i] < 0.85]
if len(mins) >= 2:
    per = (mins[-1] - mins[0]) / (len(mins) - 1) * 2.14e-4
    check(abs(per / t_heave - 1) < 0.02,
          f"heave period of the sheet {per:.4f} s vs 2 pi sqrt(rho_i T / (rho_w g)) = {t_heave:.4f} s "
          f"({per / t_heave - 1:+.2%}, amplitude 0.1 T; tolerance 2%)")
else:
    check(False, "heave period of the sheet: two minima of the draft")

_, out = run(SHEET, wd, dict(sv, cl=300.0, steps=60000))
rows = thermo(out)
dr = [r["v_draft"] for r in rows]
n = len(rows)
amp_first = max(abs(x - 0.9) for x in dr[: n // 6])
amp_last = max(abs(x - 0.9) for x in dr[-n // 6:])
last = rows[-1]
print(f"sheet with drag CL = 300 N s/m per node: |draft/T - 0.9| {amp_first:.4f} in the first sixth, "
      f"{amp_last:.2e} in the last sixth of {last['Step'] * 2.14e-4:.2f} s")
check(amp_last < 0.02 * amp_first, "with drag the heave oscillation decays (amplitude in the last sixth < 2% of the first)")
check(abs(last["v_draft"] / 0.9 - 1) < 0.02,
      f"settled draft {last['v_draft']:.5f} T vs rho_ice/rho_w = 0.9 ({last['v_draft'] / 0.9 - 1:+.3%}; tolerance 2%)")
check(abs(last["f_b[1]"] / last["v_wt"] - 1) < 1e-3 and last["f_b[5]"] == 100,
      f"at rest the buoyant force {last['f_b[1]']:.1f} N = the weight {last['v_wt']:.1f} N; 100 nodes submerged")
bal = max(abs(r["v_bal"] - rows[0]["v_bal"]) for r in rows)
check(last["f_b[6]"] > 1000 and bal < 1e-4 * last["f_b[6]"],
      f"ke + pe + dissipated by drag (f_b[6] = {last['f_b[6]']:.3f} J) constant within {bal:.2e} J "
      f"({bal / last['f_b[6]']:.1e} of the dissipated energy; tolerance 1e-4)")
sheet_1rank = {int(r["Step"]): r for r in rows}

# --- 4. 1 vs 2 MPI ranks ------------------------------------------------------------
_, out2 = run(SHEET, wd, dict(sv, cl=300.0, steps=60000), np=2)
rows2 = {int(r["Step"]): r for r in thermo(out2)}
keys = ("v_draft", "PotEng", "v_bal", "f_b[1]", "f_b[5]", "f_b[6]")
worst = 0.0
for s, r in sheet_1rank.items():
    if s not in rows2:
        worst = float("inf")
        break
    for k in keys:
        worst = max(worst, abs(r[k] - rows2[s][k]) / max(1.0, abs(r[k])))
check(len(rows2) == len(sheet_1rank) and worst < 1e-9,
      f"floating sheet with drag, 2 ranks vs 1: draft, pe, buoyant force, count, dissipated energy agree "
      f"at all {len(rows2)} outputs within {worst:.1e} (relative; tolerance 1e-9)")

# --- 2. single disk / sphere ----------------------------------------------------------
ONE = """
variable cl index 0.0
units si
dimension ${dim}
boundary s s @zb@
atom_style atomic
atom_modify map array
comm_modify cutoff 1.0
region box block -5 5 -5 5 -5 5
create_box 1 box
create_atoms 1 single 0.0 @y0@ @z0@ units box
mass 1 ${m}
fix g all gravity 9.81 vector 0 @gy@ @gz@
fix_modify g energy yes
fix b all ice/buoyancy rho_w 1000 level 0.0 rho_ice ${rhoi} drag ${cl} 0
fix_modify b energy yes
fix 1 all nve
@twod@
variable y equal @coord@[1]
compute ek all ke
variable et equal c_ek+pe
timestep 1.0e-4
thermo ${every}
thermo_style custom step time v_y c_ek pe v_et f_b[1] f_b[7]
thermo_modify norm no format float %.15g
run ${steps}
"""


def one(dim, y0):
    if dim == 2:
        sub = dict(zb="p", y0=y0, z0=0.0, gy=-1, gz=0, twod="fix 2 all enforce2d", coord="y")
    else:
        sub = dict(zb="s", y0=0.0, z0=y0, gy=0, gz=-1, twod="", coord="z")
    deck = ONE
    for k, x in sub.items():
        deck = deck.replace(f"@{k}@", str(x))
    return deck


l = 0.5
V = math.sqrt(3) / 2 * l * l    # 2-D: the node's cell area times h = 1 m; 3-D: the same number as a volume
for dim, s in ((2, 0.5), (2, 0.25), (2, 0.75), (3, 0.5), (3, 0.3)):
    rhoi = RHO_W * s
    m = rhoi * V
    R = math.sqrt(V / math.pi) if dim == 2 else (0.75 * V / math.pi) ** (1 / 3)
    t = depth_for(dim, s)
    d = t * R
    wplane = 2 * math.sqrt(R * R - d * d) if dim == 2 else math.pi * (R * R - d * d)
    kstiff = RHO_W * G * wplane
    period = 2 * math.pi * math.sqrt(m / kstiff)
    label = f"{dim}-D {'disk' if dim == 2 else 'sphere'}, rho_ice/rho_w = {s}"
    # equilibrium: critically damped by the linear drag (c = 2 sqrt(k m) at fraction s)
    ccrit = 2 * math.sqrt(kstiff * m) / s
    nsteps = int(8 * period / 1e-4)
    _, out = run(one(dim, -d + 0.2 * R), wd, {"dim": dim, "m": m, "rhoi": rhoi, "cl": ccrit,
                                               "steps": nsteps, "every": nsteps})
    yend = thermo(out)[-1]["v_y"]
    check(abs(-yend - d) < 1e-5 * R,
          f"{label}: equilibrium depth of the centre {-yend:+.6f} m vs analytic {d:+.6f} m "
          f"(R = {R:.5f} m, t = d/R = {t:+.5f}; tolerance 1e-5 R)")
    # small oscillation about the analytic equilibrium, no drag
    amp = 0.01 * R
    nsteps = int(4.5 * period / 1e-4)
    _, out = run(one(dim, -d + amp), wd, {"dim": dim, "m": m, "rhoi": rhoi, "cl": 0.0,
                                           "steps": nsteps, "every": 5})
    rows = thermo(out)
    ups = []
    for a, b in zip(rows, rows[1:]):
        ya, yb = a["v_y"] + d, b["v_y"] + d
        if ya < 0.0 <= yb:
            ups.append(a["Time"] + (b["Time"] - a["Time"]) * (-ya) / (yb - ya))
    per = (ups[-1] - ups[0]) / (len(ups) - 1) if len(ups) >= 2 else float("nan")
    check(abs(per / period - 1) < 0.01,
          f"{label}: heave period {per:.6f} s vs 2 pi sqrt(m/(rho_w g w)) = {period:.6f} s "
          f"({per / period - 1:+.1e}; tolerance 1%)")
    e = [r["v_et"] for r in rows]
    ek = max(r["c_ek"] for r in rows)
    check(max(e) - min(e) < 1e-4 * ek, f"{label}: ke + pe constant within {(max(e) - min(e)) / ek:.1e} of the peak ke")

# --- 3. drag: terminal velocities ----------------------------------------------------
DRAG = """
units si
dimension 2
boundary s s p
atom_style atomic
atom_modify map array
comm_modify cutoff 1.0
region box block -5 5 -5 5 -0.5 0.5
create_box 1 box
create_atoms 1 single 0.0 0.0 0.0 units box
mass 1 10.0
fix g all gravity 9.81 vector 0 -1 0
fix b all ice/buoyancy rho_w 1000 level ${level} rho_ice ${rhoi} drag ${cl} ${cq}
fix push all addforce ${fx} 0.0 0.0
fix 1 all nve
fix 2 all enforce2d
variable vx equal vx[1]
variable vy equal vy[1]
timestep 1.0e-3
thermo ${steps}
thermo_style custom step v_vx v_vy f_b[2] f_b[3] f_b[5]
thermo_modify norm no format float %.15g
run ${steps}
"""
m = 10.0
cases = [
    ("linear drag, pulled at 100 N, neutral and deep", dict(level=100, rhoi=1000, cl=50, cq=0, fx=100, steps=8000), 100 / 50, "x"),
    ("quadratic drag, pulled at 100 N, neutral and deep", dict(level=100, rhoi=1000, cl=0, cq=25, fx=100, steps=8000), math.sqrt(100 / 25), "x"),
    ("linear + quadratic, pulled at 100 N", dict(level=100, rhoi=1000, cl=20, cq=15, fx=100, steps=8000),
     (-20 + math.sqrt(20 * 20 + 4 * 15 * 100)) / (2 * 15), "x"),
    ("quadratic drag, sinking (rho_ice = 2 rho_w: net weight m g / 2)", dict(level=1000, rhoi=2000, cl=0, cq=4, fx=0, steps=8000),
     -math.sqrt(m * G / 2 / 4), "y"),
]
for label, v, vt, comp in cases:
    _, out = run(DRAG, wd, v)
    r = thermo(out)[-1]
    got = r["v_vx"] if comp == "x" else r["v_vy"]
    fd = r["f_b[2]"] if comp == "x" else r["f_b[3]"]
    fapplied = v["fx"] if comp == "x" else m * G / 2
    other = r["v_vy"] if comp == "x" else r["v_vx"]
    check(abs(got / vt - 1) < 1e-6 and abs(other) < 1e-9 and abs(abs(fd) / fapplied - 1) < 1e-6,
          f"{label}: terminal velocity {got:.8f} m/s vs analytic {vt:.8f} m/s; drag force {fd:.6f} N")
# half submerged: the drag is scaled by the submerged fraction 1/2
mh = 1000 * 0.5 * V
_, out = run(DRAG.replace("mass 1 10.0", f"mass 1 {mh}"), wd,
             dict(level=0, rhoi=500, cl=400, cq=0, fx=100, steps=32000))
r = thermo(out)[-1]
check(abs(r["v_vx"] / (100 / (400 * 0.5)) - 1) < 1e-6 and abs(r["v_vy"]) < 1e-6,
      f"half-submerged node (specific gravity 0.5, centre at the water line), CL = 400, pulled at 100 N: "
      f"terminal velocity {r['v_vx']:.8f} m/s = F/(CL f) = {100 / 200:.8f} m/s (f = 1/2)")

# --- 5. run in pieces, restart ---------------------------------------------------------
# Without drag the fix has no state: a split run is the continuous run, bit for bit. With
# drag, the setup of each run computes the drag from the full-step velocity v(t) (the steps
# use the half-step velocity, as fix viscous does), so a split run differs at O(dt^2).
REST_FIX = """fix g all gravity 9.81 vector 0 -1 0
fix b all ice/buoyancy rho_w 1000 level 0.0 rho_ice 500 drag ${cl} ${cq}
fix 1 all nve
fix 2 all enforce2d
variable y equal y[1]
variable vy equal vy[1]
thermo 500
thermo_style custom step v_y v_vy f_b[6]
thermo_modify norm no format float %.15g
"""
REST_HEAD = f"""units si
dimension 2
boundary s s p
atom_style atomic
atom_modify map array
comm_modify cutoff 1.0
region box block -5 5 -5 5 -0.5 0.5
create_box 1 box
create_atoms 1 single 0.0 0.3 0.0 units box
mass 1 {mh}
timestep 1.0e-4
"""
for cl, cq in ((0, 0), (30, 5)):
    dv = {"cl": cl, "cq": cq}
    _, oc = run(REST_HEAD + REST_FIX + "run 4000\n", wd, dv)
    _, op = run(REST_HEAD + REST_FIX + "run 1000\nrun 1000\nrun 2000\n", wd, dv)
    _, _ = run(REST_HEAD + REST_FIX + "run 2000\nwrite_restart buoy.restart\n", wd, dv)
    _, orr = run("read_restart buoy.restart\ncomm_modify cutoff 1.0\n" + REST_FIX + "run 2000\n", wd, dv)
    fc, fp, fr = thermo(oc)[-1], thermo(op)[-1], thermo(orr)[-1]
    ok_steps = fc["Step"] == fp["Step"] == fr["Step"] == 4000
    if cl == 0:
        check(ok_steps and fp["v_y"] == fc["v_y"] and fr["v_y"] == fc["v_y"] and fp["v_vy"] == fc["v_vy"] and fr["v_vy"] == fc["v_vy"],
              f"no drag: run 1000 + 1000 + 2000, and run 2000 + write_restart + read_restart + run 2000, "
              f"= run 4000 bit for bit (y = {fc['v_y']:.12f} m, vy = {fc['v_vy']:.3e} m/s)")
        continue
    at2000 = {int(r["Step"]): r["f_b[6]"] for r in thermo(oc)}[2000]
    first = thermo(orr)[0]
    check(first["Step"] == 2000 and abs(first["f_b[6]"] / at2000 - 1) < 1e-12,
          f"drag {cl} {cq}: dissipated energy read back from the restart file at step 2000: "
          f"{first['f_b[6]']:.9f} J = {at2000:.9f} J of the continuous run")
    dy = max(abs(fp["v_y"] - fc["v_y"]), abs(fr["v_y"] - fc["v_y"]))
    de = max(abs(fp["f_b[6]"] / fc["f_b[6]"] - 1), abs(fr["f_b[6]"] / fc["f_b[6]"] - 1))
    check(ok_steps and fc["f_b[6]"] > 1.0 and dy < 1e-8 and de < 1e-6,
          f"drag {cl} {cq}: pieces and restart vs continuous run: y within {dy:.1e} m (1e-8), dissipated energy "
          f"{fc['f_b[6]']:.9f} J within {de:.1e} relative (1e-6; kept in the restart file: "
          f"{fr['f_b[6]']:.9f} J after the restart)")

# --- 6. bad input ------------------------------------------------------------------------
BAD = """units si
dimension 2
boundary s s p
atom_style atomic
region box block -5 5 -5 5 -0.5 0.5
create_box 1 box
create_atoms 1 single 0.0 0.0 0.0 units box
mass 1 100.0
"""
GRAV = "fix g all gravity 9.81 vector 0 -1 0\n"
OK = "fix b all ice/buoyancy rho_w 1000 level 0 rho_ice 900"
bad = [
    ("negative water density", BAD + GRAV + "fix b all ice/buoyancy rho_w -1000 level 0 rho_ice 900\n", ["ice/buoyancy", "rho_w must be > 0", "-1000"]),
    ("negative ice density", BAD + GRAV + "fix b all ice/buoyancy rho_w 1000 level 0 rho_ice -900\n", ["ice/buoyancy", "rho_ice must be > 0"]),
    ("water density not a number", BAD + GRAV + "fix b all ice/buoyancy rho_w water level 0 rho_ice 900\n", ["ice/buoyancy", "rho_w must be a number", "water"]),
    ("missing arguments", BAD + GRAV + "fix b all ice/buoyancy rho_w 1000\n", ["ice/buoyancy", "rho_w RHO level Y0"]),
    ("no water line", BAD + GRAV + "fix b all ice/buoyancy rho_w 1000 rho_ice 900 radius 0.3\n", ["ice/buoyancy", "level Y0"]),
    ("no node volume", BAD + GRAV + "fix b all ice/buoyancy rho_w 1000 level 0 radius 0.3\n", ["ice/buoyancy", "rho_ice RHOI", "volume V"]),
    ("both volume and rho_ice", BAD + GRAV + OK + " volume 0.2\n", ["ice/buoyancy", "either rho_ice or volume"]),
    ("drag with one value", BAD + GRAV + OK + " drag 5\n", ["ice/buoyancy", "drag needs 2 value"]),
    ("negative drag", BAD + GRAV + OK + " drag 5 -1\n", ["ice/buoyancy", "CL and CQ must be >= 0"]),
    ("negative radius", BAD + GRAV + OK + " radius -0.3\n", ["ice/buoyancy", "radius must be > 0"]),
    ("unknown keyword", BAD + GRAV + OK + " waves 3\n", ["ice/buoyancy", "unknown keyword 'waves'"]),
    ("no fix gravity", BAD + OK + "\nrun 0\n", ["ice/buoyancy", "no fix gravity"]),
    ("gravity not vertical", BAD + "fix g all gravity 9.81 vector 1 0 0\n" + OK + "\nrun 0\n", ["ice/buoyancy", "must point along -y"]),
    ("two fix gravity", BAD + GRAV + "fix g2 all gravity 1.0 vector 0 -1 0\n" + OK + "\nrun 0\n", ["ice/buoyancy", "more than one fix gravity", "g G"]),
]
for label, deck, words in bad:
    rc, out = run(deck, wd, expect_ok=False, timeout=60)
    err = [x for x in out.splitlines() if x.startswith("ERROR")]
    msg = err[0] if err else "(no ERROR line)"
    crashed = rc < 0 or "Segmentation" in out or "signal" in out.lower()
    check(rc != 0 and not crashed and err and all(w.lower() in msg.lower() for w in words), f"bad input, {label}: rc {rc}, {msg}")
warn = [
    ("g keyword that disagrees with fix gravity", BAD + GRAV + OK + " g 9.7\nrun 0\n", ["ice/buoyancy", "g = 9.7 differs", "9.81"]),
    ("g keyword without fix gravity (allowed)", BAD + "fix down all addforce 0 -981 0\n" + OK + " g 9.81\nrun 0\n", None),
    # a water line outside the box that leaves every node fully submerged or dry (shrink-wrapped:
    # the box of the setup, i.e. around the atoms; fixed: the box given)
    ("water line above the (shrink-wrapped) box", BAD + GRAV + OK.replace("level 0", "level 50") + "\nrun 0\n",
     ["Fix ice/buoyancy b:", "level y = 50", "above the top of the box", "y from", "fully submerged"]),
    ("water line below the (fixed) box", BAD.replace("boundary s s p", "boundary f f p") + GRAV
     + OK.replace("level 0", "level -6") + "\nrun 0\n",
     ["Fix ice/buoyancy b:", "level y = -6", "below the bottom of the box", "y from -5 to 5", "dry"]),
    ("water line above the (fixed) box", BAD.replace("boundary s s p", "boundary f f p") + GRAV
     + OK.replace("level 0", "level 5.5") + "\nrun 0\n",
     ["Fix ice/buoyancy b:", "level y = 5.5", "above the top of the box", "y from -5 to 5", "fully submerged"]),
    # the line above the shrink-wrapped box (which ends at the node's centre) but through the
    # node (radius 0.19 m): the node floats partly submerged, no warning
    ("water line just above the shrink-wrapped box, through the node", BAD + GRAV + OK.replace("level 0", "level 0.1")
     + "\nrun 0\n", None),
]
for label, deck, words in warn:
    rc, out = run(deck, wd, expect_ok=False, timeout=60)
    w = [x for x in out.splitlines() if x.startswith("WARNING") and "ice/buoyancy" in x]
    if words:
        msg = w[0] if w else "(no WARNING)"
        check(rc == 0 and w and all(x.lower() in msg.lower() for x in words), f"{label}: rc {rc}, {msg}")
    else:
        check(rc == 0 and not w, f"{label}: rc {rc}, no warning")
finish()
