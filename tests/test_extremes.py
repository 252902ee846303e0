"""ice/brittle at the extremes of its parameters, each case asserting a physical answer:
- k from 1e5 to 1e12 N/m and node masses from 1e-3 to 1e6 kg: the bond style's critical
  time step line is 2/sqrt(12 k/m) (6 bonds at an interior node), and a run at 0.25 of the
  regular lattice's dt_crit = sqrt(2/3) sqrt(m/k), with velocities scaled by sqrt(k/m),
  keeps its total energy (no damping) within velocity-Verlet's own fluctuation bound,
  (omega_max dt)^2 / 4 = 6.25 % at omega_max dt = 0.5, and to the same relative error for
  every (k, m): the dynamics only depend on t sqrt(k/m);
- velocities from 1e-5 to 10 m/s: a two-node bond vibrating with relative velocity v has
  amplitude v / omega, omega = sqrt(2 k / m), within 0.1 %;
- strength inf: nothing breaks however far a bond is stretched; a finite strength does break;
- 1e6 steps without damping: total energy stays within that bound and does not grow
  (the deviation in the last half of the run is no larger than 1.5 x that in the first)."""
VERLET = 0.5 ** 2 / 4    # (omega_max dt)^2 / 4 at dt = 0.25 dt_crit
import math
import re
from icetest import LATTICE, check, finish, run, thermo, two_atoms, workdir

wd = workdir("extremes")

# --- stiffness and mass ------------------------------------------------------------
SHAKE = LATTICE + """
mass 1 ${m}
variable vx atom ${vs}*random(-1,1,1234)
variable vy atom ${vs}*random(-1,1,4321)
velocity all set v_vx v_vy 0.0 units box
fix 1 all nve
fix 2 all enforce2d
thermo_style custom step pe ke etotal
thermo_modify norm no format float %.15g
timestep ${dt}
thermo 100
run 2000
"""
drifts = {}
for k in (1e5, 1e9, 1e12):
    for m in (1e-3, 788.0, 1e6):
        w = math.sqrt(k / m)
        dtc = math.sqrt(2.0 / 3.0) / w
        rc, out = run(SHAKE, wd, {"nx": 8, "ny": 8, "k": k, "m": m, "vs": 1e-4 * w, "dt": 0.25 * dtc}, expect_ok=False)
        rows = thermo(out)
        e = [r["TotEng"] for r in rows]
        line = re.search(r"critical time step \(safe bound[^=]*= ([0-9.eE+-]+)", out)
        bound = float(line.group(1)) if line else float("nan")
        want = 2.0 / math.sqrt(12.0 * k / m)
        ok = rc == 0 and len(e) == 21 and all(math.isfinite(x) for x in e)
        drift = max(abs(x - e[0]) for x in e) / e[0] if ok else float("inf")
        drifts[(k, m)] = drift
        check(ok and abs(bound / want - 1) < 1e-3 and drift < VERLET,
              f"k {k:.0e} N/m, m {m:.0e} kg: dt_crit bound {bound:.4g} s (2/sqrt(12k/m) = {want:.4g}), "
              f"energy within {drift:.3e} of its start over 2000 steps at 0.25 dt_crit (bound {VERLET:.4f})")
vals = list(drifts.values())
check(max(vals) - min(vals) <= 1e-6 + 1e-3 * max(vals),
      f"the same scaled dynamics for every k and m: energy drifts {min(vals):.6e} ... {max(vals):.6e}")

# --- velocities ---------------------------------------------------------------------
k, m = 1.0e9, 788.0
omega = math.sqrt(2.0 * k / m)
for v in (1e-5, 1e-3, 1e-1, 10.0):
    deck = two_atoms() + f"""
bond_style ice/brittle
bond_coeff 1 {k} 0 inf
group a2 id 2
velocity all set 0.0 0.0 0.0 units box
velocity a2 set {v} 0.0 0.0 units box
variable dr equal (x[2]-x[1])-1.0
compute cr all ice/cracks
fix 1 all nve
timestep {1.0 / omega / 50.0}
thermo 1
thermo_style custom step v_dr c_cr[1]
thermo_modify norm no format float %.15g
run 400
"""
    rc, out = run(deck, wd, {}, expect_ok=False)
    rows = thermo(out)
    amp = max(abs(r["v_dr"]) for r in rows) if rows else float("nan")
    want = v / omega
    check(rc == 0 and abs(amp / want - 1) < 1e-3 and rows[-1]["c_cr[1]"] == 0,
          f"v = {v:g} m/s: amplitude {amp:.6e} m, v/omega = {want:.6e} m, error {amp / want - 1:+.2e}; unbroken")

# --- strength inf against a finite one ------------------------------------------------
for ft, want_broken in (("inf", 0), ("1e6", 1)):
    deck = two_atoms() + f"""
bond_style ice/brittle
bond_coeff 1 1e9 0 {ft}
group a2 id 2
velocity a2 set 100.0 0.0 0.0 units box
compute cr all ice/cracks
fix 1 all nve
timestep 1e-5
thermo 100
thermo_style custom step c_cr[1]
thermo_modify norm no
run 1000
"""
    rc, out = run(deck, wd, {}, expect_ok=False)
    rows = thermo(out)
    check(rc == 0 and rows and rows[-1]["c_cr[1]"] == want_broken,
          f"Ft = {ft}, pulled apart at 100 m/s (peak force ~6e7 N): {int(rows[-1]['c_cr[1]']) if rows else '?'} broken")

# --- 1e6 steps -------------------------------------------------------------------------
m = 788.0
dtc = math.sqrt(2.0 / 3.0) * math.sqrt(m / 1e9)
LONG = LATTICE + """
variable vx atom 0.01*random(-1,1,1234)
variable vy atom 0.01*random(-1,1,4321)
velocity all set v_vx v_vy 0.0 units box
fix 1 all nve
fix 2 all enforce2d
thermo_style custom step pe ke etotal
thermo_modify norm no format float %.15g
timestep ${dt}
thermo 100000
run 1000000
"""
rc, out = run(LONG, wd, {"nx": 6, "ny": 6, "dt": 0.25 * dtc}, expect_ok=False)
e = [r["TotEng"] for r in thermo(out)]
drift = max(abs(x - e[0]) for x in e) / e[0] if e else float("inf")
first = max(abs(x - e[0]) for x in e[:6]) if e else 0.0
last = max(abs(x - e[0]) for x in e[6:]) if e else float("inf")
check(rc == 0 and len(e) == 11 and drift < VERLET and last <= 1.5 * first,
      f"1e6 steps at 0.25 dt_crit, no damping: total energy within {drift:.2e} of its start "
      f"({e[0] if e else 0:.6g} J; bound {VERLET:.4f}), deviation {first:.3g} J in the first half, "
      f"{last:.3g} J in the last")
finish()
