#!/usr/bin/python3
"""Figures and tables of examples/indentation/run_sustained.sh.

   /usr/bin/python3 tools/sustained_figures.py examples/indentation

Reads sus_*.dat (long records with the energy budget columns of in.indentation) and
peak_*.dat (first-peak study) in the given folder; writes fig_sustained_record.png,
fig_sustained_budget.png, fig_sustained_speeds.png and sustained_summary.md there and
prints the summary.

Definitions: the first peak is the largest mean indentor stress before the stress
first falls below half of the largest value so far (once that exceeds 0.5 MPa); the
record "after the first peak" starts where the stress first falls below 10 % of it. Zero load: mean
indentor stress below 1 kPa. Dominant frequency: the largest peak of the power
spectrum of the stress after the first peak (mean removed), above 1/(record length).
ISO 19906 (2010) A.8.2.4.3.3: p_G = C_R (h/h1)^n (w/h)^m, h1 = 1 m, m = -0.16,
n = -0.5 + h/5 (h < 1 m) or -0.3, C_R = 2.8 MPa.
"""
import glob
import math
import os
import re
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt    # noqa: E402

ZERO = 1.0e3    # Pa
BUDGET = ["bond", "contact springs", "kinetic", "dashpots", "fracture", "contact dissipation",
          "water drag", "removed"]


def iso_pg(h, w, cr=2.8e6):
    n = -0.5 + h / 5.0 if h < 1.0 else -0.3
    return cr * (h / 1.0) ** n * (w / h) ** (-0.16)


def first_peak(s):
    """index of the first peak, and of the first sample after it below 10 % of it"""
    run = 0.0
    for k, v in enumerate(s):
        run = max(run, v)
        if run > 0.5e6 and v < 0.5 * run:
            ip = int(np.argmax(s[:k]))
            below = np.nonzero(s[ip:] < 0.1 * s[ip])[0]
            return ip, (ip + int(below[0])) if len(below) else len(s)
    return int(np.argmax(s)), len(s)


def analyse(path):
    d = np.loadtxt(path)
    t, disp, s = d[:, 1], d[:, 2], d[:, 3]
    ip, j = first_peak(s)
    a = s[j:]
    res = {"peak": s[ip], "dpeak": disp[ip], "tend": t[-1], "dend": disp[-1], "n_after": len(a)}
    if len(a) > 10:
        res.update(mean=a.mean(), p99=np.percentile(a, 99), zero=(a < ZERO).mean(), tmax_after=a.max())
        dt = t[1] - t[0]
        spec = np.abs(np.fft.rfft(a - a.mean())) ** 2
        freq = np.fft.rfftfreq(len(a), dt)
        ok = freq > 1.0 / (len(a) * dt)
        res["fdom"] = freq[ok][np.argmax(spec[ok])] if ok.any() else float("nan")
    if d.shape[1] >= 16:
        work = d[:, 6]
        parts = d[:, 7:15]
        total = parts.sum(axis=1)
        m = work > 1.0e3
        res["closure"] = np.max(np.abs(total[m] - work[m]) / work[m]) if m.any() else float("nan")
        res["budget_end"] = dict(zip(BUDGET, parts[-1]))
        res["work_end"] = work[-1]
        res["removed_nodes"] = d[-1, 15]
    return d, res


def main(folder):
    lines = []

    def out(text=""):
        lines.append(text)
        print(text)

    sus = sorted(glob.glob(os.path.join(folder, "sus_*.dat")))
    results = {}
    for p in sus:
        name = os.path.basename(p)[:-4]
        results[name] = analyse(p)

    out("## Long records (sea ice 0.4 MPa, h = 1 m)")
    out()
    out("| run | first peak (MPa) at d (m) | record (s) | after the first peak: mean (MPa) | 99th pct (MPa) | max (MPa) | zero-load fraction | dominant frequency (Hz) | ISO p_G (MPa) | mean / p_G | nodes removed | budget closure (max over outputs) |")
    out("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for name, (d, r) in results.items():
        w = float(re.search(r"_w([0-9.]+)_", name).group(1))
        pg = iso_pg(1.0, w)
        if "mean" in r:
            out(f"| {name[4:]} | {r['peak']/1e6:.2f} at {r['dpeak']:.3f} | {r['tend']:.1f} | {r['mean']/1e6:.4f} | "
                f"{r['p99']/1e6:.4f} | {r['tmax_after']/1e6:.2f} | {r['zero']:.2f} | {r['fdom']:.3g} | {pg/1e6:.2f} | "
                f"{r['mean']/pg:.4f} | {int(r.get('removed_nodes', 0))} | {r.get('closure', float('nan')):.2e} |")
    out()
    means = [r["mean"] for n, (d, r) in results.items() if n.startswith("sus_v0.11_w6_seed") and "mean" in r]
    if means:
        zs = [r["zero"] for n, (d, r) in results.items() if n.startswith("sus_v0.11_w6_seed") and "mean" in r]
        out(f"0.11 m/s, w = 6 m, {len(means)} lattices: mean stress after the first peak {np.mean(means)/1e6:.4f} MPa "
            f"(range {min(means)/1e6:.4f}-{max(means)/1e6:.4f}), zero-load fraction {np.mean(zs):.2f} "
            f"(range {min(zs):.2f}-{max(zs):.2f}); ISO 19906 p_G = {iso_pg(1.0, 6.0)/1e6:.2f} MPa (w = 6 m), "
            f"{iso_pg(1.0, 12.0)/1e6:.2f} MPa (w = 12 m)")
        out()

    key = "sus_v0.11_w6_seed4871"
    if key in results and "budget_end" in results[key][1]:
        r = results[key][1]
        out(f"### Energy budget, {key[4:]}, at the end (t = {r['tend']:.1f} s)")
        out()
        out("| term | energy (MJ) | share of the drive work |")
        out("| --- | --- | --- |")
        out(f"| drive work | {r['work_end']/1e6:.4f} | 1 |")
        for k, v in r["budget_end"].items():
            out(f"| {k} | {v/1e6:.4f} | {v/r['work_end']:.3f} |")
        out(f"| sum | {sum(r['budget_end'].values())/1e6:.4f} | {sum(r['budget_end'].values())/r['work_end']:.4f} |")
        out()
        out(f"Largest |sum - work| / work over all outputs with work > 1 kJ: {r['closure']:.2e}")
        out()

    # first-peak study
    peaks, byseed = {}, {}
    for p in sorted(glob.glob(os.path.join(folder, "peak_*.dat"))):
        m = re.match(r"peak_(\w+?)_s([0-9.]+)_seed(\d+)\.dat", os.path.basename(p))
        if not m:
            continue
        s = np.loadtxt(p)[:, 3]
        ip, _ = first_peak(s)
        peaks.setdefault((m.group(1), m.group(2)), []).append(s[ip])
        byseed[(m.group(1), m.group(2), int(m.group(3)))] = s[ip]
    if peaks:
        out("## First peak over lattices (dmax 0.3 m)")
        out()
        out("| deck | sigma_t (MPa) | lattices | mean first peak (MPa) | standard error (MPa) | range (MPa) |")
        out("| --- | --- | --- | --- | --- | --- |")
        for (cfg, sig), v in sorted(peaks.items(), key=lambda kv: (kv[0][1], kv[0][0])):
            v = np.array(v) / 1e6
            se = v.std(ddof=1) / math.sqrt(len(v)) if len(v) > 1 else float("nan")
            out(f"| {cfg} | {sig} | {len(v)} | {v.mean():.3f} | {se:.3f} | {v.min():.2f}-{v.max():.2f} |")
        out()
        out("Paired by lattice (the same seed), change of the first peak against the plain deck:")
        out()
        out("| deck | sigma_t (MPa) | lattices | mean change (MPa) | standard error (MPa) |")
        out("| --- | --- | --- | --- | --- |")
        for (cfg, sig) in sorted(peaks, key=lambda k: (k[1], k[0])):
            if cfg == "plain":
                continue
            d = [byseed[(cfg, sig, n)] - byseed[("plain", sig, n)] for (c, g, n) in byseed
                 if c == cfg and g == sig and ("plain", sig, n) in byseed]
            if len(d) > 1:
                d = np.array(d) / 1e6
                out(f"| {cfg} | {sig} | {len(d)} | {d.mean():+.3f} | {d.std(ddof=1)/math.sqrt(len(d)):.3f} |")
        out()

    # figures
    if results:
        fig, ax = plt.subplots(figsize=(9, 4.5))
        for name, (d, r) in results.items():
            if name.startswith("sus_v0.11_w6_seed") or name.startswith("sus_plain"):
                ax.plot(d[:, 1], d[:, 3] / 1e6, lw=0.6, label=name[4:])
        ax.axhline(iso_pg(1.0, 6.0) / 1e6, color="k", ls="--", lw=1, label="ISO 19906 p_G, w = 6 m")
        ax.set_xlabel("time (s)")
        ax.set_ylabel("mean indentor stress (MPa)")
        ax.set_title("Brittle indentation, 0.4 MPa, w = 6 m, 0.11 m/s")
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(folder, "fig_sustained_record.png"), dpi=110)
        plt.close(fig)

        fig, ax = plt.subplots(figsize=(9, 4.5))
        for name, (d, r) in results.items():
            if name.startswith("sus_v") and "_w6_seed4871" in name:
                ax.plot(d[:, 1], d[:, 3] / 1e6, lw=0.6, label=name[4:])
        ax.set_xlabel("time (s)")
        ax.set_ylabel("mean indentor stress (MPa)")
        ax.set_yscale("symlog", linthresh=0.01)
        ax.legend(fontsize=7)
        ax.set_title("Ice velocity 0.02, 0.11, 0.3 m/s (seed 4871)")
        fig.tight_layout()
        fig.savefig(os.path.join(folder, "fig_sustained_speeds.png"), dpi=110)
        plt.close(fig)

    if key in results and results[key][0].shape[1] >= 16:
        d = results[key][0]
        fig, ax = plt.subplots(figsize=(9, 4.5))
        ax.stackplot(d[:, 1], (d[:, 7:15] / 1e6).T, labels=BUDGET)
        ax.plot(d[:, 1], d[:, 6] / 1e6, "k", lw=1.2, label="drive work")
        ax.set_xlabel("time (s)")
        ax.set_ylabel("energy (MJ)")
        ax.set_title("Energy budget, 0.4 MPa, w = 6 m, 0.11 m/s, seed 4871")
        ax.legend(fontsize=7, loc="upper left")
        fig.tight_layout()
        fig.savefig(os.path.join(folder, "fig_sustained_budget.png"), dpi=110)
        plt.close(fig)

    with open(os.path.join(folder, "sustained_summary.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
