"""Restart: N steps + write_restart + read_restart (a new process) + N steps reproduces
a continuous 2N-step fracturing run: same broken bonds (count and crack length, which
sums the rest lengths of the broken bonds), positions within 1e-10 relative. Bonds must
also break after the restart, so that the restored per-bond state is exercised.

Without a dashpot (b = 0) the restarted run is bit-identical, also with ice/viscoelastic
(its viscous elongation delta_v is carried). With a dashpot it cannot
be: velocity-Verlet evaluates the dashpot force of a step with the half-step velocity
v(n-1/2), but the setup of the run after read_restart has only v(n); that one-step
difference is then amplified by fracture (measured: 5e-7 m after 1500 steps). The
dashpot case is checked on an intact, strained lattice.
"""
import os
from icetest import FRACTURE, check, finish, resumed, run, thermo, workdir

wd = workdir("restart")
N = 1500

def load(name):
    rows = {}
    with open(os.path.join(wd, name)) as f:
        lines = f.read().splitlines()
    i = lines.index([l for l in lines if l.startswith("ITEM: ATOMS")][0])
    for line in lines[i + 1:]:
        w = line.split()
        rows[int(w[0])] = [float(x) for x in w[1:]]
    return rows


def case(label, common, fractures):
    dump = "write_dump all custom {} id x y vx vy modify sort id format float %.17g\n"

    _, out_c = run(FRACTURE + f"run {2*N}\n" + dump.format("continuous.dump"), wd, dict(common, steps=2 * N))
    _, out_a = run(FRACTURE + f"run {N}\nwrite_restart half.restart\n", wd, dict(common, steps=N))
    second = resumed("half.restart", N, thermo_style="step atoms bonds c_cr[1] c_cr[2] c_cr[3] pe ke f_ftop[2]") + \
        dump.format("restarted.dump")
    _, out_b = run(second, wd, {})

    rc, ra, rb = thermo(out_c), thermo(out_a), thermo(out_b)
    end_c, mid_a, end_b = rc[-1], ra[-1], rb[-1]
    print(f"{label}: continuous: broken {end_c['c_cr[1]']:.0f} at step {2*N} ({mid_a['c_cr[1]']:.0f} at step {N}); "
          f"restarted: broken {end_b['c_cr[1]']:.0f}")
    if fractures:
        check(end_b["c_cr[1]"] > mid_a["c_cr[1]"] > 0, f"{label}: bonds break before and after the restart")
    check(rb[0]["c_cr[1]"] == mid_a["c_cr[1]"], f"{label}: the restart restores the broken bonds")
    check(end_b["c_cr[1]"] == end_c["c_cr[1]"], f"{label}: same number of broken bonds as the continuous run")
    check(abs(end_b["c_cr[2]"] - end_c["c_cr[2]"]) <= 1e-12 * end_c["c_cr[2]"],
          f"{label}: same crack length (sum of broken rest lengths): {end_b['c_cr[2]']:.15g} vs {end_c['c_cr[2]']:.15g}")



    a, b = load("continuous.dump"), load("restarted.dump")
    scale = max(abs(v) for r in a.values() for v in r[:2])
    dmax = max(abs(a[i][k] - b[i][k]) for i in a for k in range(2))
    check(set(a) == set(b), f"{label}: same {len(a)} atoms")
    check(dmax <= 1e-10 * scale, f"{label}: positions agree: max difference {dmax:.3e} m (size {scale:.1f} m)")

case("b = 0, fracturing", {"jitter": 0.15, "b": 0.0, "ft": 3.0e5, "vpull": 0.3, "every": 50}, True)
case("viscoelastic, fracturing", {"jitter": 0.15, "style": "ice/viscoelastic", "coeffs": "1e9 1.9e6 3 3e5",
                                  "vpull": 0.3, "every": 50}, True)
case("b = 2.8e4, intact", {"jitter": 0.15, "b": 2.8e4, "ft": "inf", "vpull": 0.3, "every": 50}, False)

# reset_timestep between two runs changes the step number only: the setup of the second
# run repeats the last step (the visco-elastic state is not advanced once more), so the
# split run ends where the continuous run does
VISCO = {"jitter": 0.15, "style": "ice/viscoelastic", "coeffs": "1e9 1.9e6 3 3e5", "vpull": 0.3, "every": 1000}
wd2 = workdir("restart_reset")
rc1, out1 = run(FRACTURE + "run 2000\n", wd2, VISCO, expect_ok=False)
rc2, out2 = run(FRACTURE + "run 1000\nreset_timestep 0\nrun 1000\n", wd2, VISCO, expect_ok=False)
t1, t2 = thermo(out1), thermo(out2)
if rc1 == 0 and rc2 == 0 and t1 and t2:
    e1, e2 = t1[-1], t2[-1]
    dpe = abs(e1["PotEng"] - e2["PotEng"]) / abs(e1["PotEng"])
    check(dpe < 1e-9 and e1["c_cr[1]"] == e2["c_cr[1]"],
          f"viscoelastic: run 1000 + reset_timestep 0 + run 1000 ends as run 2000 (pe within {dpe:.1e}, "
          f"broken {int(e2['c_cr[1]'])} = {int(e1['c_cr[1]'])})")
else:
    check(False, f"viscoelastic reset_timestep runs failed (rc {rc1}, {rc2})")
finish()
