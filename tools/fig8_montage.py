#!/usr/bin/python3
"""2 x 3 montage of dump-image frames of an indentation run (Sayed & Timco 1998, Fig 8).

Takes the PNG frames written by examples/indentation/in.indentation with
-var images yes (names <prefix>.<step>.png, step zero-padded or not), picks six
of them and puts them in a 2 x 3 grid, each titled with its time t = step * dt and,
with --data (the run's data file), the indentor displacement, the mean indentor
stress and the number of broken bonds at that step (the sample at the step, or the
nearest one before it).

Frames are picked as follows: with --steps S1 ... S6 those steps; otherwise six frames
spread evenly over the frames given (first and last included), or, with --tmax T,
over the frames with t <= T. All frames are cropped to the same box, the union of
the non-background parts of the frames (plus a small margin), so that they share one
scale.

The frames show what in.indentation draws: nodes coloured by their mean stress
(compression red, up to 4 MPa; tension cyan, down to -2 MPa; white near 0), nodes next to a broken
bond black. The ice moves down towards the indentor, which is not drawn: a flat
segment w wide, centred under the bottom (front) row.

Usage (Debian's python3, numpy and matplotlib, Agg backend):
  /usr/bin/python3 tools/fig8_montage.py img.*.png --data indentation.dat \\
      --dt 1.78e-4 --tmax 1.2 -o fig8_montage.png
"""

import argparse
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ave_time  # noqa: E402
import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def step_of(path):
    m = re.search(r"\.(\d+)\.png$", os.path.basename(path))
    if not m:
        sys.exit("fig8_montage.py: no step number in %s (want <prefix>.<step>.png)" % path)
    return int(m.group(1))


def read_data(path):
    try:
        return ave_time.read(path)[1]
    except ValueError:
        sys.exit("fig8_montage.py: no data in %s" % path)


def content_box(img, bg_tol=0.02):
    """row/column bounds of the pixels that differ from the corner (background) colour."""
    rgb = img[:, :, :3].astype(float)
    if rgb.max() > 1.0:
        rgb /= 255.0
    bg = rgb[0, 0]
    mask = np.abs(rgb - bg).max(axis=2) > bg_tol
    rows = np.where(mask.any(axis=1))[0]
    cols = np.where(mask.any(axis=0))[0]
    if len(rows) == 0:
        return 0, img.shape[0], 0, img.shape[1]
    return rows[0], rows[-1] + 1, cols[0], cols[-1] + 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("frames", nargs="+", help="PNG frames <prefix>.<step>.png")
    ap.add_argument("--dt", type=float, default=1.78e-4, help="time step (s), default 1.78e-4")
    ap.add_argument("--data", help="the run's data file (displacement, stress, broken bonds in the titles)")
    ap.add_argument("--steps", type=int, nargs=6, help="the six steps to show")
    ap.add_argument("--tmax", type=float, help="spread the six frames over t <= TMAX (s)")
    ap.add_argument("--title", default="Fig 8 (model): stress and cracks during indentation")
    ap.add_argument("--caption", default="ice moves down onto the indentor at the bottom centre; "
                    "black: nodes at broken bonds; red: compression up to 4 MPa",
                    help="second title line (what the colours of the frames mean)")
    ap.add_argument("-o", "--out", default="fig8_montage.png")
    a = ap.parse_args()

    frames = sorted(set(a.frames), key=step_of)
    bystep = {step_of(f): f for f in frames}
    if a.steps:
        missing = [s for s in a.steps if s not in bystep]
        if missing:
            sys.exit("fig8_montage.py: no frame for step(s) %s" % missing)
        pick = [bystep[s] for s in a.steps]
    else:
        pool = frames
        if a.tmax is not None:
            pool = [f for f in frames if step_of(f) * a.dt <= a.tmax + 1e-12]
        if len(pool) < 6:
            sys.exit("fig8_montage.py: %d frames to choose from, need 6" % len(pool))
        idx = np.round(np.linspace(0, len(pool) - 1, 6)).astype(int)
        pick = [pool[i] for i in idx]

    data = read_data(a.data) if a.data else None
    imgs = [mpimg.imread(f) for f in pick]
    boxes = np.array([content_box(im) for im in imgs])
    r0, r1 = boxes[:, 0].min(), boxes[:, 1].max()
    c0, c1 = boxes[:, 2].min(), boxes[:, 3].max()
    m = 6
    r0, c0 = max(0, r0 - m), max(0, c0 - m)
    r1, c1 = min(imgs[0].shape[0], r1 + m), min(imgs[0].shape[1], c1 + m)

    aspect = (r1 - r0) / float(c1 - c0)
    fig, axes = plt.subplots(2, 3, figsize=(12.0, 8.0 * aspect + 1.0))
    for ax, f, im in zip(axes.flat, pick, imgs):
        st = step_of(f)
        t = st * a.dt
        title = "t = %.3f s (step %d)" % (t, st)
        if data is not None:
            k = np.searchsorted(data[:, 0], st, side="right") - 1
            k = max(k, 0)
            title += "\nd = %.3f m, %.2f MPa, %d broken" % (data[k, 2], data[k, 3] / 1e6, int(data[k, 5]))
        ax.imshow(im[r0:r1, c0:c1])
        ax.set_title(title, fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
        print("%s: t = %.4f s" % (f, t))
    fig.suptitle(a.title + ("\n(%s)" % a.caption if a.caption else ""), fontsize=10)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    plt.close(fig)
    print("wrote %s" % a.out)


if __name__ == "__main__":
    main()
