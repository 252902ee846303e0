"""A small pressure ridge (examples/ridge/in.ridge1, reduced by -var options) driven against
the pier with a cone:
- before the impact the floating ridge is at hydrostatic equilibrium: its buoyancy balances
  its weight within 3 % (what the structure carries of it is the rest);
- the force of the ice on the structure is toward +x (the direction of the ice motion) at
  every sample (no pull), starts near 0 and rises (the peak is many times the first sample);
- the far edge keeps its prescribed 0.2 m/s;
- nothing is lost: the atom count is that before the impact at every thermo line, LAMMPS
  never prints "Bond atoms missing" or "Lost atoms";
- bonds break in the weak keel (keel rubble, 5 kPa);
- the same run on 2 MPI ranks gives the same peak horizontal force within 3 %.
"""
import os
from icetest import ROOT, check, finish, read_columns, run, thermo, workdir

wd = workdir("ridge")
DECK = os.path.join(ROOT, "examples", "ridge", "in.ridge1")
SMALL = {"Hk": 5, "Wk": 14, "Wb": 4, "Ls": 14, "Ws": 10, "Wst": 3, "Hs": 0.8, "cut": 2,
         "tend": 1.5, "tsettle": 1.0, "dumpdt": 0, "thevery": 500,
         "pot": os.path.join(ROOT, "potentials"), "here": os.path.join(ROOT, "examples", "ridge")}


def ridge(np, out):
    v = dict(SMALL, out=out)
    _, text = run(DECK, wd, v, np=np)
    forces = read_columns(os.path.join(wd, out + ".forces"))
    dat = read_columns(os.path.join(wd, out + ".dat"))
    return text, forces, dat


text, forces, dat = ridge(1, "small1")
lines = {l.split(":")[1].strip(): l for l in text.splitlines() if l.startswith("ICELATTICE ridge:")}
before = [l for l in text.splitlines() if l.startswith("ICELATTICE ridge: before impact")][0]
ratio = float(before.split("buoyancy/weight")[1].split(",")[0])
check(abs(ratio - 1.0) < 0.03, f"before the impact: buoyancy/weight = {ratio:.5f} (within 3 %): {before}")

t = [r[0] for r in forces]
fx = [r[1] for r in forces]
fy = [r[2] for r in forces]
peak = max(fx)
ipk = fx.index(peak)
check(min(fx) >= 0.0, f"the ice pushes the structure toward +x at every sample (smallest Fx {min(fx):.4g} N/m)")
check(peak > 2.0e4, f"peak horizontal force {peak:.4g} N/m at t = {t[ipk]:.3f} s (> 20 kN/m)")
early = max(fx[:3])
check(fx[0] == 0.0 and early < 0.2 * peak,
      f"the force rises from 0: {fx[0]:.3g} N/m at t = 0, at most {early:.3g} N/m in the first 3 samples "
      f"(< 0.2 x the peak)")
check(min(fy) < 0.0, f"the cone is pushed down: smallest vertical force {min(fy):.4g} N/m")

# .dat: TimeStep t Fx Fy Fdrive vx(far) vx(all) broken(all) broken(keel) broken(layer) buoyancy contacts
vfar = [r[5] for r in dat]
check(max(abs(v - 0.2) for v in vfar) < 1e-9, f"far edge held at 0.2 m/s (vx from {min(vfar):.10g} to {max(vfar):.10g})")
broken_keel = dat[-1][8]
check(broken_keel >= 5, f"bonds break in the keel: {broken_keel:.0f} keel bonds broken at the end "
      f"({dat[-1][7]:.0f} in all, layer {dat[-1][9]:.0f})")

rows = [r for r in thermo(text) if "Atoms" in r]
natoms = {r["Atoms"] for r in rows}
check(len(natoms) == 1, f"no lost atoms: {natoms.pop() if len(natoms) == 1 else natoms} atoms at every thermo line of the impact")
check("Bond atoms missing" not in text and "Lost atoms" not in text, "no 'Bond atoms missing', no 'Lost atoms'")

text2, forces2, _ = ridge(2, "small2")
peak2 = max(r[1] for r in forces2)
check(abs(peak2 / peak - 1) < 0.03, f"2 MPI ranks: peak {peak2:.6g} N/m vs 1 rank {peak:.6g} N/m "
      f"(relative {peak2 / peak - 1:+.2e}, within 3 %)")
check("Bond atoms missing" not in text2, "2 ranks: no 'Bond atoms missing'")

finish()
