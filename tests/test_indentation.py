"""Plane indentation, reduced size (30 x 30 nodes, w = 6 m, to 0.2 m of indentation):
the trends of the paper's section 4 in the default suite.
- brittle: peak mean indentor stress rises with the tensile strength (0.2, 0.6, 1.0 MPa),
  crack length per unit area at the end falls from 0.2 to 1.0 MPa;
- visco-elastic (0.4 MPa): the maximum stress rises with the ice velocity (strain rate);
- MPI: the brittle run on 2 ranks gives the same peak within 3% as on 1 rank.
The full-size runs and the paper's figures are in examples/indentation/."""
import os
from icetest import ROOT, check, finish, read_columns, run, workdir

deck = os.path.join(ROOT, "examples", "indentation", "in.indentation")
pot = os.path.join(ROOT, "potentials")
wd = workdir("indentation")
base = {"nx": 30, "ny": 30, "dmax": 0.2}


def indent(name, np=1, **v):
    out = f"{name}.dat"
    run(deck, wd, dict(base, out=out, **v), np=np)
    rows = read_columns(os.path.join(wd, out))    # step t disp stress crack broken
    peak = max(rows, key=lambda r: r[3])
    return peak[3], peak[2], rows[-1][4]


brittle = os.path.join(pot, "sea_ice.brittle")
res = {}
for s in (0.2e6, 0.6e6, 1.0e6):
    res[s] = indent(f"brittle_{s:g}", material=brittle, sigt=s)
    print(f"brittle sigma_t = {s/1e6:.1f} MPa: peak {res[s][0]/1e6:.3f} MPa at {res[s][1]:.3f} m, "
          f"crack length per area at the end {res[s][2]:.4f} 1/m")
check(res[0.2e6][0] < res[0.6e6][0] < res[1.0e6][0], "brittle: peak stress rises with tensile strength")
check(res[0.2e6][2] > res[1.0e6][2], "brittle: crack length per area lower at 1.0 than at 0.2 MPa")

ve = os.path.join(pot, "sea_ice.viscoelastic")
fast = indent("ve_fast", material=ve, sigt=0.4e6, v=0.11, dmax=0.12)
slow = indent("ve_slow", material=ve, sigt=0.4e6, v=0.022, dmax=0.12)
print(f"visco-elastic 0.4 MPa: max stress {fast[0]/1e6:.3f} MPa at 0.11 m/s, {slow[0]/1e6:.3f} MPa at 0.022 m/s")
check(fast[0] > slow[0], "visco-elastic: maximum stress rises with the strain rate")

one = indent("np1", material=brittle, sigt=0.4e6)
two = indent("np2", np=2, material=brittle, sigt=0.4e6)
rel = abs(two[0] / one[0] - 1)
check(rel < 0.03, f"brittle 0.4 MPa: peak {two[0]/1e6:.4f} MPa on 2 ranks vs {one[0]/1e6:.4f} MPa on 1 (difference {rel:.2%})")
finish()
