"""bond_style ice/coulomb on a jittered lattice (l = 1 m, +-0.15 l, 30 x 30 nodes, the
material sets' dashpot), loaded slowly between its top and bottom rows (free in x): uniaxial compression fails at sigma_c
within 10 %, in crushing ([5] of compute ice/cracks), and the load lasts past the peak;
uniaxial tension fails at sigma_t within 10 %, in tension only; the energy balance closes
(work of the top row = bond + kinetic + dissipated + released); restart reproduces a
continuous run bit for bit (b = 0: crushing, softening and the node stresses carried);
1 and 2 MPI ranks give the same failure; bad coefficients stop with a clear error."""
import os
from icetest import LATTICE, check, finish, resumed, run, thermo, workdir

wd = workdir("coulomb")
SIGT, SIGC, MU, GF = 0.4e6, 3.2e6, 0.7, 54.1
K = 1.0e9
DECK = LATTICE + """
variable rate index 0.0024
variable emax index 0.004
variable ytop0 equal $(bound(all,ymax))-0.3
region rtop block INF INF ${ytop0} INF INF INF units box
region rbot block INF INF INF $(bound(all,ymin)+0.3) INF INF units box
group top region rtop
group bot region rbot
variable H0 equal $(xcm(top,y)-xcm(bot,y))
variable vtop equal ${rate}*${H0}
fix 1 all nve
fix 2 all enforce2d
fix ftop top setforce NULL 0.0 0.0
fix fbot bot setforce NULL 0.0 0.0
velocity top set NULL $(-v_vtop) NULL units box
compute cr all ice/cracks
compute ed all ice/energy
compute eb all pe/atom bond
compute ebs all reduce sum c_eb
variable stress equal f_ftop[2]/((${nx}-0.5)*1.0)
variable power equal f_ftop[2]*v_vtop
variable every index 100
timestep 1.78e-4
thermo ${every}
thermo_style custom step v_stress c_cr[1] c_cr[4] c_cr[5] pe ke c_ed[1] c_ed[2] v_power
thermo_modify norm no format float %.15g lost error
"""
COEFFS = f"{K} 2.8e4 {SIGT} {SIGC} {MU} {GF} 1"    # the dashpot of the material sets
COEFFS0 = f"{K} 0 {SIGT} {SIGC} {MU} {GF} 1"       # without it (restart: bit for bit)
common = {"style": "ice/coulomb", "coeffs": COEFFS, "nx": 30, "ny": 30}


def loaded(rate, steps, np=1, every=100):
    _, out = run(DECK + f"run {steps}\n", wd, dict(common, rate=rate, every=every), np=np)
    return thermo(out), out


# compression, every step for the energy balance
rows, _ = loaded(0.0024, 8000, every=1)
work, dt = 0.0, 1.78e-4
for r0_, r1_ in zip(rows, rows[1:]):
    work += 0.5 * (r0_["v_power"] + r1_["v_power"]) * dt
end = rows[-1]
budget = end["PotEng"] + end["KinEng"] - rows[0]["KinEng"] + end["c_ed[1]"] + end["c_ed[2]"]
print(f"energy: work of the top row {work:.6g} J; bond {end['PotEng']:.6g} + kinetic {end['KinEng'] - rows[0]['KinEng']:.4g} "
      f"+ dashpots {end['c_ed[1]']:.6g} + crushing and fracture {end['c_ed[2]']:.6g} = {budget:.6g} J")
check(abs(budget - work) < 0.01 * work and end["c_ed[2]"] > 0.05 * work,
      f"the energy balance closes within 1 % ({(budget - work) / work * 100:+.2f} %), with the crushing term in it")
peak = max(r["v_stress"] for r in rows)
end = rows[-1]
print(f"compression: peak {peak / 1e6:.3f} MPa = {peak / SIGC:.3f} sigma_c; at the end {end['c_cr[1]']:.0f} broken, "
      f"{end['c_cr[4]']:.0f} in tension, {end['c_cr[5]']:.0f} crushed, stress {end['v_stress'] / 1e6:.3f} MPa")
check(abs(peak / SIGC - 1) < 0.10, f"uniaxial compression fails at sigma_c within 10 % ({peak / SIGC:.3f})")
check(end["c_cr[5]"] >= 0.9 * end["c_cr[1]"] > 0, "it fails in crushing (compute ice/cracks [5] >= 0.9 [1])")
check(end["v_stress"] > 0.8 * peak, f"the load lasts past the peak ({end['v_stress'] / peak:.2f} of it at the end)")

# tension
rows, _ = loaded(-0.0024, 4000)
peak = -min(r["v_stress"] for r in rows)
end = rows[-1]
print(f"tension: peak {peak / 1e6:.3f} MPa = {peak / SIGT:.3f} sigma_t; {end['c_cr[1]']:.0f} broken, {end['c_cr[5]']:.0f} crushed")
check(abs(peak / SIGT - 1) < 0.10, f"uniaxial tension fails at sigma_t within 10 % ({peak / SIGT:.3f})")
check(end["c_cr[1]"] > 0 and end["c_cr[5]"] == 0 and end["c_cr[4]"] == end["c_cr[1]"], "it fails in tension only ([4] = [1], [5] = 0)")

# restart: N + N steps against 2N, b = 0
N = 2500
rcommon = dict(common, coeffs=COEFFS0, rate=0.006)
dump = "write_dump all custom {} id x y vx vy modify sort id format float %.17g\n"
_, out_c = run(DECK + f"run {2 * N}\n" + dump.format("continuous.dump"), wd, rcommon)
_, out_a = run(DECK + f"run {N}\nwrite_restart half.restart\n", wd, rcommon)
second = resumed("half.restart", N, setforce="NULL 0.0 0.0", thermo_style="step c_cr[1] c_cr[4] c_cr[5] pe ke", every=100) + \
    dump.format("restarted.dump")
_, out_b = run(second, wd, {})


def load(name):
    lines = open(os.path.join(wd, name)).read().splitlines()
    i = [k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS")][0]
    return {int(w.split()[0]): w.split()[1:] for w in lines[i + 1:]}


a, b = load("continuous.dump"), load("restarted.dump")
ra, rb, rc = thermo(out_a)[-1], thermo(out_b)[-1], thermo(out_c)[-1]
print(f"restart: broken {ra['c_cr[1]']:.0f} at step {N}; at {2 * N} continuous {rc['c_cr[1]']:.0f} "
      f"({rc['c_cr[5]']:.0f} crushed), restarted {rb['c_cr[1]']:.0f} ({rb['c_cr[5]']:.0f})")
check(rc["c_cr[1]"] > ra["c_cr[1]"] > 0, "bonds fail before and after the restart")
check(a == b and rb["c_cr[5]"] == rc["c_cr[5]"], "restart reproduces the continuous run bit for bit")

# 1 and 2 ranks
r1, _ = loaded(0.0024, 7500)
r2, _ = loaded(0.0024, 7500, np=2)
p1, p2 = max(r["v_stress"] for r in r1), max(r["v_stress"] for r in r2)
print(f"1 rank: peak {p1:.10g} Pa, {r1[-1]['c_cr[1]']:.0f} broken; 2 ranks: peak {p2:.10g} Pa, {r2[-1]['c_cr[1]']:.0f} broken")
check(abs(p1 - p2) <= 1e-6 * p1 and abs(r1[-1]["c_cr[1]"] - r2[-1]["c_cr[1]"]) <= 0.01 * r1[-1]["c_cr[1]"],
      "1 and 2 MPI ranks: the same peak (1e-6) and broken bonds (1 %)")

# bad coefficients
for label, coeffs, words in [
        ("negative sigma_c", f"{K} 0 {SIGT} -1 {MU} {GF} 1", ["sigma_c", "must be > 0"]),
        ("missing h", f"{K} 0 {SIGT} {SIGC} {MU} {GF}", ["expected", "k b sigma_t sigma_c mu G_F h"]),
        ("negative mu", f"{K} 0 {SIGT} {SIGC} -0.5 {GF} 1", ["mu", "must be >= 0"])]:
    rc_, out = run(LATTICE + "run 0\n", wd, dict(common, coeffs=coeffs), expect_ok=False)
    check(rc_ != 0 and all(w in out for w in words), f"bad coefficients ({label}) stop with a clear error")
finish()
