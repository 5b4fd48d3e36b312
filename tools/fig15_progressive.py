#!/usr/bin/env python3
"""Paper Fig. 15: progressive integration error of one staircase class with L levels equal in
log2 scale (prefixes of n / 2^(L-1), ..., n / 2, n points optimised) and of the linear ramp (every
prefix), against the number of points taken, from `fsot analyze`'s progressive_error.csv.

    tools/fig15_progressive.py [--fsot build/app/fsot] [--points 4096] [--levels 1 2 4 8]
                               [--realisations 2] [--work DIR] [-o docs/images/fig15-progressive.png]

Scenes written here (the `progressive` presets may replace them): 1024 iterations of
128 directions, `unit` offsets, step 1 for the single level and 2 otherwise (points late in the
order are in few subclasses, so they need the larger step).
"""
import argparse
import pathlib
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from figure_common import read_csv, run_fsot, write_scene


def scene(n, function, step, seed):
    return {"fsot_scene": 1, "name": "fig15", "points": {"count": n},
            "classes": [{"name": "order", "function": function}],
            "optimizer": {"iterations": 1024, "projections": 128, "step_size": step, "offset_scale": "unit",
                          "seed": seed}}


def variants(levels):
    out = []
    for L in levels:
        if L == 1:
            out.append(("1 level (whole set)", {"type": "box", "lo": 0, "hi": 1}, 1.0))
        else:
            pts = [{"c": 0, "w": 1}] + [{"c": 2.0 ** (j - L), "w": (L - j) / L} for j in range(1, L)]
            out.append((f"{L} levels", {"type": "staircase", "points": pts}, 2.0))
    out.append(("linear ramp (every prefix)", {"type": "linear", "points": [{"c": 0, "w": 1}, {"c": 1, "w": 0}]}, 2.0))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fsot", default="build/app/fsot")
    ap.add_argument("--points", type=int, default=4096)
    ap.add_argument("--levels", type=int, nargs="+", default=[1, 2, 4, 8])
    ap.add_argument("--realisations", type=int, default=2)
    ap.add_argument("--work", help="folder for the point sets (default: a temporary one)")
    ap.add_argument("-o", "--output", default="docs/images/fig15-progressive.png")
    args = ap.parse_args()
    work = pathlib.Path(args.work or tempfile.mkdtemp(prefix="fsot_fig15_"))
    work.mkdir(parents=True, exist_ok=True)
    curves = {}
    for k, (label, function, step) in enumerate(variants(args.levels)):
        files = []
        for seed in range(1, args.realisations + 1):
            path = work / f"v{k}_{seed}.txt"
            sc = write_scene(work / f"v{k}_{seed}.json", scene(args.points, function, step, seed))
            run_fsot(args.fsot, "run", sc, "-q", "-o", path)
            files.append(path)
        out = work / f"v{k}_analysis"
        run_fsot(args.fsot, "analyze", *files, "--scene", work / f"v{k}_1.json", "--image", "none", "-q", "-o", out)
        curves[label] = read_csv(out / "progressive_error.csv")
        print(f"{label} done", flush=True)
    files = []
    for seed in range(1, args.realisations + 1):
        path = work / f"white_{seed}.txt"
        run_fsot(args.fsot, "sample", "white", "--points", args.points, "--seed", seed, "-o", path)
        files.append(path)
    run_fsot(args.fsot, "analyze", *files, "--image", "none", "-q", "-o", work / "white_analysis")
    white = read_csv(work / "white_analysis" / "progressive_error.csv")
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, column, title in ((axes[0], "gaussian_mse", "Gaussian integrands"),
                              (axes[1], "heaviside_mse", "Heaviside integrands")):
        ax.loglog(white["points"], white[column], color="grey", ls="--", lw=1, label="white noise")
        for label, c in curves.items():
            ax.loglog(c["points"], c[column], lw=1, label=label)
        ax.set_title(title, fontsize="medium")
        ax.set_xlabel("points taken (prefix of the order)")
        ax.grid(True, which="both", lw=0.3)
    axes[0].set_ylabel(f"MSE (256 integrands, {args.realisations} realisations of {args.points})")
    axes[0].legend(fontsize="small")
    fig.tight_layout()
    pathlib.Path(args.output).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.output, dpi=100)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
