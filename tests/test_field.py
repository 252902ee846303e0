"""Heterogeneous ice (fix ice/field, compute ice/bond/local) on a 2-D lattice:
- statistics: the factors' mean, standard deviation and marginal (Kolmogorov-Smirnov)
  match the request for lognormal, Weibull and truncated normal marginals (corr 0 and
  corr L); for the lognormal marginal with corr L the correlation of ln f at 0.5 L, L,
  2 L, 3 L matches exp(-(r/L)^2) within 3 sampling errors (the error measured over 6
  seeds); bonds at opposite edges of the non-periodic domain are uncorrelated;
- the same seed gives identical factors, another seed independent ones; property ft and
  k with the same seed identical fields;
- invariance: 1 rank and 2 ranks on two processor grids give bit-identical factors;
  restart keeps them (without the fix in the new input);
- the bond styles use them: a bond whose Ft factor is f breaks at f Ft.
"""
import math
import os

import numpy as np

from icetest import LATTICE, check, finish, run, two_atoms, workdir

wd = workdir("field")
NX, NY = 120, 140      # 120 x 70 rows: 8400 nodes, about 24800 bonds
DUMP = """
compute bl all ice/bond/local batom1 batom2 ft k r0 broken
variable x1 atom x
dump d all local 1 ${dumpfile} c_bl[1] c_bl[2] c_bl[3] c_bl[4] c_bl[5] c_bl[6]
dump_modify d format float %.17g
thermo_style custom step f_fld[1] f_fld[2] f_fld[3] f_fld[4]
thermo_modify format float %.15g
run 0
"""


def deck(field, extra=""):
    return LATTICE + f"fix fld all ice/field {field}\n" + extra + DUMP


def factors(name, field, np_=1, extra="", prop=2, **v):
    dump = os.path.join(wd, name + ".txt")
    run(deck(field, extra), wd, dict({"nx": NX, "ny": NY, "ft": 1.0e6, "dumpfile": dump}, **v), np=np_)
    rows = np.loadtxt(dump, skiprows=9)
    rows = rows[np.lexsort((rows[:, 1], rows[:, 0]))]
    return rows


def positions(name, **v):
    """bond mid-points (reference configuration) for the same lattice"""
    dump = os.path.join(wd, name + ".pos")
    d = LATTICE + f"write_dump all custom {dump} id x y modify sort id format float %.17g\n"
    run(d, wd, dict({"nx": NX, "ny": NY, "ft": 1.0e6}, **v))
    a = np.loadtxt(dump, skiprows=9)
    return {int(r[0]): (r[1], r[2]) for r in a}


def ks_stat(sample, cdf):
    x = np.sort(sample)
    n = len(x)
    F = cdf(x)
    return max(np.max(np.arange(1, n + 1) / n - F), np.max(F - np.arange(0, n) / n))


def ncdf(z):
    return 0.5 * np.vectorize(math.erfc)(-np.asarray(z) / math.sqrt(2.0))


cases = [
    ("lognormal 0.3, corr 0", "property ft dist lognormal 0.3 corr 0 seed 11",
     lambda x: ncdf((np.log(x) + 0.5 * math.log(1.09)) / math.sqrt(math.log(1.09))), 0.3),
    ("Weibull m = 5, corr 0", "property ft dist weibull 5 corr 0 seed 12",
     lambda x: 1.0 - np.exp(-(x * math.gamma(1.2)) ** 5), 0.229),
    ("normal 0.2, corr 0", "property ft dist normal 0.2 corr 0 seed 13",
     lambda x: ncdf((x - 1.0) / 0.2), 0.2),
    ("Weibull m = 10, corr 4", "property ft dist weibull 10 corr 4 seed 14",
     lambda x: 1.0 - np.exp(-(x * math.gamma(1.1)) ** 10), 0.120),
]
for label, field, cdf, cov in cases:
    rows = factors(label.split(",")[0].replace(" ", "_").replace("=", ""), field)
    f = rows[:, 2] / 1.0e6
    n = len(f)
    mean, sd = f.mean(), f.std(ddof=1)
    # the truncated normal's mean is 1 and its CoV is a little below 0.2 (truncation at 0 is 5 sd away)
    ks = ks_stat(f, cdf)
    # corr 0: independent values; corr 4: about n_eff = area / (pi L^2) independent ones
    # corr L: about area / (pi L^2) independent values for the mean
    neff = n if "corr 0" in label else (NX * NY / 2 * math.sqrt(3)) / (math.pi * 16)
    se_mean = cov / math.sqrt(neff)
    print(f"{label}: {n} bonds, mean {mean:.5f} (standard error {se_mean:.4f}), standard deviation {sd:.5f} "
          f"(requested {cov}), KS distance {ks:.4f} (1% critical {1.63/math.sqrt(neff):.4f})")
    check(abs(mean - 1.0) < 3.5 * se_mean, f"{label}: mean {mean:.5f} = 1 within 3.5 standard errors")
    check(abs(sd / cov - 1.0) < 4.0 / math.sqrt(2 * neff) + 0.01, f"{label}: standard deviation {sd:.4f} matches {cov}")
    check(ks < 1.63 / math.sqrt(neff), f"{label}: Kolmogorov-Smirnov distance {ks:.4f} below the 1% critical value")

# correlation of ln f against separation, lognormal CoV 0.3, L = 6, over 6 seeds
pos = positions("pos")
L = 6.0
seps = [0.5 * L, L, 2 * L, 3 * L]
est = []
for seed in range(21, 27):
    rows = factors(f"corr_{seed}", f"property ft dist lognormal 0.3 corr {L} seed {seed}")
    mid = np.array([[(pos[int(a)][0] + pos[int(b)][0]) / 2, (pos[int(a)][1] + pos[int(b)][1]) / 2] for a, b in rows[:, :2]])
    lnf = np.log(rows[:, 2] / 1.0e6)
    lnf = (lnf - lnf.mean()) / lnf.std()
    rng = np.random.default_rng(seed)
    pick = rng.choice(len(lnf), 4000, replace=False)
    m, z = mid[pick], lnf[pick]
    d = np.sqrt(((m[:, None, :] - m[None, :, :]) ** 2).sum(-1))
    prod = z[:, None] * z[None, :]
    est.append([prod[(d > s - 0.5) & (d < s + 0.5)].mean() for s in seps])
est = np.array(est)
for k, s in enumerate(seps):
    want = math.exp(-(s / L) ** 2)
    mean, err = est[:, k].mean(), est[:, k].std(ddof=1) / math.sqrt(len(est))
    print(f"corr of ln f at r = {s:.1f} ({s/L:.1f} L): {mean:.3f} +- {err:.3f} (6 seeds), kernel {want:.3f}")
    check(abs(mean - want) < 3 * err + 0.02, f"correlation at {s/L:.1f} L matches the kernel within 3 sampling errors")

# opposite edges of the non-periodic domain (x < 3 and x > NX - 4, same rows): uncorrelated
rows = factors("edges", f"property ft dist lognormal 0.3 corr {L} seed 31")
mid = np.array([[(pos[int(a)][0] + pos[int(b)][0]) / 2, (pos[int(a)][1] + pos[int(b)][1]) / 2] for a, b in rows[:, :2]])
lnf = np.log(rows[:, 2])
yb = np.round(mid[:, 1] / 3.0)
left = {y: lnf[(mid[:, 0] < 3) & (yb == y)].mean() for y in np.unique(yb)}
right = {y: lnf[(mid[:, 0] > NX - 4) & (yb == y)].mean() for y in np.unique(yb)}
keys = [y for y in left if y in right and not math.isnan(left[y]) and not math.isnan(right[y])]
c = np.corrcoef([left[y] for y in keys], [right[y] for y in keys])[0, 1]
err = 1.0 / math.sqrt(len(keys) * 3.0 / (2 * L))    # about one independent value per 2 L of edge
print(f"opposite edges: correlation {c:.3f} over {len(keys)} rows (sampling error about {err:.2f})")
check(abs(c) < 3 * err, "bonds at opposite edges of the non-periodic domain are uncorrelated")

# seeds, properties
a = factors("s41a", f"property ft dist lognormal 0.3 corr {L} seed 41")
b = factors("s41b", f"property ft dist lognormal 0.3 corr {L} seed 41")
c2 = factors("s42", f"property ft dist lognormal 0.3 corr {L} seed 42")
kk = factors("k41", f"property k dist lognormal 0.3 corr {L} seed 41")
check(np.array_equal(a[:, 2], b[:, 2]), "the same seed gives identical factors")
r = np.corrcoef(np.log(a[:, 2]), np.log(c2[:, 2]))[0, 1]
print(f"seeds 41 and 42: correlation of ln f {r:.4f}")
# about area / (pi L^2 / 2) independent values for a correlation coefficient
se_r = 1.0 / math.sqrt((NX * NY / 2 * math.sqrt(3)) / (math.pi * L * L / 2))
check(abs(r) < 4 * se_r, f"different seeds give independent fields (|r| < 4 x {se_r:.3f})")
check(np.allclose(a[:, 2] / 1.0e6, kk[:, 3] / 1.0e9, rtol=1e-14, atol=0), "property k with the same seed: the same field as ft")
check(np.all(kk[:, 2] == 1.0e6) and np.all(a[:, 3] == 1.0e9), "each fix changes only its own property")

# invariance: 1 rank, 2 ranks on two processor grids (bit-identical per-bond values)
one = factors("np1", f"property ft dist weibull 5 corr {L} seed 51")
for grid in ("2 1 1", "1 2 1"):
    deck_p = LATTICE.replace("atom_style bond", f"atom_style bond\nprocessors {grid}") + \
        f"fix fld all ice/field property ft dist weibull 5 corr {L} seed 51\n" + DUMP
    dump = os.path.join(wd, f"np2_{grid.replace(' ', '')}.txt")
    run(deck_p, wd, {"nx": NX, "ny": NY, "ft": 1.0e6, "dumpfile": dump}, np=2)
    rows = np.loadtxt(dump, skiprows=9)
    # atom IDs depend on the ranks that made the atoms: compare the bonds by their values
    by_value = lambda r: r[np.lexsort((r[:, 2], r[:, 4]))][:, 2:]
    check(np.array_equal(by_value(one), by_value(rows)),
          f"2 ranks, processors {grid}: per-bond values (ft, k, r0, broken) bit-identical to 1 rank")

# restart keeps the values (the new input has no ice/field)
rs = os.path.join(wd, "field.restart")
run(deck(f"property ft dist weibull 5 corr {L} seed 51") + f"write_restart {rs}\n",
    wd, {"nx": NX, "ny": NY, "ft": 1.0e6, "dumpfile": os.path.join(wd, "before.txt")})
after = os.path.join(wd, "after.txt")
run(f"""read_restart {rs}
comm_modify vel yes cutoff 3.0
compute bl all ice/bond/local batom1 batom2 ft k r0 broken
dump d all local 1 {after} c_bl[1] c_bl[2] c_bl[3] c_bl[4] c_bl[5] c_bl[6]
dump_modify d format float %.17g
run 0
""", wd)
rows = np.loadtxt(after, skiprows=9)
rows = rows[np.lexsort((rows[:, 1], rows[:, 0]))]
check(np.array_equal(one[:, :5], rows[:, :5]), "restart (without the fix in the new input) keeps the factors and r0")

# the bond styles use the factor: two atoms, Ft = 1e5 N, factor f: breaks at f Ft
two_deck = two_atoms(mass=1.0e3).replace("boundary s s p", "boundary f f p") + """
bond_style ice/brittle
bond_coeff 1 1.0e9 0.0 1.0e5
fix fld all ice/field property ft dist lognormal 0.5 corr 0 seed 77
compute bl all ice/bond/local ft broken
compute cr all ice/cracks
group right id 2
fix p right move linear 1.0e-4 0.0 0.0
variable x2 equal x[2]
timestep 1.0e-3
thermo 1
thermo_style custom step c_cr[1] v_x2
thermo_modify format float %.10g
run 2500
"""
_, out = run(two_deck, wd)
lines = [l.split() for l in out.splitlines() if l.strip() and l.split()[0].isdigit() and len(l.split()) == 3]
# the spring's force k (x2 - r0), r0 = 1 m, at the last step before the break
fmax = max(1.0e9 * (float(l[2]) - 1.0) for l in lines if float(l[1]) < 1)
broke = [int(l[0]) for l in lines if float(l[1]) >= 1]
ft_bond = float([l for l in out.splitlines() if "factor of Ft" in l][0].split("mean")[1].split(",")[0])
print(f"one bond: factor {ft_bond:.6f}, largest force {fmax:.6e} N before it broke at step {broke[0] if broke else None}")
check(broke and abs(fmax / (ft_bond * 1.0e5) - 1.0) < 0.003, "ice/brittle breaks a bond at its factor times Ft")
finish()
