"""Reading the files that LAMMPS's fix ave/time writes (the IceLattice examples' data):
'#' comment lines, the last of them naming the columns (TimeStep v_t ...), then rows."""
import numpy as np


def read(path):
    """(column names or None, rows as a 2-D array); rows of another length are skipped."""
    header, rows = None, []
    with open(path) as fh:
        for line in fh:
            s = line.strip()
            if not s:
                continue
            if s.startswith("#"):
                if not rows:
                    header = s.lstrip("#").split()
                continue
            rows.append([float(w) for w in s.split()])
    if not rows:
        raise ValueError(f"{path}: no data lines")
    ncol = len(rows[0])
    data = np.array([r for r in rows if len(r) == ncol])
    if header is not None and len(header) != ncol:
        header = None
    return header, data


def columns(path, names, fallback):
    """The columns called `names` (fix ave/time names, e.g. v_t); without such a header,
    the column indices `fallback` (a dict: column count -> list of indices)."""
    header, data = read(path)
    if header is not None and all(n in header for n in names):
        idx = [header.index(n) for n in names]
    elif data.shape[1] in fallback:
        idx = fallback[data.shape[1]]
    else:
        raise ValueError(f"{path}: no columns {names} and {data.shape[1]} columns")
    return tuple(data[:, i] for i in idx)
