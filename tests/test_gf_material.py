"""Material sets defined by strength and fracture energy (potentials/*_gf.brittle,
bond_style ice/softening), reduced from examples/fracture:

1. Toughness where l_ch is resolved: a centre-cracked plate of sea_ice_gf (W = H = 8 m,
   crack 2a = 4 m, l = 0.1 m: l_ch = E G_F / sigma_t^2 = 0.39 m = 3.9 l) fails within
   10 % of K_IC / (sqrt(pi a) sqrt(sec(pi a / W))).
2. Toughness on coarse lattices: the same plate in metres (W = H = 32 m, a = 8 m) at
   l = 1 and 0.5 m (l_ch / l = 0.39 and 0.78) fails within 10 % of LEFM at both spacings
   with the set's default rule (ice_rule toughness); with ice_rule strength it is more
   than 30 % too strong at l = 1 m.
3. Strength: an un-notched strip (32 l x 48 l) fails within 10 % of sigma_t at l = 0.1 m
   (l <= l_ch / (alpha c)^2: the element has the strength c sigma_t l h), and at
   l = 0.25 m with ice_rule strength; with the default rule its strength at l = 0.25 m is
   below 0.85 sigma_t (the set trades strength for toughness on that lattice).
4. Two spacings, the same plate (W = H = 8 m, a = 2 m) of a material with a longer l_ch
   (sigma_t = 0.2 MPa, l_ch = 1.56 m) at l = 0.2 and 0.1 m: the fracture-energy set
   fails at the same stress within 10 %; the strength-only set (potentials/sea_ice.brittle,
   Ft = sigma_t l h) changes by more than 20 % (its toughness grows as sqrt(l)).
5. The element the set derives at l = 1 and 0.5 m: Ft = K_IC h sqrt(l) / alpha and
   u_f / u_t = pi alpha^2 / 4 (it softens), and the deck's time step scales with l;
   an unknown ice_rule is an error.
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

res = {}
for rule in ("toughness", "strength"):
    for l in (1.0, 0.5):
        s, lefm, _ = plate(l=l, a=8, W=32, H=32, emax=2.0e-4, ice_rule=rule)
        res[(rule, l)] = s / lefm
        print(f"plate W = H = 32 m, a = 8 m, l = {l:g} m, ice_rule {rule}: failure {s/1e3:.1f} kPa = {s/lefm:.3f} x LEFM")
for l in (1.0, 0.5):
    check(abs(res[("toughness", l)] - 1) < 0.10,
          f"l = {l:g} m, default rule: the plate fails within 10 % of LEFM (ratio {res[('toughness', l)]:.3f})")
check(res[("strength", 1.0)] > 1.3, f"l = 1 m, ice_rule strength: the plate is too strong ({res[('strength', 1.0)]:.3f} x LEFM > 1.3)")

s, _, _ = plate(l=0.1, a=0, W=3.2, H=4.8, emax=6.0e-4)
check(abs(s / 0.4e6 - 1) < 0.10, f"un-notched strip (l = 0.1 m): failure stress {s/1e3:.1f} kPa within 10 % of sigma_t = 400 kPa (ratio {s/0.4e6:.3f})")
s, _, _ = plate(l=0.25, a=0, W=8, H=12, emax=6.0e-4, ice_rule="strength")
check(abs(s / 0.4e6 - 1) < 0.10, f"strip (l = 0.25 m), ice_rule strength: {s/1e3:.1f} kPa within 10 % of sigma_t (ratio {s/0.4e6:.3f})")
s, _, _ = plate(l=0.25, a=0, W=8, H=12, emax=6.0e-4)
check(s / 0.4e6 < 0.85, f"strip (l = 0.25 m), default rule: {s/1e3:.1f} kPa, below 0.85 sigma_t (ratio {s/0.4e6:.3f})")

res = {}
for name, mat in (("gf", GF), ("old", OLD)):
    for l in (0.2, 0.1):
        res[(name, l)] = plate(material=mat, sigt=0.2e6, l=l, a=2, W=8, H=8, emax=3.0e-4)[0]
    print(f"{name}: plate at sigma_t = 0.2 MPa: {res[(name, 0.2)]/1e3:.1f} kPa (l = 0.2 m), {res[(name, 0.1)]/1e3:.1f} kPa (l = 0.1 m)")
cg = res[("gf", 0.1)] / res[("gf", 0.2)] - 1
co = res[("old", 0.1)] / res[("old", 0.2)] - 1
check(abs(cg) < 0.10, f"fracture-energy set: l 0.2 -> 0.1 m changes the notched strength by {100*cg:+.1f} % (< 10 %)")
check(abs(co) > 0.20, f"strength-only set: l 0.2 -> 0.1 m changes it by {100*co:+.1f} % (> 20 %: its toughness depends on l)")

def element(l):
    _, out = run(IND, wd, dict(material=GF, l=l, contacts="no", water="no", clear="no", budget="no", dmax=0.001,
                               out=os.path.join(wd, "ind.dat")))
    m = re.search(r"type 1: u_t = Ft/k = (\S+), u_f = 2W/Ft = (\S+) \((\S+) u_t\)", out)
    dt = float(re.search(r"time step (\S+) s", out).group(1))
    return float(m.group(1)) * 1.0e9, float(m.group(3)), dt


ALPHA = 1.95
ft1, duct1, dt1 = element(1.0)
ft2, duct2, dt2 = element(0.5)
for l, ft, duct in ((1.0, ft1, duct1), (0.5, ft2, duct2)):
    want = 0.25e6 * l ** 0.5 / ALPHA
    check(abs(ft / want - 1) < 1e-3, f"l = {l:g} m: Ft = {ft:.6g} N = K_IC h sqrt(l) / alpha ({want:.6g} N)")
    check(abs(duct / (3.141592653589793 * ALPHA ** 2 / 4) - 1) < 1e-3, f"l = {l:g} m: u_f / u_t = {duct:.4g} = pi alpha^2 / 4")
check(abs(dt1 - 1.78e-4) < 1e-12 and abs(dt2 / dt1 - 0.5) < 1e-9, f"the deck's time step: {dt1:.6g} s at l = 1 m, {dt2:.6g} s at l = 0.5 m")
rc, out = run(IND, wd, dict(material=GF, ice_rule="bogus", dmax=0.001, out=os.path.join(wd, "ind.dat")), expect_ok=False)
check(rc != 0 and "ice_rule must be toughness or strength, got bogus" in out, "an unknown ice_rule ends the run with a message naming it")
finish()
