"""A new bond law is one new file: tests/newlaw/bond_ice_testlaw.cpp, a throwaway law built
into a test binary (lmp_ice_newlaw) with one registration line, declares its coefficients
(k c smax), its own per-bond value (fmax), a force that is not along the bond (a dashpot on
the whole relative velocity) and a per-atom input (the node stress of the last step, for its
breaking rule). Checked here: no file of the package names it; its force vector and virial
are those of the dashpot's analytic force; without the dashpot it gives ice/brittle's
trajectory; it breaks bonds on the stress; restart reproduces a continuous run bit for bit
(the per-bond values and the per-atom input go into the restart file); 1 and 2 MPI ranks
agree."""
import os
import subprocess
from icetest import FRACTURE, ROOT, check, finish, resumed, run, thermo, two_atoms, workdir
import icetest

wd = workdir("newlaw")
NEWLAW = os.environ.get("ICE_LMP_NEWLAW", os.path.join(ROOT, "build", "tests", "lmp_ice_newlaw"))
BRITTLE = icetest.LMP

# no file of the package (src/, glue/, CMakeLists.txt) names the law
hits = subprocess.run(["grep", "-rl", "testlaw", "src", "glue", "CMakeLists.txt"], cwd=ROOT,
                      stdout=subprocess.PIPE, text=True).stdout.split()
check(hits == [], f"no file of the package names the new law (grep: {hits})")


def with_binary(binary, *args, **kw):
    icetest.LMP = binary
    try:
        return run(*args, **kw)
    finally:
        icetest.LMP = BRITTLE


# two nodes 1 m apart, the second moving across the bond at v: the dashpot force is
# -c (v2 - v1) on node 2, +c v on node 1, at r = r0 no spring force
C, V = 3.0e4, 0.5
deck = two_atoms() + f"""
comm_modify vel yes
bond_style ice/testlaw
bond_coeff 1 1e9 {C} inf
fix 1 all nve
fix 2 all enforce2d
velocity all set 0 0 0
group two id 2
velocity two set 0 {V} 0
compute p all pressure NULL virial
variable f1x equal fx[1]
variable f1y equal fy[1]
variable f2y equal fy[2]
variable pxy equal c_p[4]
thermo_style custom step pe v_f1x v_f1y v_f2y v_pxy vol
thermo_modify format float %.15g
run 0
"""
_, out = with_binary(NEWLAW, deck, wd)
r = thermo(out)[-1]
vol = r["Volume"]    # the 2-D box's area
# pressure tensor from the virial: P_xy = sum over bonds of del_x f1_y / area, del = x1 - x2 = (-1, 0)
print(f"two nodes: f1 = ({r['v_f1x']:.6g}, {r['v_f1y']:.6g}) N, f2_y = {r['v_f2y']:.6g} N (expected +-c v = {C * V:g} N); "
      f"P_xy = {r['v_pxy']:.6g} Pa (expected -c v / area = {-C * V / vol:.6g})")
check(abs(r["v_f1y"] - C * V) < 1e-9 * C * V and abs(r["v_f2y"] + C * V) < 1e-9 * C * V and abs(r["v_f1x"]) < 1e-9,
      "a force across the bond: f1 = +c v, f2 = -c v, nothing along it")
check(abs(r["v_pxy"] + C * V / vol) < 1e-9 * C * V / vol, "its virial in the pressure tensor (P_xy = del_x f1_y / area)")

# without the dashpot and the stress rule: ice/brittle's trajectory
dump = "write_dump all custom {} id x y modify sort id format float %.17g\n"


def load(name):
    rows = {}
    lines = open(os.path.join(wd, name)).read().splitlines()
    i = [k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS")][0]
    for line in lines[i + 1:]:
        w = line.split()
        rows[int(w[0])] = (float(w[1]), float(w[2]))
    return rows


common = {"ft": "inf", "steps": 1500}
_, out_b = with_binary(BRITTLE, FRACTURE + "run 1500\n" + dump.format("brittle.dump"), wd, common)
_, out_t = with_binary(NEWLAW, FRACTURE + "run 1500\n" + dump.format("testlaw.dump"), wd,
                       dict(common, style="ice/testlaw", coeffs="1e9 0 inf"))
a, b = load("brittle.dump"), load("testlaw.dump")
dx = max(max(abs(a[i][0] - b[i][0]), abs(a[i][1] - b[i][1])) for i in a)
pb, pt = thermo(out_b)[-1]["PotEng"], thermo(out_t)[-1]["PotEng"]
print(f"pulled lattice, 1500 steps, no breaking: largest position difference to ice/brittle {dx:.2e} m, "
      f"pe {pt:.10g} J vs {pb:.10g} J")
check(dx < 1e-9 and abs(pt - pb) <= 1e-9 * abs(pb), "spring alone: ice/brittle's trajectory and energy (to round-off)")

# breaking on the node stress; restart; ranks
SMAX = 6.0e5
law = {"style": "ice/testlaw", "coeffs": f"1e9 0 {SMAX}", "ft": "inf"}
N = 1500
_, out_c = with_binary(NEWLAW, FRACTURE + f"run {2 * N}\n" + dump.format("continuous.dump"), wd, dict(law, steps=2 * N))
_, out_a = with_binary(NEWLAW, FRACTURE + f"run {N}\nwrite_restart half.restart\n", wd, dict(law, steps=N))
second = resumed("half.restart", N, thermo_style="step atoms bonds c_cr[1] c_cr[2] c_cr[3] pe ke", every=100) + dump.format("restarted.dump")
_, out_r = with_binary(NEWLAW, second, wd)
mid, end_c, end_r = thermo(out_a)[-1]["c_cr[1]"], thermo(out_c)[-1]["c_cr[1]"], thermo(out_r)[-1]["c_cr[1]"]
c, rr = load("continuous.dump"), load("restarted.dump")
same = all(c[i] == rr[i] for i in c)
print(f"stress rule smax = {SMAX:g} Pa m: broken {mid:.0f} at step {N}, {end_c:.0f} at step {2 * N}; restarted: {end_r:.0f}, "
      f"positions bit-identical: {same}")
check(end_c > mid > 0, "bonds break on the node stress, before and after step N")
check(end_r == end_c and same, "restart at step N reproduces the continuous run bit for bit")

_, out_2 = with_binary(NEWLAW, FRACTURE + f"run {2 * N}\n", wd, dict(law, steps=2 * N), np=2)
end_2 = thermo(out_2)[-1]
print(f"2 ranks: broken {end_2['c_cr[1]']:.0f}, pe {end_2['PotEng']:.10g} J (1 rank: {end_c:.0f}, {thermo(out_c)[-1]['PotEng']:.10g} J)")
check(end_2["c_cr[1]"] == end_c and abs(end_2["PotEng"] - thermo(out_c)[-1]["PotEng"]) <= 1e-9 * abs(thermo(out_c)[-1]["PotEng"]),
      "1 and 2 MPI ranks: the same broken bonds and energy")
finish()
