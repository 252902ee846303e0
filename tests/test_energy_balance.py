"""Energy balance with dissipation and fracture (compute ice/energy): in a lattice
pulled apart at its top row, the work done by the top row on the ice equals
bond energy + kinetic energy + energy dissipated by the dashpots + energy released by
breaking, within 2% at every output, while bonds break."""
import os
from icetest import FRACTURE, check, finish, run, thermo, workdir

wd = workdir("energy_balance")
deck = FRACTURE + """
compute eb all pe bond
compute ek all ke
compute ed all ice/energy
# the ice pulls the top row down (f_ftop[2] < 0) while it moves up: the top row's
# work on the ice is -f_ftop[2] vpull per unit time
variable power equal -f_ftop[2]*${vpull}
thermo 50
thermo_style custom step c_cr[1] c_eb c_ek c_ed[1] c_ed[2] v_power
thermo_modify norm no format float %.15g
run ${steps}
"""
cases = [("ice/viscoelastic", {"style": "ice/viscoelastic", "coeffs": "1e9 1.9e6 3 3e5"})]
if os.environ.get("ICE_BRITTLE_ENERGY", "1") == "1":
    cases.append(("ice/brittle b = 2.8e4", {"b": 2.8e4, "ft": 3.0e5}))
for label, v in cases:
    v = dict(v, vpull=0.3, steps=3000, every=50)
    _, out = run(deck, wd, v)
    rows = thermo(out)
    # work: the top row's power integrated over the thermo samples (trapezoid, 50 steps);
    # the samples are sparse, so integrate the power printed every step instead
    _, out1 = run(deck.replace("thermo 50", "thermo 1"), wd, v)
    r1 = thermo(out1)
    dt = 1.0e-4
    work, worst, n = 0.0, 0.0, 0
    e0 = r1[0]["c_ek"] + r1[0]["c_eb"]
    for a, b in zip(r1, r1[1:]):
        work += 0.5 * (a["v_power"] + b["v_power"]) * dt
        stored = b["c_eb"] + b["c_ek"] + b["c_ed[1]"] + b["c_ed[2]"] - e0
        if work > 1e-3 * abs(stored) and work > 0 and b["Step"] > 100:
            worst = max(worst, abs(stored - work) / work)
            n += 1
    last = r1[-1]
    print(f"{label}: {int(last['c_cr[1]'])} broken; work {work:.6e} J; bond {last['c_eb']:.4e} + kinetic "
          f"{last['c_ek']-r1[0]['c_ek']:.4e} + dashpot {last['c_ed[1]']:.4e} + breaking {last['c_ed[2]']:.4e} J")
    check(last["c_cr[1]"] > 50, f"{label}: bonds break ({int(last['c_cr[1]'])})")
    check(last["c_ed[2]"] > 0, f"{label}: energy released by breaking is counted ({last['c_ed[2]']:.3e} J)")
    check(n > 100 and worst < 0.02, f"{label}: work = bond + kinetic + dissipated within {worst:.2e} (< 2%) over {n} steps")
finish()
