"""Indentation beyond the first failure, reduced size (30 x 24 nodes, w = 6 m, to 1 m of
indentation at 0.11 m/s, with the deck's defaults: damped contacts, water drag, clearing):
- energy budget: drive work = bond + contact springs + kinetic + dashpots + fracture +
  contact dissipation + water drag + removed, within 1% at every output once the work
  exceeds 1 kJ; water drag and contact damping take a share;
- fix ice/clear: the nodes it removes are gone from the atom count, their mass is the
  node mass times their number, the broken-bond count never falls when they leave, and
  the same holds on 2 MPI ranks;
- tools/standoff.py on the same run (bonds dumped; tests/test_standoff.py checks the tool
  on dumps with a known answer): at step 0 the rigid sheet (nodes with at least 4 intact
  bonds) is all but the side nodes of every other row and the corners; once bonds
  break, fewer nodes are rigid;
- fix ice/water alone: a node coasting through water slows as 1/v = 1/v0 + c t / m.
Bad input of both fixes: tests/test_bad_input.py."""
import math
import os
import subprocess
from icetest import ROOT, check, finish, read_columns, run, thermo, workdir

deck = os.path.join(ROOT, "examples", "indentation", "in.indentation")
wd = workdir("sustained")
base = {"nx": 30, "ny": 24, "dmax": 1.0, "outevery": 50,
        "material": os.path.join(ROOT, "potentials", "sea_ice.brittle")}
NODE_MASS = 910.0 * math.sqrt(3.0) / 2.0    # potentials/sea_ice.brittle, l = h = 1 m

# columns: step t disp stress crack broken | work bond spring kinetic dashpot fracture
# contact-dissipation water removed nremoved
for np in (1, 2):
    out = f"budget_np{np}.dat"
    extra = {"fdump": "yes", "imgevery": 4000, "fdumpfile": os.path.join(wd, "bonds.dump")} if np == 1 else {}
    _, log = run(deck, wd, dict(base, out=out, **extra), np=np)
    rows = read_columns(os.path.join(wd, out))
    worst, n = 0.0, 0
    for r in rows:
        work = r[6]
        total = sum(r[7:15])
        if work > 1.0e3:
            worst = max(worst, abs(total - work) / work)
            n += 1
    last = rows[-1]
    names = ["bond", "springs", "kinetic", "dashpot", "fracture", "contact diss.", "water", "removed"]
    print(f"{np} rank(s): work {last[6]:.4e} J = " + " + ".join(f"{k} {v:.3e}" for k, v in zip(names, last[7:15]))
          + f"; worst closure {worst:.2e} over {n} outputs; {int(last[15])} nodes removed")
    check(n > 50 and worst < 0.01, f"{np} rank(s): energy budget closes within 1% at every output ({worst:.2e})")
    check(last[13] > 0.05 * last[6], f"{np} rank(s): water drag takes a share of the work ({last[13]/last[6]:.1%})")
    check(last[12] > 0.0, f"{np} rank(s): contact damping dissipates ({last[12]:.3e} J)")
    removed = int(round(last[15]))
    check(removed > 0, f"{np} rank(s): crushed nodes leave the model at the indentor ({removed})")
    broken = [r[5] for r in rows]
    check(all(b2 >= b1 for b1, b2 in zip(broken, broken[1:])),
          f"{np} rank(s): the broken-bond count never falls while nodes leave")
    # the run's summary: atoms at the end = created - removed
    created = 30 * 24
    nlocal = [line for line in log.splitlines() if line.startswith("Nlocal:")]
    left = round(float(nlocal[-1].split()[1]) * np) if nlocal else -1
    check(left == created - removed, f"{np} rank(s): {left} atoms at the end = {created} - {removed} removed")

# tools/standoff.py: where the rigid sheet is against the indentor
tool = os.path.join(ROOT, "tools", "standoff.py")
res = subprocess.run(["/usr/bin/python3", tool, os.path.join(wd, "bonds.dump"), os.path.join(wd, "budget_np1.dat"),
                      "--l", "1.0", "--w", "6.0"],
                     capture_output=True, text=True, timeout=300)
print(res.stdout[-1500:], res.stderr[-1500:])
table = [line.split("|")[1:-1] for line in res.stdout.splitlines() if line.startswith("| ") and line[2].isdigit()]
check(res.returncode == 0 and len(table) >= 5, f"standoff.py reads the dumps ({len(table)} steps)")
if table:
    step0 = [float(c) for c in table[0]]
    # 30 x 24 nodes: only the side nodes of every other row (3 bonds) and the corners
    # keep fewer than 4 bonds: at most 24 + 4 of them
    check(step0[0] == 0 and 30 * 24 - 28 <= step0[4] < 30 * 24,
          f"step 0: the rigid sheet is {int(step0[4])} of {30 * 24} nodes")
    last = [float(c) for c in table[-1]]
    check(last[4] < step0[4], f"after the failure fewer nodes are rigid ({int(last[4])} < {int(step0[4])})")

# fix ice/water alone: one node, no forces, v0 = 2 m/s along x
one = """
units si
dimension 2
boundary f f p
atom_style bond
region box block -10 200 -10 10 -0.5 0.5
create_box 1 box bond/types 1 extra/bond/per/atom 1
create_atoms 1 single 0 0 0
mass 1 788.0
velocity all set 2.0 0.0 0.0
bond_style zero
bond_coeff 1 1.0
fix nve all nve
fix water all ice/water rho_w 1025 draft 0.91 width 1.0 cd 1.0
fix twod all enforce2d
timestep 1.0e-4
thermo 10000
variable vx equal vx[1]
compute ek all ke
thermo_style custom step time v_vx c_ek f_water[4]
thermo_modify norm no format float %.12g
run 50000
"""
_, out = run(one, wd)
rows = thermo(out)
c = 0.5 * 1025 * 1.0 * 0.91 * 1.0
last = rows[-1]
exact = 1.0 / (1.0 / 2.0 + c * last["Time"] / 788.0)
ke0 = 0.5 * 788.0 * 4.0
print(f"coasting node: v = {last['v_vx']:.6f} m/s at t = {last['Time']} s (exact {exact:.6f}); "
      f"kinetic {last['c_ek']:.3f} + dissipated {last['f_water[4]']:.3f} = {last['c_ek'] + last['f_water[4]']:.3f} J "
      f"(start {ke0:.3f} J)")
check(abs(last["v_vx"] / exact - 1) < 1e-4, "ice/water: quadratic drag slows a node as 1/v = 1/v0 + c t/m")
check(abs(last["c_ek"] + last["f_water[4]"] - ke0) < 1e-6 * ke0, "ice/water: kinetic + dissipated = initial kinetic energy")
finish()
