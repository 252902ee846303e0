"""MPI: 2 ranks give the same E and nu as 1 rank (1e-6 relative) in the uniaxial run,
and fracturing runs on 2 ranks lose no atom and no bond and never stop with
'Bond atoms missing' (newton_bond on and off)."""
import os
from icetest import FRACTURE, ROOT, check, finish, run, thermo, values, workdir

wd = workdir("mpi")
deck = os.path.join(ROOT, "examples", "uniaxial", "in.uniaxial")
material = os.path.join(ROOT, "potentials", "sea_ice.brittle")
res = {}
for np in (1, 2):
    _, out = run(deck, wd, {"material": material, "out": f"np{np}.dat"}, np=np)
    res[np] = values(out, "ICELATTICE uniaxial:")
    print(f"{np} rank(s): E = {res[np]['E']:.10e} Pa, nu = {res[np]['nu']:.10f}")
for q in ("E", "nu"):
    rel = abs(res[2][q] / res[1][q] - 1)
    check(rel < 1e-6, f"uniaxial {q}: 2 ranks vs 1 rank relative difference {rel:.2e} < 1e-6")

# visco-elastic uniaxial run: the end-of-loading stress on 1 and 2 ranks
ve = os.path.join(ROOT, "potentials", "sea_ice.viscoelastic")
vres = {}
for np in (1, 2):
    _, out = run(deck, wd, {"material": ve, "nx": 30, "ny": 24, "rate": 1e-2, "emax": 0.02, "thold": 0,
                            "out": f"ve_np{np}.dat"}, np=np)
    vres[np] = values(out, "ICELATTICE uniaxial: end of loading:")["stress"]
rel = abs(vres[2] / vres[1] - 1)
check(rel < 1e-6, f"viscoelastic uniaxial: stress {vres[2]:.10e} Pa on 2 ranks vs {vres[1]:.10e} Pa on 1, relative {rel:.1e}")

for newton in ("on", "off"):
    counts = {}
    for np in (1, 2):
        rc, out = run(FRACTURE + "run ${steps}\n", wd,
                      {"newton": newton, "b": 2.8e4, "ft": 3.0e5, "vpull": 0.3, "steps": 4000}, np=np,
                      expect_ok=False)
        rows = thermo(out)
        label = f"fracture, newton_bond {newton}, {np} rank(s)"
        check(rc == 0 and "Bond atoms missing" not in out and "ERROR" not in out, f"{label}: runs to the end (rc {rc})")
        if not rows:
            continue
        n_at, n_b = rows[0]["Atoms"], rows[0]["Bonds"]
        check(all(r["Atoms"] == n_at and r["Bonds"] == n_b for r in rows), f"{label}: no atom or bond lost ({int(n_at)} atoms, {int(n_b)} bonds)")
        check(all(r["c_cr[1]"] + r["c_cr[3]"] == n_b for r in rows), f"{label}: broken + intact = bonds")
        counts[np] = rows[-1]["c_cr[1]"]
        print(f"{label}: {int(counts[np])} broken bonds at the end")
    if len(counts) == 2:
        check(counts[2] > 0 and abs(counts[2] - counts[1]) <= 0.02 * counts[1],
              f"fracture, newton_bond {newton}: broken bonds on 2 ranks {int(counts[2])} vs 1 rank {int(counts[1])} (within 2%)")

# a spinning sheet: nodes cross the boundary between the two ranks' subdomains many
# times (bonds and their state migrate), and centrifugal tension breaks bonds
SPIN = FRACTURE.split("variable vpull")[0] + """
variable xc equal xcm(all,x)
variable yc equal xcm(all,y)
variable vx atom -${omega}*(y-v_yc)
variable vy atom ${omega}*(x-v_xc)
velocity all set v_vx v_vy 0.0 units box
fix 1 all nve
fix 2 all enforce2d
compute cr all ice/cracks
timestep 1.0e-4
thermo 500
thermo_style custom step atoms bonds c_cr[1] c_cr[2] c_cr[3] pe ke
thermo_modify norm no format float %.15g lost error
run 20000
"""
for newton, style in (("on", "ice/brittle"), ("off", "ice/brittle"), ("on", "ice/viscoelastic"), ("off", "ice/viscoelastic")):
    rc, out = run(SPIN, wd, {"newton": newton, "b": 2.8e4, "ft": 2.0e5, "omega": 2.5, "style": style,
                             "coeffs": "1e9 1.9e7 3 2e5"}, np=2, expect_ok=False)
    rows = thermo(out)
    label = f"spinning sheet, {style}, newton_bond {newton}, 2 ranks"
    check(rc == 0 and "Bond atoms missing" not in out and "ERROR" not in out and len(rows) > 1,
          f"{label}: runs to the end (rc {rc})")
    if rows:
        n_at, n_b = rows[0]["Atoms"], rows[0]["Bonds"]
        check(all(r["Atoms"] == n_at and r["Bonds"] == n_b for r in rows), f"{label}: no atom or bond lost")
        check(all(r["c_cr[1]"] + r["c_cr[3]"] == n_b for r in rows), f"{label}: broken + intact = bonds")
        check(rows[-1]["c_cr[1]"] > 100, f"{label}: the sheet fractures and fragments fly apart")
        print(f"{label}: {int(rows[-1]['c_cr[1]'])} of {int(n_b)} bonds broken after 20000 steps (2 s, {2.5*2/6.283:.2f} turns)")
finish()
