"""The similarity law of the brittle lattice (bench/strength_scaling.py, doc/paper.md, "Why the peak grows less than the strength").

ice/brittle (linear spring and dashpot, a force threshold), the linear penalty indentor
and the driven edges have no stress scale but the element strength Ft: the indentation
at (2 sigma_t, 2 v) is the one at (sigma_t, v) with every displacement, velocity and
force doubled, at the same times (to first order in the strain). Reduced sheet (30 x 30
nodes), sea ice, the paper's b and dt:
- before the first broken bond the mean indentor stress at (0.8 MPa, 0.11 m/s) is twice
  that at (0.4 MPa, 0.055 m/s) within 2e-3 of the stress reached;
- the first bonds break at the same sample (10 steps) in both runs, within one sample, and
  as many of them by the later of the two (the stress check alone would only show that
  the response is linear in v, as the strength does not act before a bond breaks: this
  check is the one that shows Ft scaling with it);
- the visco-elastic element (Glen dashpot, force ~ rate^(1/3)) has a stress scale of its
  own and does not follow the law: at (0.4 MPa, 0.011 m/s) against (0.8 MPa, 0.022 m/s)
  the doubled run is off by more than 1 % before the first break.
"""
import os
from icetest import ROOT, check, finish, read_columns, run, workdir

deck = os.path.join(ROOT, "examples", "indentation", "in.indentation")
pot = os.path.join(ROOT, "potentials")
wd = workdir("similarity")
base = {"nx": 30, "ny": 30,    # the paper's scene up to the first peak
        "contacts": "no", "water": "no", "clear": "no", "budget": "no"}


def indent(name, material, sigt, v, dmax):
    out = f"{name}.dat"
    run(deck, wd, dict(base, out=out, material=os.path.join(pot, material), sigt=sigt, v=v, dmax=dmax))
    return read_columns(os.path.join(wd, out))    # step t disp stress crack broken


def compare(a, b):
    """(largest |b/2 - a| before the first broken bond over the stress then, index of the
    first sample with a broken bond in a and in b, broken bonds there)."""
    n = min(len(a), len(b))
    fa = next((i for i in range(n) if a[i][5] > 0), n)
    fb = next((i for i in range(n) if b[i][5] > 0), n)
    k = min(fa, fb)
    ref = max(abs(r[3]) for r in a[:k])
    dev = max(abs(b[i][3] / 2 - a[i][3]) for i in range(k)) / ref
    j = max(fa, fb)
    return dev, fa, fb, ref, (a[j][5] if j < n else 0), (b[j][5] if j < n else 0)


# brittle: the 0.4 MPa sheet first breaks near d = 0.011 m at 0.055 m/s (t ~ 0.2 s)
a = indent("brittle_a", "sea_ice.brittle", 0.4e6, 0.055, 0.03)
b = indent("brittle_b", "sea_ice.brittle", 0.8e6, 0.11, 0.06)
dev, fa, fb, ref, na, nb = compare(a, b)
print(f"brittle: before the first broken bond (sample {min(fa, fb)}, t = {a[min(fa, fb) - 1][1]:.4f} s, "
      f"stress {ref / 1e6:.3f} MPa) (0.8 MPa, 0.11 m/s) / 2 differs from (0.4 MPa, 0.055 m/s) by {dev:.2e}; "
      f"first broken bonds at samples {fa} and {fb} ({na:g} and {nb:g} bonds at sample {max(fa, fb)})")
check(min(fa, fb) > 10 and min(fa, fb) < len(a), "brittle: the comparison window ends with a broken bond")
check(dev < 2e-3, f"brittle: stress at (2 sigma_t, 2 v) is twice that at (sigma_t, v) before fracture ({dev:.2e} < 2e-3)")
check(abs(fa - fb) <= 1 and na == nb,
      f"brittle: the first bonds break at the same time in both runs (samples {fa}, {fb}; {na:g} = {nb:g} bonds)")

# visco-elastic, slower (creep matters more): the pair does not scale (the Glen dashpot's force grows as rate^(1/3))
va = indent("ve_a", "sea_ice.viscoelastic", 0.4e6, 0.011, 0.03)
vb = indent("ve_b", "sea_ice.viscoelastic", 0.8e6, 0.022, 0.06)
vdev, _, _, vref, _, _ = compare(va, vb)
print(f"visco-elastic: (0.8 MPa, 0.022 m/s) / 2 differs from (0.4 MPa, 0.011 m/s) by {vdev:.2e} of {vref / 1e6:.3f} MPa")
check(vdev > 1e-2, f"visco-elastic: no similarity (difference {vdev:.2e} > 1e-2)")
finish()
