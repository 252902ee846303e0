"""Frames of a LAMMPS text dump (dump custom: ITEM: ATOMS, dump local: ITEM: ENTRIES)."""
import numpy as np


def read_dump(path):
    """list of (step, {column: array}), the columns in the dump's order"""
    frames = []
    with open(path) as fh:
        lines = fh.read().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            j = i + 4
            while not lines[j].startswith(("ITEM: ATOMS", "ITEM: ENTRIES")):
                j += 1
            cols = lines[j].split()[2:]
            d = np.array([[float(w) for w in ln.split()] for ln in lines[j + 1:j + 1 + n]]).reshape(n, len(cols))
            frames.append((step, {c: d[:, k] for k, c in enumerate(cols)}))
            i = j + 1 + n
        else:
            i += 1
    return frames
