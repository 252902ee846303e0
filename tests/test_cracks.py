"""compute ice/cracks in fracturing runs: broken + intact = number of bonds at every
output, for newton_bond on and off; crack length = broken * l/sqrt(3) on the regular
lattice; counts restricted to a group never exceed the counts of all."""
import math
from icetest import FRACTURE, check, finish, run, thermo, workdir

wd = workdir("cracks")
for jitter in (0.0, 0.15):
    for newton in ("on", "off"):
        deck = FRACTURE + """
region half block INF $(0.5*(bound(all,xmin)+bound(all,xmax))) INF INF INF INF units box
group half region half
compute crh half ice/cracks
variable hb equal c_crh[1]
variable hi equal c_crh[3]
thermo_style custom step atoms bonds c_cr[1] c_cr[2] c_cr[3] v_hb v_hi
thermo_modify norm no format float %.15g lost error
run ${steps}
"""
        _, out = run(deck, wd, {"jitter": jitter, "newton": newton, "b": 2.8e4, "ft": 2.0e5})
        rows = thermo(out)
        label = f"jitter {jitter} newton_bond {newton}"
        nb = rows[0]["Bonds"]
        final = rows[-1]
        print(f"{label}: {int(nb)} bonds, {int(final['c_cr[1]'])} broken at the end, crack length {final['c_cr[2]']:.4f} m")
        check(all(r["c_cr[1]"] + r["c_cr[3]"] == nb == r["Bonds"] for r in rows),
              f"{label}: broken + intact = {int(nb)} bonds in all {len(rows)} outputs")
        check(final["c_cr[1]"] > 20, f"{label}: the run fractures ({int(final['c_cr[1]'])} broken bonds)")
        check(all(r["c_cr[1]"] <= s["c_cr[1]"] for r, s in zip(rows, rows[1:])), f"{label}: broken bonds never heal")
        check(all(r["v_hb"] <= r["c_cr[1]"] and r["v_hi"] <= r["c_cr[3]"] for r in rows),
              f"{label}: counts over a half-sheet group <= counts over all")
        if jitter == 0.0:
            check(all(abs(r["c_cr[2]"] - r["c_cr[1]"] / math.sqrt(3.0)) < 1e-9 * (1 + r["c_cr[2]"]) for r in rows),
                  f"{label}: crack length = broken * l/sqrt(3) on the regular lattice")
        else:
            ratio = final["c_cr[2]"] / final["c_cr[1]"] * math.sqrt(3.0)
            check(0.85 < ratio < 1.15, f"{label}: mean crack length per broken bond = {ratio:.4f} l/sqrt(3)")
finish()
