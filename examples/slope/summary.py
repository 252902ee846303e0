#!/usr/bin/python3
"""Load histories of in.slope runs against the breaking term of Croasdale's (1980) 2-D
method for level ice on a wide sloping structure (the bending-failure term of the
sloping-structure method of ISO 19906, A.8.2.4.4):

    H_B = 0.68 xi sigma_f (rho_w g h^5 / E)^(1/4),  xi = (sin a + mu cos a) / (cos a - mu sin a),

with sigma_f taken as the lattice's tensile strength sigma_t (the deck's Ft = sigma_t A^2 /
(4 sqrt 2) makes uniaxial tension along [100] break at sigma_t; the lattice's flexural
strength is not measured here). The ride-up, push-through and turning terms of the full
method are not included. Measured: peak and mean horizontal and vertical force per width
while the sheet is in contact.

  /usr/bin/python3 summary.py slope_mu0.0.dat:0.0 slope_mu0.1.dat:0.1 [figure.png]
"""
import math
import sys

E, SIGT, RHOW, G, H, ALPHA = 1.1547e9, 0.5e6, 1025.0, 9.81, 1.0, 45.0


def croasdale(mu, alpha=ALPHA):
    a = math.radians(alpha)
    xi = (math.sin(a) + mu * math.cos(a)) / (math.cos(a) - mu * math.sin(a))
    return 0.68 * xi * SIGT * (RHOW * G * H ** 5 / E) ** 0.25, xi


runs = [arg for arg in sys.argv[1:] if ":" in arg]
fig = [arg for arg in sys.argv[1:] if arg.endswith(".png")]
print("| friction mu | peak H (kN/m) | mean H in contact (kN/m) | mean V in contact (kN/m) | broken bonds | Croasdale H_B (kN/m) | xi | mean H / H_B |")
print("| --- | --- | --- | --- | --- | --- | --- | --- |")
curves = []
for arg in runs:
    path, mu = arg.rsplit(":", 1)
    mu = float(mu)
    rows = [list(map(float, l.split())) for l in open(path) if l.strip() and not l.startswith("#")]
    t = [r[1] for r in rows]
    push = [r[2] for r in rows]
    fh = [r[3] for r in rows]
    fv = [r[4] for r in rows]
    first = next(i for i, f in enumerate(fh) if f != 0.0)
    inh = fh[first:]
    inv = fv[first:]
    hb, xi = croasdale(mu)
    mh = sum(inh) / len(inh)
    print(f"| {mu:g} | {max(fh)/1e3:.1f} | {mh/1e3:.1f} | {sum(inv)/len(inv)/1e3:.1f} | {int(rows[-1][6])} | {hb/1e3:.1f} | {xi:.3f} | {mh/hb:.2f} |")
    curves.append((mu, push, fh, fv, hb))
if fig:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    f, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for mu, push, fh, fv, hb in curves:
        ax[0].plot(push, [x / 1e3 for x in fh], lw=0.7, label=f"mu = {mu:g}")
        ax[0].axhline(hb / 1e3, ls="--", lw=0.8, color=ax[0].lines[-1].get_color())
        ax[1].plot(push, [x / 1e3 for x in fv], lw=0.7, label=f"mu = {mu:g}")
    ax[0].set_ylabel("horizontal force (kN/m)")
    ax[1].set_ylabel("vertical force (kN/m)")
    ax[1].set_xlabel("push of the far edge (m)")
    ax[0].set_title("level ice (h = 1 m) on a 45-degree slope; dashed: Croasdale's breaking term")
    ax[0].legend(fontsize=8)
    f.tight_layout()
    f.savefig(fig[0], dpi=110)
    print("figure:", fig[0])
