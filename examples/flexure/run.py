#!/usr/bin/python3
"""The floating strip against Hetenyi's semi-infinite beam on an elastic foundation,
for 2, 4 and 6 node layers through the thickness (in.flexure):

  D    from three-point bending of the same strip without water (span 80 m):
       D = P L^3 / (48 |w_mid|) per metre of width;
  k_f  from the heave of the floating strip under a uniform load q = 1 kPa: k_f = q / |w|;
  then the edge line load P = 15 kN/m: w(0) against 2 P beta / k_f with
  beta = (k_f / (4 D))^(1/4), the profile against w(0) e^(-beta x) cos(beta x), and the
  largest bending moment 0.3224 P / beta at beta x = pi/4.

Strength, on the same lattices with breakable bonds (Ft = SIGT A^2 / (4 sqrt 2): uniaxial
tension along [100] breaks the regular lattice at SIGT):
  sigma_f from three-point bending loaded to the first broken bond (a load growing at
       PRATE_BEAM N/m per s with fix viscous): sigma_f = 6 M / h^2 = 1.5 P L / h^2 per metre
       of width, h = layers x A/2, against SIGT;
  the floating strip's edge load grown to the first break (PRATE_FLOAT N/m per s) against
       P_f = sigma_f h^2 beta / (6 x 0.3224), the break's distance from the edge against
       pi / (4 beta), where Hetenyi's moment is largest.

  /usr/bin/python3 run.py            # about 5 min on 2 cores; writes work/, flexure.txt, the figure
                                     # flexure-edge.png (here; doc/figures keeps the committed copy)
  /usr/bin/python3 run.py --quick    # 4 layers only (the default-suite test uses it)
"""
import math
import os
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
LMP = os.environ.get("ICE_LMP", os.path.join(ROOT, "build", "lmp_ice"))
WORK = os.environ.get("FLEXURE_WORK", os.path.join(HERE, "work"))
P, Q, RHOW, G = 15.0e3, 1.0e3, 1000.0, 9.81
A, SIGT, PRATE_BEAM, PRATE_FLOAT = 2.0, 0.5e6, 500.0, 2000.0
FT = SIGT * A * A / (4.0 * math.sqrt(2.0))
BREAK = re.compile(r"^ICELATTICE flexure: first break at P = (\S+) N/m, t = \S+ s, broken bonds \S+, "
                   r"at x = (\S+) m, z - zmid = (\S+) m", re.M)


def lmp(name, **v):
    os.makedirs(WORK, exist_ok=True)
    out = os.path.join(WORK, name + ".dat")
    cmd = [LMP, "-in", os.path.join(HERE, "in.flexure"), "-log", os.path.join(WORK, "log." + name),
           "-screen", "none", "-var", "out", out]
    for k, val in v.items():
        cmd += ["-var", k, str(val)]
    # its own Open MPI session directory: two runs that start at the same moment race to
    # create a shared one (Open MPI 4: "mkdir ... File exists")
    ompi = os.path.join(WORK, "ompi-" + name)
    os.makedirs(ompi, exist_ok=True)
    subprocess.run(cmd, check=True, cwd=WORK, env=dict(os.environ, OMPI_MCA_orte_tmpdir_base=ompi))
    if "Prate" in v:    # loaded to the first break: P, x, z - zmid of the break
        m = BREAK.search(open(os.path.join(WORK, "log." + name)).read())
        return tuple(float(g) for g in m.groups())
    a = np.loadtxt(out, skiprows=9)
    return a[:, 1], a[:, 4]


def study(nlay):
    x, w = lmp(f"beam_n{nlay}", mode="beam", P=1.0e4, ncell=40, tset=20, nlay=nlay)
    L = x.max() - x.min()
    wmid = w[np.abs(x - 0.5 * (x.max() + x.min())) < 0.3].mean()
    D = 1.0e4 * L ** 3 / (48.0 * abs(wmid))
    xh, wh = lmp(f"heave_n{nlay}", mode="float", q=Q, nlay=nlay)
    kf = Q / abs(wh.mean())
    xe, we = lmp(f"edge_n{nlay}", mode="float", P=P, nlay=nlay)
    beta = (kf / (4.0 * D)) ** 0.25
    w0 = we[xe < 0.1].mean()
    w0_het = -2.0 * P * beta / kf
    # the profile: mean over each x plane, against w(0) e^(-beta x) cos(beta x)
    xs = np.unique(np.round(xe, 6))
    prof = np.array([we[np.abs(xe - xv) < 1e-3].mean() for xv in xs])
    model = w0_het * np.exp(-beta * xs) * np.cos(beta * xs)
    rms = math.sqrt(np.mean((prof - model) ** 2))
    # the first zero crossing (beta x = pi/2) of the measured profile
    i = int(np.argmax(prof > 0.0))
    xz = xs[i - 1] + (xs[i] - xs[i - 1]) * (0.0 - prof[i - 1]) / (prof[i] - prof[i - 1])
    # strength: three-point bending to the first break, then the floating strip's edge load
    h = 0.5 * A * nlay
    pb, xb, zb = lmp(f"beambreak_n{nlay}", mode="beam", ncell=40, nlay=nlay, Ft=FT, Prate=PRATE_BEAM, tmax=400)
    sigf = 1.5 * pb * L / h ** 2
    pf_pred = sigf * h * h * beta / (6.0 * 0.3224)
    pf, xf, zf = lmp(f"floatbreak_n{nlay}", mode="float", nlay=nlay, Ft=FT, Prate=PRATE_FLOAT, tmax=400)
    return dict(nlay=nlay, D=D, kf=kf, beta=beta, w0=w0, w0_het=w0_het, rms=rms, xzero=xz,
                xzero_het=math.pi / (2.0 * beta), xs=xs, prof=prof, model=model,
                Mmax=0.3224 * P / beta, layered=5.0 if nlay == 4 else None,
                pbeam=pb, xbeam=xb, zbeam=zb, span=L, sigf=sigf, pf_pred=pf_pred, pf=pf, xf=xf, zf=zf,
                xf_pred=math.pi / (4.0 * beta))


def main():
    quick = "--quick" in sys.argv
    layers = [4] if quick else [2, 4, 6]
    with ThreadPoolExecutor(max_workers=2) as pool:
        res = list(pool.map(study, layers))
    lines = ["| node layers | thickness (layers x A/2) | D, 3-point bending (N m) | k_f = q/w (Pa/m) | k_f / (rho_w g) | 1/beta (m) | w(0) (m) | Hetenyi 2 P beta / k_f (m) | ratio | first zero (m) | pi/(2 beta) (m) | profile rms (m) |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in res:
        lines.append(f"| {r['nlay']} | {r['nlay'] * 0.5:.1f} A | {r['D']:.4g} | {r['kf']:.5g} | {r['kf'] / (RHOW * G):.4f} | {1 / r['beta']:.2f} | "
                     f"{r['w0']:.5f} | {r['w0_het']:.5f} | {r['w0'] / r['w0_het']:.4f} | {r['xzero']:.1f} | {r['xzero_het']:.1f} | {r['rms']:.2e} |")
    lines += ["", f"Strength (Ft = {FT:.6g} N: sigma_t = {SIGT / 1e6:.3g} MPa in uniaxial tension along [100]):", "",
              "| node layers | h (m) | beam: P at the first break (N/m) | span (m) | sigma_f = 1.5 P L / h^2 (MPa) | sigma_f / sigma_t | break at x (m), z - mid (m) | floating strip: predicted P_f = sigma_f h^2 beta / (6 x 0.3224) (N/m) | measured (N/m) | measured / predicted | break at x (m) | pi/(4 beta) (m) | z - mid (m) |",
              "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in res:
        lines.append(f"| {r['nlay']} | {0.5 * A * r['nlay']:.1f} | {r['pbeam']:.5g} | {r['span']:.1f} | {r['sigf'] / 1e6:.4f} | {r['sigf'] / SIGT:.4f} | "
                     f"{r['xbeam']:.1f}, {r['zbeam']:.2f} | {r['pf_pred']:.5g} | {r['pf']:.5g} | {r['pf'] / r['pf_pred']:.4f} | {r['xf']:.1f} | {r['xf_pred']:.1f} | {r['zf']:.2f} |")
    text = "\n".join(lines)
    print(text)
    if not quick:
        open(os.path.join(HERE, "flexure.txt"), "w").write(text + "\n")
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4))
        for r in res:
            ax.plot(r["xs"], r["prof"], label=f"lattice, {r['nlay']} layers")
            ax.plot(r["xs"], r["model"], "k--", lw=0.8)
        ax.plot([], [], "k--", lw=0.8, label="Hetenyi, D and k_f of the lattice")
        ax.set_xlabel("distance from the loaded edge x (m)")
        ax.set_ylabel("deflection w (m)")
        ax.set_title("floating strip, edge line load 15 kN/m (A = 2 m, k = 4e9 N/m)")
        ax.legend(fontsize=8)
        fig.tight_layout()
        out = os.path.join(HERE, "flexure-edge.png")   # cp to doc/figures/ to refresh the docs' copy
        fig.savefig(out, dpi=110)
        print("figure:", os.path.relpath(out, ROOT))
    else:
        for r in res:
            print(f"RESULT nlay {r['nlay']} ratio {r['w0'] / r['w0_het']:.6f} D {r['D']:.6g} kf {r['kf']:.6g} xzero {r['xzero']:.4f} xzero_het {r['xzero_het']:.4f}")
            print(f"STRENGTH nlay {r['nlay']} sigf_over_sigt {r['sigf'] / SIGT:.6f} pf {r['pf']:.6g} pf_pred {r['pf_pred']:.6g} xf {r['xf']:.4f} xf_pred {r['xf_pred']:.4f}")


if __name__ == "__main__":
    main()
