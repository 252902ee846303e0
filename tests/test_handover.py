"""Hand-over from bonds to contacts (ice/brittle + pair ice/contact), in a rubble run:
two irregular lattice floes (bonded within, not across) meet head-on at 4 m/s, break
into fragments that drift and collide. A broken bond whose atoms separate beyond
handover x r0 (and the contact distance) is removed at the next reneighbouring, and the
pair becomes an ordinary contact. Checked, on 1 and 2 MPI ranks (newton_bond on and off):
- bonds are removed (the thermo 'bonds' count falls), no atom is lost, no bond atoms are
  missing ('thermo_modify lost error lost/bond error'), and removed bonds still count as
  cracks (compute ice/cracks: broken bonds never decrease);
- energy: kinetic + bond + contact energy + what the bonds and contacts dissipated is
  conserved (within 1 %: velocity Verlet's error at each break, of order F v dt); at no
  step where bonds are removed does it rise by more than 1e-6 of the total (the hand-over
  creates no energy);
- 1 and 2 ranks give the same removals and energies;
- a restart half way (write_restart / read_restart) ends with the continuous run's bonds,
  cracks and energies."""
import math
from icetest import LATTICE, check, finish, run, thermo, workdir

wd = workdir("handover")
STEPS = 20000

DECK = """
variable nx index 24
variable ny index 12
variable newton index on
variable ft index 1.0e6
variable dt index 2.0e-5
variable v index 2.0
variable check index yes
units si
dimension 2
boundary s s p
atom_style bond
atom_modify map array
comm_modify vel yes
newton on ${newton}
variable ay equal sqrt(3.0)
lattice custom 1.0 a1 1.0 0.0 0.0 a2 0.0 ${ay} 0.0 a3 0.0 0.0 1.0 basis 0.0 0.0 0.0 basis 0.5 0.5 0.0
region ice block -0.25 $(v_nx-0.25) -0.25 $(v_ny/2-0.25) -0.5 0.5 units lattice
create_box 1 ice bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 10
create_atoms 1 region ice
mass 1 788.0
# two floes, bonded within each, none across: they meet head-on at 2 v
region rleft block INF $(v_nx/2-0.5) INF INF INF INF units box
group left region rleft
group right subtract all left
special_bonds lj 0.0 1.0 1.0 coul 0.0 1.0 1.0
pair_style zero 1.2
pair_coeff * *
create_bonds many left left 1 0.9 1.1
create_bonds many right right 1 0.9 1.1
displace_atoms all random 0.15 0.15 0.0 4871 units box
displace_atoms right move 0.6 0.0 0.0 units box    # a gap: no contact at the start
bond_style ice/brittle handover 1.2
bond_coeff 1 1.0e9 0.0 ${ft}
pair_style ice/contact
pair_coeff 1 1 kn 1.0e9 damp 2.0e4 mu 0.3 kt 5.0e8 d 1.0
comm_modify cutoff 3.0
neighbor 0.3 bin
neigh_modify delay 0 every 1 check ${check}
velocity left set ${v} 0.0 0.0 units box
velocity right set -${v} 0.0 0.0 units box
"""
# integration and the energy bookkeeping, shared by the fresh and the restarted runs
RUN = """
fix 1 all nve
fix 2 all enforce2d
compute cr all ice/cracks
compute ed all ice/energy
compute cp all pair ice/contact
compute eb all pe bond
compute ep all pe pair
variable etot equal ke+c_eb+c_ep+c_ed[3]+c_cp[1]+c_cp[2]
timestep ${dt}
thermo ${every}
thermo_style custom step atoms bonds c_cr[1] ke c_eb c_ep c_ed[3] c_cp[1] c_cp[2] v_etot
thermo_modify norm no format float %.15g lost error lost/bond error
run ${steps}
"""


def rubble(np, newton):
    rc, out = run(DECK + RUN, wd, {"newton": newton, "every": 1, "steps": STEPS}, np=np, expect_ok=False)
    return rc, out, thermo(out)


results = {}
for np, newton in ((1, "on"), (2, "on"), (2, "off")):
    rc, out, rows = rubble(np, newton)
    name = f"{np} rank(s), newton_bond {newton}"
    results[(np, newton)] = rows
    ok = rc == 0 and len(rows) > 10
    check(ok and "missing" not in out.lower(), f"{name}: ran to the end, no lost atoms, no bond atoms missing")
    if not ok:
        print(out[-3000:])
        continue
    natoms = {int(r["Atoms"]) for r in rows}
    b0, b1 = rows[0]["Bonds"], rows[-1]["Bonds"]
    broken = [r["c_cr[1]"] for r in rows]
    check(len(natoms) == 1 and b1 < b0 and all(y >= x for x, y in zip(broken, broken[1:])),
          f"{name}: {int(b0 - b1)} of {int(b0)} bonds removed at the hand-over, "
          f"{int(broken[-1])} counted broken at the end (never decreasing), atoms {natoms}")
    e = [r["v_etot"] for r in rows]
    scale = max(e)
    # the steps whose reneighbouring removed bonds, without a bond breaking in them
    # (breaking is a force discontinuity: velocity Verlet's energy error at a break
    # is of the order F v dt, a part in 1e2 of the energy the break releases)
    jumps = [e[i] - e[i - 1] for i in range(1, len(rows))
             if rows[i]["Bonds"] < rows[i - 1]["Bonds"] and rows[i]["c_cr[1]"] == rows[i - 1]["c_cr[1]"]]
    steady = sorted(abs(e[i] - e[i - 1]) for i in range(1, len(rows)))[len(rows) // 2]
    worst = max(jumps, default=float("inf"))
    check(len(jumps) >= 5 and worst <= 1e-6 * scale,
          f"{name}: at the {len(jumps)} steps with removals the total energy rose by at most "
          f"{worst / scale:+.2e} of {scale:.6g} J (median step-to-step change {steady / scale:.1e})")
    drift = (max(e) - min(e)) / scale
    check(drift < 1e-2, f"{name}: total energy incl. dissipation within {drift:.2e} over the run "
                        f"(bonds dissipated {rows[-1]['c_ed[3]']:.4g} J, contacts "
                        f"{rows[-1]['c_cp[1]'] + rows[-1]['c_cp[2]']:.4g} J; the drift comes from the "
                        f"{int(rows[-1]['c_cr[1]'])} breaks)")

# restart half way: the removed bonds, special lists, per-bond state and contact history
# come back from the restart file; the second half repeats the continuous run. Bonds are
# removed at reneighbourings, whose times a restart changes (the neighbour lists are built
# afresh): both runs reneighbour every step here, so that the counts can be compared
HALF = STEPS // 2
rc0, out0 = run(DECK + RUN, wd, {"every": HALF, "steps": STEPS, "check": "no"}, expect_ok=False)
rc1, out1 = run(DECK + RUN + "write_restart handover.restart\n", wd,
                {"every": HALF, "steps": HALF, "check": "no"}, expect_ok=False)
RESUME = """
read_restart handover.restart
comm_modify vel yes cutoff 3.0
neighbor 0.3 bin
neigh_modify delay 0 every 1 check no
variable dt index 2.0e-5
""" + RUN
rc2, out2 = run(RESUME, wd, {"every": 1000, "steps": HALF}, expect_ok=False)
rows2 = thermo(out2)
cont = thermo(out0)
if rc0 == 0 and rc1 == 0 and rc2 == 0 and rows2 and cont:
    end, ref = rows2[-1], cont[-1]
    rel = abs(end["v_etot"] - ref["v_etot"]) / ref["v_etot"]
    dke = abs(end["KinEng"] - ref["KinEng"]) / ref["KinEng"]
    check(end["Bonds"] == ref["Bonds"] and end["c_cr[1]"] == ref["c_cr[1]"] and dke < 1e-9 and rel < 1e-9,
          f"restart at step {HALF}: at step {STEPS} bonds {int(end['Bonds'])} (continuous {int(ref['Bonds'])}), "
          f"broken {int(end['c_cr[1]'])} ({int(ref['c_cr[1]'])}), kinetic energy within {dke:.1e}, total within {rel:.1e}")
else:
    check(False, f"restart at step {HALF}: the runs failed (rc {rc1}, {rc2})\n{out2[-2000:]}")

a, b = results.get((1, "on")), results.get((2, "on"))
if a and b and len(a) == len(b):
    same_bonds = all(x["Bonds"] == y["Bonds"] for x, y in zip(a, b))
    de = max(abs(x["v_etot"] - y["v_etot"]) for x, y in zip(a, b)) / max(r["v_etot"] for r in a)
    check(same_bonds and de < 1e-6, f"1 vs 2 ranks: the same bond counts at every sample, energies within {de:.1e}")
finish()
