#!/usr/bin/env python3
"""Paper Fig. 15: progressive integration error of staircase classes with L levels equal in
log2 scale and of the linear ramp (every prefix), against the number of points taken, from
`fsot analyze`'s progressive_error.csv.

    tools/fig15_progressive.py [--fsot build/app/fsot] [--points 4096] [--realisations 2]
                               [--work DIR] [-o docs/images/fig15-progressive.png]

The curves are the presets as shipped: `blue-noise` (1 level: only the whole set is optimised),
`progressive-steps` (5 levels, 256 ... 4096 points) and `progressive` (the ramp), and a 2-level
staircase (n / 2 and n) with `progressive-steps`' settings.
"""
import argparse
import pathlib
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from figure_common import preset_scene, read_csv, run_fsot, write_scene


def variants(fsot, n, seed):
    """(label, scene) of each curve."""
    two = preset_scene(fsot, "progressive-steps", n, seed)
    two["classes"][0]["function"] = {"type": "staircase", "points": [[0.0, 1.0], [0.5, 0.5]]}
    return [("1 level (whole set: blue-noise)", preset_scene(fsot, "blue-noise", n, seed)),
            ("2 levels (n/2, n)", two),
            ("5 levels (progressive-steps)", preset_scene(fsot, "progressive-steps", n, seed)),
            ("linear ramp (progressive)", preset_scene(fsot, "progressive", n, seed))]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fsot", default="build/app/fsot")
    ap.add_argument("--points", type=int, default=4096)
    ap.add_argument("--realisations", type=int, default=2)
    ap.add_argument("--work", help="folder for the point sets (default: a temporary one)")
    ap.add_argument("-o", "--output", default="docs/images/fig15-progressive.png")
    args = ap.parse_args()
    work = pathlib.Path(args.work or tempfile.mkdtemp(prefix="fsot_fig15_"))
    work.mkdir(parents=True, exist_ok=True)
    files = {}  # label -> point files, one per seed
    for seed in range(1, args.realisations + 1):
        for k, (label, scene) in enumerate(variants(args.fsot, args.points, seed)):
            path = work / f"v{k}_{seed}.txt"
            run_fsot(args.fsot, "run", write_scene(work / f"v{k}_{seed}.json", scene), "-q", "-o", path)
            files.setdefault(label, []).append(path)
    curves = {}
    for k, label in enumerate(files):
        out = work / f"v{k}_analysis"
        run_fsot(args.fsot, "analyze", *files[label], "--scene", work / f"v{k}_1.json", "--image", "none", "-q",
                 "-o", out)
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
