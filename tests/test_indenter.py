"""fix ice/indenter and fix ice/drive.
- one node pressed onto a segment: force K delta, output = force ON the structure,
  one node in contact, energy K delta^2/2 through fix_modify energy yes;
- a lattice driven (fix ice/drive) against a wide segment gives the same force, step by
  step, as LAMMPS's own fix wall/region (harmonic, epsilon = K/2, cutoff = R) on a block
  region with the same face;
- ice/drive: the driven nodes follow the (ramped) velocity exactly, its reaction force is
  the force of the ice on them, and its work equals bond + kinetic energy of an elastic
  lattice (b = 0) within 1e-3;
- restart: a moving segment stays where it was (restarted force = continuous force);
- the contact law's keywords (the grammar of pair_coeff ice/contact): kt defaults to
  kn/2 and is used only with mu > 0, keywords in any order.
"""
import os
from icetest import LATTICE, check, finish, run, thermo, workdir

wd = workdir("indenter")

# --- one node ----------------------------------------------------------------
ONE = """
units si
dimension 2
boundary s s p
atom_style atomic
region box block -5 5 -5 5 -0.5 0.5
create_box 1 box
create_atoms 1 single 0.3 0.45 0.0 units box
mass 1 1.0
fix ind all ice/indenter segment -1.0 0.0 2.0 0.0 kn 1.0e6 radius 0.5
fix_modify ind energy yes
thermo_style custom step pe f_ind[1] f_ind[2] f_ind[4] f_ind
thermo_modify format float %.15g
run 0
"""
_, out = run(ONE, wd)
r = thermo(out)[-1]
check(abs(r["f_ind[2]"] + 1.0e6 * 0.05) < 1e-6 and abs(r["f_ind[1]"]) < 1e-6,
      f"node 0.05 m into the segment: force on the structure ({r['f_ind[1]']:g}, {r['f_ind[2]']:g}) N = (0, -K delta)")
check(r["f_ind[4]"] == 1.0, "one node in contact")
check(abs(r["PotEng"] - 0.5 * 1.0e6 * 0.05 ** 2) < 1e-9 and abs(r["f_ind"] - r["PotEng"]) < 1e-12,
      f"energy K delta^2/2 = {r['PotEng']:g} J in pe (fix_modify energy yes)")

# --- against fix wall/region ----------------------------------------------------
SHEET = LATTICE + """
variable ylo equal $(bound(all,ymin))
variable ytop equal $(bound(all,ymax))-0.3
region rtop block INF INF ${ytop} INF INF INF units box
group top region rtop
group ice subtract all top
fix drive top ice/drive 0.0 -0.1 NULL ramp 0.05
fix 1 ice nve
fix 2 all enforce2d
timestep 1.0e-4
"""
common = {"jitter": 0.15, "b": 2.8e4, "ft": "inf", "nx": 12, "ny": 10}
ours = SHEET + """
fix wall ice ice/indenter segment -100 $(v_ylo-0.5) 100 $(v_ylo-0.5) kn 1.0e9 radius 0.5
variable fw equal f_wall[2]
thermo 20
thermo_style custom step v_fw f_drive[2]
thermo_modify format float %.15g
run 2000
"""
lmps = SHEET + """
region wallreg block INF INF $(v_ylo-0.5) INF INF INF units box
fix wall ice wall/region wallreg harmonic 5.0e8 1.0 0.5
variable fw equal f_wall[2]
thermo 20
thermo_style custom step v_fw f_drive[2]
thermo_modify format float %.15g
run 2000
"""
_, o1 = run(ours, wd, common)
_, o2 = run(lmps, wd, common)
a, b = thermo(o1), thermo(o2)
# LAMMPS's wall/region does not report its force here (its vector stayed 0); the
# reaction on the driven row, which follows from the whole trajectory, is compared
peak = max(abs(x["f_drive[2]"]) for x in a)
d = max(abs(x["f_drive[2]"] - y["f_drive[2]"]) for x, y in zip(a, b))
mech = max(abs(x["v_fw"] + x["f_drive[2]"]) for x in a[-10:]) / peak
check(len(a) == len(b) == 101 and peak > 1e5, f"lattice pushed onto the wall: peak force {peak:.4e} N")
check(d <= 1e-8 * peak, f"same run with ice/indenter and with fix wall/region harmonic: reaction on the driven row "
      f"agrees within {d:.2e} N at every output")
check(mech < 0.05, f"force on the indenter balances the drive's reaction (quasi-static, within {mech:.1%})")

# --- ice/drive: exact motion, reaction, work -------------------------------------
drive = LATTICE + """
variable ytop equal $(bound(all,ymax))-0.3
variable ybot equal $(bound(all,ymin))+0.3
region rtop block INF INF ${ytop} INF INF INF units box
region rbot block INF INF INF ${ybot} INF INF units box
group top region rtop
group bot region rbot
group ice subtract all top bot
fix pull top ice/drive NULL 0.2 NULL ramp 0.02
fix hold bot ice/drive 0.0 0.0 NULL
fix 1 ice nve
fix 2 all enforce2d
compute eb all pe bond
compute ek all ke
variable ytopm equal xcm(top,y)
timestep 1.0e-4
thermo 100
thermo_style custom step time v_ytopm f_pull[2] f_pull[4] f_hold[4] c_eb c_ek
thermo_modify norm no format float %.15g
run 1000
"""
_, out = run(drive, wd, {"jitter": 0.15, "b": 0.0, "ft": "inf", "nx": 12, "ny": 10})
rows = thermo(out)
y0 = rows[0]["v_ytopm"]
ok = True
for r in rows:
    t = r["Time"]
    disp = 0.2 * (t * t / (2 * 0.02) if t < 0.02 else t - 0.01)
    ok &= abs(r["v_ytopm"] - y0 - disp) < 1e-9
check(ok, "driven row follows v(t) = 0.2 min(1, t/0.02) m/s exactly")
last = rows[-1]
wtot = last["f_pull[4]"] + last["f_hold[4]"]
stored = last["c_eb"] + last["c_ek"] - rows[0]["c_ek"]
check(last["f_pull[2]"] < 0 and abs(wtot - stored) <= 1e-3 * stored,
      f"work of the drives {wtot:.6e} J = bond + kinetic energy {stored:.6e} J (reaction {last['f_pull[2]']:.4e} N)")

# --- restart keeps a moving segment where it was -----------------------------------
MOVE = "fix ind all ice/indenter segment -100 -0.8 100 -0.8 kn 1.0e9 radius 0.5 move 0.0 2.0 0.0\n"
TAIL = """fix 1 all nve
fix 2 all enforce2d
thermo 100
thermo_style custom step f_ind[2] f_ind[4]
thermo_modify norm no format float %.15g
"""
base = LATTICE + "timestep 1.0e-4\n" + MOVE + TAIL
v = {"nx": 12, "ny": 10, "b": 0.0}
_, oc = run(base + "run 1200\n", wd, v)
_, _ = run(base + "run 600\nwrite_restart mov.restart\n", wd, v)
_, ob = run("read_restart mov.restart\nneighbor 0.3 bin\nneigh_modify delay 0 every 1 check yes\n"
            "comm_modify cutoff 3.0\n" + MOVE + TAIL + "run 600\n", wd, {})
cont = {int(r["Step"]): r["f_ind[2]"] for r in thermo(oc)}
rest = {int(r["Step"]): r["f_ind[2]"] for r in thermo(ob)}
steps = sorted(s for s in rest if s in cont)
touching = [s for s in steps if cont[s] != 0.0]
check(len(steps) == 7 and touching and all(abs(cont[s] - rest[s]) <= 1e-10 * abs(cont[s]) for s in steps),
      f"moving segment after restart: force at steps {steps[0]}-{steps[-1]} equals the continuous run's within 1e-10 "
      f"(in contact at {len(touching)} of them, e.g. {cont[touching[0]] if touching else 0:.6e} N)")
# --- the contact law's grammar (shared with pair_coeff of ice/contact) -----------
# a node pressed onto the segment and pulled along it, with damping and friction
SLIDE = """
units si
dimension 2
boundary s s p
atom_style atomic
region box block -5 5 -5 5 -0.5 0.5
create_box 1 box
create_atoms 1 single 0.0 0.45 0.0 units box
mass 1 788.0
comm_modify cutoff 2.0
fix ind all ice/indenter segment -3.0 0.0 3.0 0.0 {law}
fix push all addforce 1.0e4 -1.0e5 0.0
fix 1 all nve
fix 2 all enforce2d
velocity all set 0.5 -0.3 0.0
timestep 1.0e-3
thermo 50
thermo_style custom step f_ind[1] f_ind[2] f_ind[5]
thermo_modify format float %.17g
run 400
"""


def slide(law):
    _, out = run(SLIDE.format(law=law), wd)
    rows = thermo(out)
    assert len(rows) == 9, out
    return rows


ref = slide("kn 1.0e6 radius 0.5 damp 5.6e4 mu 0.3 kt 5.0e5")
check(slide("kn 1.0e6 radius 0.5 damp 5.6e4 mu 0.3") == ref,
      "kt defaults to kn/2: the same run as with kt = 5e5 given, bit for bit")
check(slide("radius 0.5 mu 0.3 kn 1.0e6 damp 5.6e4") == ref, "the keywords in any order: the same run")
nofric = slide("kn 1.0e6 radius 0.5 damp 5.6e4")
check(abs(ref[-1]["f_ind[1]"]) > 1e3, f"with mu 0.3 the node feels friction (force along the segment {ref[-1]['f_ind[1]']:.6g} N)")
check(slide("kn 1.0e6 radius 0.5 damp 5.6e4 mu 0 kt 3.0e5") == nofric and abs(nofric[-1]["f_ind[1]"]) < 1e-9,
      "mu 0 with a kt given: no friction, the same run as without mu")
check(slide("kn 1.0e6 radius 0.5 damp 5.6e4 mu 0.3 kt 0") == nofric, "kt 0: no tangential spring, no friction")

finish()
