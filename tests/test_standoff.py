"""tools/standoff.py on dumps with a known answer (no LAMMPS run): a triangular patch of
10 x 6 nodes (spacing 1 m) whose front row touches the indentor at step 0; at step 100
the patch has moved 2 m away from the face, one interior node has lost all its bonds,
and 3 loose nodes lie in front of the indentor; at step 200 the bond dump is empty.
- step 0: the rigid sheet (nodes with at least 4 intact bonds) is every node the test
  counts with 4 or more bonds, and it touches the face (stand-off 0);
- step 100: stand-off 2.00 m (the front row's disks 2 m from the face), buffer 3 nodes,
  one rigid node fewer;
- step 200: no intact bond, so no sheet: no stand-off, and no crash.
The reduced indentation of tests/test_sustained.py runs the tool on a real record."""
import math
import os
import subprocess

from icetest import ROOT, check, finish, workdir

wd = workdir("standoff")
TOOL = os.path.join(ROOT, "tools", "standoff.py")

# the patch: rows 0.866 m apart, every other row shifted by half a spacing
nodes = {}
tag = 0
for r in range(6):
    for c in range(10):
        tag += 1
        nodes[tag] = (c + 0.5 * (r % 2), r * math.sqrt(3.0) / 2.0)
bonds = [(i, j) for i in nodes for j in nodes
         if i < j and math.dist(nodes[i], nodes[j]) < 1.1]
coord = {t: sum(1 for b in bonds if t in b) for t in nodes}
rigid0 = sum(1 for t in nodes if coord[t] >= 4)
lost = 25    # an interior node (row 2, column 4): 6 bonds, its neighbours keep >= 4
check(coord[lost] == 6, f"node {lost} is interior ({coord[lost]} bonds)")
xs = [p[0] for p in nodes.values()]
xc = 0.5 * (min(xs) + max(xs))


def atoms_block(step, pos):
    lines = [f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(pos)}\n",
             "ITEM: BOX BOUNDS ss ss pp\n-1 11\n-1 10\n-0.5 0.5\nITEM: ATOMS id x y\n"]
    lines += [f"{t} {x:.6f} {y:.6f}\n" for t, (x, y) in pos.items()]
    return "".join(lines)


def bonds_block(step, rows):
    lines = [f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ENTRIES\n{len(rows)}\n",
             "ITEM: BOX BOUNDS ss ss pp\n-1 11\n-1 10\n-0.5 0.5\nITEM: ENTRIES c_bl[1] c_bl[2] c_bl[3] c_bl[4]\n"]
    lines += [f"{i} {j} 400000 {br}\n" for i, j, br in rows]
    return "".join(lines)


moved = {t: (x, y + 2.0) for t, (x, y) in nodes.items()}
loose = {1001: (xc, 0.6), 1002: (xc - 1.0, 0.7), 1003: (xc + 1.0, 0.8)}
with open(os.path.join(wd, "b.dump.atoms"), "w") as f:
    f.write(atoms_block(0, nodes) + atoms_block(100, {**moved, **loose}) + atoms_block(200, moved))
with open(os.path.join(wd, "b.dump"), "w") as f:
    f.write(bonds_block(0, [(i, j, 0) for i, j in bonds]))
    f.write(bonds_block(100, [(i, j, 1 if lost in (i, j) else 0) for i, j in bonds]))
    f.write(bonds_block(200, []))
# the deck's record: step, time, displacement, stress, crack, broken
with open(os.path.join(wd, "rec.dat"), "w") as f:
    f.write("# step time disp stress crack broken\n")
    for step in range(0, 201, 10):
        f.write(f"{step} {step * 1e-3} {step * 0.02} 0 0 0\n")

res = subprocess.run(["/usr/bin/python3", TOOL, os.path.join(wd, "b.dump"), os.path.join(wd, "rec.dat"),
                      "--l", "1.0", "--w", "4.0", "--min-nodes", "20"],
                     capture_output=True, text=True, timeout=120)
print(res.stdout, res.stderr[-2000:])
check(res.returncode == 0, "standoff.py runs (an empty bond dump included)")
table = {int(c[0]): c for c in ([x.strip() for x in line.split("|")[1:-1]] for line in res.stdout.splitlines()
                                if line.startswith("| ") and line[2].isdigit())}
check(sorted(table) == [0, 100, 200], f"one row per dumped step ({sorted(table)})")
if sorted(table) == [0, 100, 200]:
    s0, s1, s2 = table[0], table[100], table[200]
    check(float(s0[2]) == 0.0 and int(s0[4]) == rigid0,
          f"step 0: rigid sheet {s0[4]} nodes (counted {rigid0} with >= 4 bonds), stand-off {s0[2]} m")
    check(abs(float(s1[2]) - 2.0) < 0.005 and int(s1[3]) == 3 and int(s1[4]) == rigid0 - 1,
          f"step 100: stand-off {s1[2]} m (2.00), buffer {s1[3]} (3), sheet {s1[4]} ({rigid0 - 1})")
    check(s2[2] == "nan" and int(s2[4]) == 0, f"step 200: no intact bond, no sheet (stand-off {s2[2]}, sheet {s2[4]})")
finish()
