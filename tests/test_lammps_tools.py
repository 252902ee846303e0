"""What LAMMPS's own tools see of broken bonds (doc/broken_bonds.md), with and without
`bond_style ice/brittle broken type N` and with and without the hand-over to pair
ice/contact, on the strip of issue 31 (20 x 10 nodes, top row pulled away at 2 m/s):

- broken type 2: the run is the same step by step as without the keyword (thermo and
  final positions to the last digit; newton_bond on and off, 1 and 2 ranks); `compute
  property/local btype` and `write_data` give the broken bonds type 2, as many as
  compute ice/cracks counts; write_data's Bond Coeffs give type 2 the coefficients of
  type 1; bond_coeff 2 with other values is refused; read_data of that file gives
  the same broken bonds (the bonds of type 2 are broken); a restart keeps the keyword;
- LAMMPS's compute fragment/atom sees 1 fragment while the broken bonds stay in the
  bond and 1-2 special lists (without hand-over); `delete_bonds all bond 2 remove
  special` takes them out, and it then sees the 2 pieces, like ice/fragment/atom;
- without the keyword every bond keeps type 1: property/local and write_data cannot
  tell broken bonds from intact ones, and compute bond/local shows an open broken bond
  with force 0 and engpot 0;
- with pair ice/contact the broken bonds of the separated pieces are handed over:
  removed from the bond lists (the Bonds count, write_data, property/local) and from
  the 1-2 special lists, so compute fragment/atom sees the 2 pieces."""
import os
from icetest import FRACTURE, check, finish, run, thermo, workdir

wd = workdir("lammps_tools")
STRIP = {"nx": 20, "ny": 10, "ft": 4e5, "vpull": 2.0, "steps": 20000, "every": 1000}


def deck(broken=False, contacts=False, extra=""):
    d = FRACTURE
    if broken:
        d = d.replace("bond/types 1", "bond/types 2").replace("bond_style ${style}", "bond_style ${style} broken type 2")
    if contacts:
        d += "pair_style ice/contact\npair_coeff 1 1 kn 1e9 d 1.0\n"
    return d + """
compute fa all ice/fragment/atom
compute lf all fragment/atom
compute pl all property/local btype batom1 batom2
compute bl all bond/local dist force engpot
compute ib all ice/bond/local broken
thermo_style custom step atoms bonds c_cr[1] c_cr[3] pe ke f_ftop[2]
thermo_modify norm no format float %.15g lost error
dump da all custom ${steps} atoms_${tag}.dump id x y c_fa c_lf
dump_modify da sort id format float %.17g
dump dl all local ${steps} bonds_${tag}.dump c_pl[1] c_pl[2] c_pl[3] c_bl[1] c_bl[2] c_bl[3] c_ib
""" + extra


def last_snapshot(path, item):
    snaps, mode = [], False
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM: " + item):
                snaps.append([])
                mode = True
                continue
            if line.startswith("ITEM:"):
                mode = False
                continue
            if mode:
                snaps[-1].append(line.split())
    return snaps[-1] if snaps else []


def data_section(path, name):
    """Rows of a section of a LAMMPS data file."""
    rows, inside = [], False
    with open(path) as f:
        lines = f.read().splitlines()
    for k, line in enumerate(lines):
        if line.split("#")[0].strip() == name:
            inside, start = True, k + 2
            break
    if not inside:
        return rows
    for line in lines[start:]:
        if not line.strip():
            break
        rows.append(line.split())
    return rows


def pieces(atoms, col):
    return len({r[col] for r in atoms})


WRITE = """
write_data data_${tag}.data
"""
# ------------------------------------------------ broken type 2: the same run, retyped
for newton, np in (("on", 1), ("off", 1), ("on", 2)):
    res = {}
    for broken in (False, True):
        tag = f"{'bt' if broken else 'plain'}_{newton}_{np}"
        _, out = run(deck(broken, extra="run ${steps}\n" + WRITE), wd, dict(STRIP, newton=newton, tag=tag), np=np)
        rows = thermo(out)
        atoms = last_snapshot(os.path.join(wd, f"atoms_{tag}.dump"), "ATOMS")
        bonds = last_snapshot(os.path.join(wd, f"bonds_{tag}.dump"), "ENTRIES")
        data_bonds = data_section(os.path.join(wd, f"data_{tag}.data"), "Bonds")
        coeffs = data_section(os.path.join(wd, f"data_{tag}.data"), "Bond Coeffs")
        res[broken] = (rows, atoms, bonds, data_bonds, coeffs)
    label = f"newton_bond {newton}, {np} rank(s)"
    (r0, a0, b0, d0, c0), (r1, a1, b1, d1, c1) = res[False], res[True]
    nbroken = int(r1[-1]["c_cr[1]"])
    same = len(r0) == len(r1) and all(x == y for x, y in zip(r0, r1))
    check(same and [a[1:3] for a in a0] == [a[1:3] for a in a1] and nbroken > 20,
          f"{label}: broken type 2 changes nothing in the run: {len(r1)} thermo rows (pe, ke, force, cracks) "
          f"and the final positions to 17 digits are the same; {nbroken} bonds broken")
    types1 = [int(b[0]) for b in b1]
    check(types1.count(2) == nbroken and types1.count(1) == int(r1[-1]["c_cr[3]"]),
          f"{label}: compute property/local btype: {types1.count(2)} bonds of type 2 = the {nbroken} broken ones "
          f"of compute ice/cracks, {types1.count(1)} of type 1")
    check(all((int(b[0]) == 2) == (float(b[6]) == 1.0) for b in b1),
          f"{label}: btype 2 exactly where compute ice/bond/local says broken")
    check([int(b[0]) for b in b0] == [1] * len(b0) and {int(d[1]) for d in d0} == {1},
          f"{label}: without the keyword every bond shows type 1 in property/local and write_data")
    dtypes = [int(d[1]) for d in d1]
    check(dtypes.count(2) == nbroken and len(d1) == int(r1[-1]["Bonds"]),
          f"{label}: write_data: {dtypes.count(2)} of its {len(d1)} Bonds have type 2")
    check(len(c1) == 2 and c1[0][1:] == c1[1][1:] and c1[0][1:] == c0[0][1:],
          f"{label}: write_data's Bond Coeffs: type 2 = type 1 = {' '.join(c1[0][1:])}")
    check(pieces(a1, 4) == 1 and pieces(a1, 3) == 2,
          f"{label}: compute fragment/atom sees {pieces(a1, 4)} fragment, ice/fragment/atom {pieces(a1, 3)}")
    check([b[3:6] for b in b0] == [b[3:6] for b in b1],
          f"{label}: compute bond/local gives every bond the same dist, force and engpot with and without the keyword")
    open_broken = [b for b in b1 if int(b[0]) == 2 and float(b[3]) > 1.2]
    check(open_broken and all(float(b[4]) == 0.0 and float(b[5]) == 0.0 for b in open_broken),
          f"{label}: compute bond/local: the {len(open_broken)} open broken bonds have force 0 and engpot 0")

# ------------------ two intact types (k, Ft differ): types 1, 2 break into 3, 4
def two_types(broken):
    d = FRACTURE.replace("bond/types 1", "bond/types 4" if broken else "bond/types 2")
    d = d.replace("bond_style ${style}", "region lft block INF 8 INF INF INF INF units box\ngroup lft region lft\n"
                  "set group lft bond 2\nbond_style ${style}" + (" broken type 3" if broken else ""))
    d = d.replace('if "${style} == ice/brittle" then "bond_coeff 1 ${k} ${b} ${ft}" else "bond_coeff 1 ${coeffs}"',
                  "bond_coeff 1 ${k} ${b} ${ft}\nbond_coeff 2 2e9 ${b} 3e5")
    return d + """
compute pl all property/local btype
compute ib all ice/bond/local broken
thermo_style custom step atoms bonds c_cr[1] c_cr[3] pe ke f_ftop[2]
thermo_modify norm no format float %.15g lost error
dump dl all local ${steps} types_${tag}.dump c_pl c_ib
run ${steps}
"""


two = {}
for broken in (False, True):
    tag = f"two_{int(broken)}"
    _, out = run(two_types(broken), wd, dict(STRIP, vpull=0.1, b=2.8e4, steps=6000, tag=tag))
    two[broken] = (thermo(out), last_snapshot(os.path.join(wd, f"types_{tag}.dump"), "ENTRIES"))
(r0, b0), (r1, b1) = two[False], two[True]
pairs0 = [(int(b[0]), float(b[1])) for b in b0]
pairs1 = [(int(b[0]), float(b[1])) for b in b1]
want = [(t + 2 if broken == 1.0 else t, broken) for t, broken in pairs0]
n3, n4 = [t for t, _ in pairs1].count(3), [t for t, _ in pairs1].count(4)
check(r0 == r1 and pairs1 == want and n3 > 0 and n4 > 0,
      f"two bond types (k 1e9 and 2e9 N/m, Ft 4e5 and 3e5 N), broken type 3: the same run as without the keyword "
      f"({len(r1)} thermo rows); broken bonds of type 1 show type 3 ({n3}), of type 2 type 4 ({n4})")

# ------------------ the other laws: ice/viscoelastic and ice/softening, the same run
for style, coeffs in (("ice/viscoelastic", "1e9 1.9e7 3 4e5"), ("ice/softening", "1e9 2.8e4 4e5 400")):
    rows = {}
    for broken in (False, True):
        tag = f"{style.split('/')[1]}_{int(broken)}"
        _, out = run(deck(broken, extra="run ${steps}\n"), wd,
                     dict(STRIP, vpull=0.1, steps=6000, style=style, coeffs=coeffs, tag=tag))
        rows[broken] = (thermo(out), last_snapshot(os.path.join(wd, f"bonds_{tag}.dump"), "ENTRIES"))
    (r0, _), (r1, b1) = rows[False], rows[True]
    nb = int(r1[-1]["c_cr[1]"])
    check(r0 == r1 and nb > 0 and [int(b[0]) for b in b1].count(2) == nb,
          f"{style} broken type 2: the same run as without it ({len(r1)} thermo rows), its {nb} broken bonds of type 2")

# --------------------------- delete_bonds on the broken type, then fragment/atom
DELETE = """
run ${steps}
variable nb0 equal bonds
variable nbroken equal c_cr[1]
print "BEFORE bonds = $(v_nb0) broken = $(v_nbroken)"
delete_bonds all bond 2 remove special
compute lf2 all fragment/atom
compute lfmax all reduce max c_lf2
compute famax all reduce max c_fa
thermo_style custom step bonds c_cr[1] c_cr[3] c_lfmax c_famax
run 100
print "AFTER bonds = $(bonds) broken = $(c_cr[1]) intact = $(c_cr[3]) lf = $(c_lfmax) fa = $(c_famax)"
"""
from icetest import values
_, out = run(deck(True, extra=DELETE), wd, dict(STRIP, tag="delete"))
before, after = values(out, "BEFORE"), values(out, "AFTER")
check(after["bonds"] == before["bonds"] - before["broken"] and after["broken"] == 0
      and after["intact"] == after["bonds"],
      f"delete_bonds all bond 2 remove special: {before['bonds']:.0f} -> {after['bonds']:.0f} bonds (the "
      f"{before['broken']:.0f} broken ones gone; ice/cracks no longer counts them), the run goes on")
atoms = last_snapshot(os.path.join(wd, "atoms_delete.dump"), "ATOMS")
check(after["lf"] == after["fa"] and after["lf"] > 1,
      f"after delete_bonds ... special, compute fragment/atom sees the 2 pieces: largest ID {after['lf']:.0f} "
      f"= ice/fragment/atom's {after['fa']:.0f}")

# delete_bonds without remove: the broken bonds are turned off (type -2), still listed
OFF = """
run ${steps}
variable nb0 equal bonds
print "BEFORE bonds = $(v_nb0) broken = $(c_cr[1]) intact = $(c_cr[3])"
delete_bonds all bond 2
compute lfmax all reduce max c_lf
compute famax all reduce max c_fa
thermo_style custom step bonds c_cr[1] c_cr[3] c_lfmax c_famax
undump dl
dump dl2 all local 100 bonds_off2.dump c_pl[1]
run 100
print "AFTER bonds = $(bonds) broken = $(c_cr[1]) intact = $(c_cr[3]) lf = $(c_lfmax) fa = $(c_famax)"
"""
_, out = run(deck(True, extra=OFF), wd, dict(STRIP, tag="off"))
before, after = values(out, "BEFORE"), values(out, "AFTER")
bonds = last_snapshot(os.path.join(wd, "bonds_off2.dump"), "ENTRIES")
check(after["bonds"] == before["bonds"] and after["broken"] == 0 and after["intact"] == before["intact"]
      and after["lf"] == 1 and after["fa"] > 1 and [int(b[0]) for b in bonds].count(-2) == before["broken"],
      f"delete_bonds all bond 2 (no remove): the {before['broken']:.0f} broken bonds get type -2 "
      f"(property/local lists them so), stay in the lists ({after['bonds']:.0f} bonds), compute fragment/atom "
      f"still sees 1 fragment, ice/cracks counts them in neither [1] nor [3]")

# ------------------------------------------------- read_data of the written file
READ = """
units si
dimension 2
boundary s s p
atom_style bond
atom_modify map array
comm_modify vel yes
newton on on
special_bonds lj 0.0 1.0 1.0 coul 0.0 1.0 1.0
bond_style ice/brittle broken type 2
read_data data_bt_on_1.data extra/special/per/atom 10
compute cr all ice/cracks
compute fa all ice/fragment/atom
compute famax all reduce max c_fa
comm_modify cutoff 3.0
thermo_style custom step bonds c_cr[1] c_cr[3] c_famax
run 0
print "READ broken = $(c_cr[1]) intact = $(c_cr[3]) fa = $(c_famax)"
"""
_, out0 = run(deck(True, extra="compute famax all reduce max c_fa\nthermo_style custom step c_cr[1] c_famax\n"
                               "run ${steps}\nprint \"REF broken = $(c_cr[1]) fa = $(c_famax)\"\n"),
              wd, dict(STRIP, tag="ref"))
ref = values(out0, "REF")
_, out = run(READ, wd)
got = values(out, "READ")
check(got["broken"] == ref["broken"] and got["fa"] == ref["fa"],
      f"read_data of write_data's file with broken type 2: {got['broken']:.0f} broken bonds (the bonds of type 2), "
      f"fragments as before (largest fragment ID {got['fa']:.0f})")
_, out = run(READ.replace("bond_style ice/brittle broken type 2", "bond_style ice/brittle"), wd)
plain = values(out, "READ")
check(plain["broken"] == 0 and plain["fa"] == 1,
      f"the same file read without the keyword: its bonds of type 2 are ordinary bonds ({plain['broken']:.0f} broken, "
      f"1 fragment)")
_, out = run(READ.replace("bond_style ice/brittle broken type 2", "bond_style ice/brittle")
             .replace("data_bt_on_1.data", "data_plain_on_1.data"), wd)
plain = values(out, "READ")
check(plain["broken"] == 0 and plain["fa"] == 1,
      f"write_data without the keyword, read back: every bond intact again ({plain['broken']:.0f} broken, 1 fragment)")
rc, out = run(READ.replace("read_data data_bt_on_1.data extra/special/per/atom 10",
                           "read_data data_bt_on_1.data extra/special/per/atom 10\nbond_coeff 2 2e9 0 4e5"),
              wd, expect_ok=False)
err = [l for l in out.splitlines() if l.startswith("ERROR")]
check(rc != 0 and err and "broken type of type 1" in err[0],
      f"bond_coeff 2 with other values than type 1's is refused: {err[0] if err else '(no error)'}")

# ------------------------------------------- restart: the keyword goes with it
# pulled at 0.1 m/s with dashpots, bonds break until step ~5500: those that break after a
# restart at step 4250 must be retyped too
# compute reduce of local values: LAMMPS 4 Feb 2025 wants `inputs local`, 29 Sep 2021 does
# not know the keyword (the suite runs against both; ICE_TEST_LMP is the 2025 binary)
INPUTS = " inputs local" if os.environ.get("ICE_TEST_LMP") else ""
COUNT = """
compute pc all property/local btype
compute n2 all reduce sum c_pc""" + INPUTS + """
variable n2 equal c_n2-c_cr[3]-c_cr[1]
thermo_style custom step c_cr[1] v_n2
thermo_modify norm no format float %.15g lost error
"""
SLOW = dict(STRIP, vpull=0.1, b=2.8e4, steps=6000)
_, outc = run(deck(True, extra=COUNT + "run 4250\nrun 1750\nprint \"CONT broken = $(c_cr[1]) type2 = $(v_n2)\"\n"),
              wd, dict(SLOW, tag="cont"))
run(deck(True, extra="run 4250\nwrite_restart half.restart\n"), wd, dict(SLOW, tag="half"))
RESTART = """
read_restart half.restart
comm_modify cutoff 3.0 vel yes
neighbor 0.3 bin
neigh_modify delay 0 every 1 check yes
fix 1 all nve
fix 2 all enforce2d
fix ftop top setforce 0.0 0.0 0.0
fix fbot bot setforce 0.0 0.0 0.0
compute cr all ice/cracks
timestep 1.0e-4
""" + COUNT + """
run 1750
print "RESTART broken = $(c_cr[1]) type2 = $(v_n2)"
"""
_, outr = run(RESTART, wd)
cont, rest = values(outc, "CONT"), values(outr, "RESTART")
half = thermo(outc)
at = [r for r in half if r["Step"] == 4250]
check(at and 0 < at[-1]["c_cr[1]"] < cont["broken"] and rest["broken"] == cont["broken"]
      and rest["type2"] == rest["broken"] == cont["type2"],
      f"restart at step 4250 ({at[-1]['c_cr[1]']:.0f} broken then): {rest['broken']:.0f} broken at step 6000 as in "
      f"the continuous run ({cont['broken']:.0f}), all {rest['type2']:.0f} of type 2 (the keyword is in the restart)")

# ------------------------------ the hand-over: pair ice/contact removes them
HAND = """
compute lfmax all reduce max c_lf
compute famax all reduce max c_fa
thermo_style custom step bonds c_cr[1] c_cr[3] c_lfmax c_famax
thermo_modify norm no format float %.15g lost error
run ${steps}
print "HAND bonds = $(bonds) broken = $(c_cr[1]) intact = $(c_cr[3]) lf = $(c_lfmax) fa = $(c_famax)"
write_data data_hand.data
"""
for broken in (False, True):
    tag = f"hand_{int(broken)}"
    _, out = run(deck(broken, contacts=True, extra=HAND), wd, dict(STRIP, tag=tag))
    h = values(out, "HAND")
    bonds = last_snapshot(os.path.join(wd, f"bonds_{tag}.dump"), "ENTRIES")
    data_bonds = data_section(os.path.join(wd, "data_hand.data"), "Bonds")
    label = f"pair ice/contact{', broken type 2' if broken else ''}"
    check(h["bonds"] == h["intact"] and h["bonds"] + h["broken"] == 541 and len(data_bonds) == h["bonds"]
          and len(bonds) == h["bonds"],
          f"{label}: the {h['broken']:.0f} broken bonds are handed over: {h['bonds']:.0f} bonds left, all intact, in "
          f"thermo, property/local ({len(bonds)} rows) and write_data ({len(data_bonds)}); ice/cracks still counts them")
    check(h["lf"] == h["fa"] and h["lf"] > 1,
          f"{label}: compute fragment/atom sees the 2 pieces (largest ID {h['lf']:.0f} = ice/fragment/atom's)")
finish()
