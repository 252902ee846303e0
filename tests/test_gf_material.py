"""Material sets defined by strength and fracture energy (potentials/*_gf.brittle,
bond_style ice/softening), reduced from examples/fracture:

1. Toughness: a centre-cracked plate of sea_ice_gf (W = H = 8 m, crack 2a = 4 m,
   l = 0.1 m: l_ch = E G_F / sigma_t^2 = 0.39 m = 3.9 l) fails within 10 % of
   K_IC / (sqrt(pi a) sqrt(sec(pi a / W))).
2. Strength: an un-notched strip (8 m x 12 m, l = 0.2 m) fails within 10 % of sigma_t.
3. Two spacings: the same plate of a material with a longer l_ch (sigma_t = 0.2 MPa,
   l_ch = 1.56 m) at l = 0.2 and 0.1 m fails at the same stress within 10 % with the
   fracture-energy set; the strength-only set (potentials/sea_ice.brittle, Ft = sigma_t
   l h) changes by more than 20 % between the two spacings (its toughness grows as
   sqrt(l)).
4. The material set at l = 1 m, where the element cannot soften (l > (pi/4) l_ch / c^2),
   lowers Ft to sqrt(2 k W), and the deck's time step scales with l.
"""
import os
import re
from icetest import ROOT, check, finish, run, workdir

wd = workdir("gf_material")
PLATE = os.path.join(ROOT, "examples", "fracture", "in.plate")
IND = os.path.join(ROOT, "examples", "indentation", "in.indentation")
GF = os.path.join(ROOT, "potentials", "sea_ice_gf.brittle")
OLD = os.path.join(ROOT, "potentials", "sea_ice.brittle")


def plate(**v):
    v = dict(v)
    v.setdefault("material", GF)
    v.setdefault("out", os.path.join(wd, "plate.dat"))
    _, out = run(PLATE, wd, v)
    m = re.search(r"^ICELATTICE plate: failure stress = (\S+) Pa", out, re.M)
    lefm = re.search(r"^ICELATTICE plate: LEFM .* = (\S+) Pa; ratio", out, re.M)
    return float(m.group(1)), (float(lefm.group(1)) if lefm else None), out


s, lefm, out = plate(l=0.1, a=2, W=8, H=8, emax=2.0e-4)
lch = re.search(r"l_ch = E G_F / sigma_t\^2 = (\S+) m = (\S+) l", out)
print(f"notched plate, l = 0.1 m: failure {s:.6g} Pa, LEFM {lefm:.6g} Pa, l_ch {lch.group(1)} m = {lch.group(2)} l")
check(abs(s / lefm - 1) < 0.10, f"centre-cracked plate (a = 2 m, W = 8 m, l = 0.1 m): failure stress {s/1e3:.1f} kPa within 10 % of LEFM {lefm/1e3:.1f} kPa (ratio {s/lefm:.3f})")

s, _, _ = plate(l=0.2, a=0, W=8, H=12, emax=6.0e-4)
check(abs(s / 0.4e6 - 1) < 0.10, f"un-notched strip (l = 0.2 m): failure stress {s/1e3:.1f} kPa within 10 % of sigma_t = 400 kPa (ratio {s/0.4e6:.3f})")

res = {}
for name, mat in (("gf", GF), ("old", OLD)):
    for l in (0.2, 0.1):
        res[(name, l)] = plate(material=mat, sigt=0.2e6, l=l, a=2, W=8, H=8, emax=3.0e-4)[0]
    print(f"{name}: plate at sigma_t = 0.2 MPa: {res[(name, 0.2)]/1e3:.1f} kPa (l = 0.2 m), {res[(name, 0.1)]/1e3:.1f} kPa (l = 0.1 m)")
cg = res[("gf", 0.1)] / res[("gf", 0.2)] - 1
co = res[("old", 0.1)] / res[("old", 0.2)] - 1
check(abs(cg) < 0.10, f"fracture-energy set: l 0.2 -> 0.1 m changes the notched strength by {100*cg:+.1f} % (< 10 %)")
check(abs(co) > 0.20, f"strength-only set: l 0.2 -> 0.1 m changes it by {100*co:+.1f} % (> 20 %: its toughness depends on l)")

_, out = run(IND, wd, dict(material=GF, l=1.0, contacts="no", water="no", clear="no", budget="no", dmax=0.001,
                           out=os.path.join(wd, "ind.dat")))
m = re.search(r"type 1: u_t = Ft/k = (\S+), u_f = 2W/Ft = (\S+) \((\S+) u_t\)", out)
check(m is not None and abs(float(m.group(3)) - 1.0) < 1e-6, "l = 1 m > (pi/4) l_ch / c^2: the set lowers Ft to sqrt(2 k W) (u_f = u_t)")
dt1 = float(re.search(r"time step (\S+) s", out).group(1))
_, out = run(IND, wd, dict(material=GF, l=0.5, contacts="no", water="no", clear="no", budget="no", dmax=0.001,
                           out=os.path.join(wd, "ind.dat")))
dt2 = float(re.search(r"time step (\S+) s", out).group(1))
m = re.search(r"\((\S+) u_t\)", out)
check(abs(dt1 - 1.78e-4) < 1e-12 and abs(dt2 / dt1 - 0.5) < 1e-9, f"the deck's time step: {dt1:.6g} s at l = 1 m, {dt2:.6g} s at l = 0.5 m")
check(m is not None and float(m.group(1)) == 1.0, f"l = 0.5 m: u_f/u_t = {m.group(1) if m else '?'} (l_ch/l = 0.78: still the strength-lowered element)")
finish()
