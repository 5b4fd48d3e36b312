#!/usr/bin/env python3
"""Paper Fig. 14: Monte-Carlo integration error against the number of points for FSOT blue noise
with and without axis priority (30 % of the directions along x or y, Fig. 7h), white noise and
Owen-scrambled Sobol (`fsot sample`), on three integrand families:
  isotropic Gaussians exp(-|x - c|^2 / (2 s^2)), c in the square, s in [0.1, 0.4];
  Heavisides 1[(x - p) . v > 0], v a uniform direction;
  axis-aligned Heavisides 1[x_k > p] (the variation Fig. 14's right-hand integrand has).

    tools/fig14_integration.py [--fsot build/app/fsot] [--realisations 5] [--max-points 4096]
                               [--integrands 64] [--work DIR] [-o docs/images/fig14-integration.png]

MSE is averaged over the integrands and the realisations (seeds 1..R). FSOT sets are the
`blue-noise` preset as shipped at each N, with axis probability 0 ("FSOT") and 0.3.
"""
import argparse
import csv
import pathlib
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from figure_common import gaussian_integral, halfplane_fraction, preset_scene, read_points, run_fsot, write_scene


def integrands(count, rng):
    """(name, f(X) -> values, exact integral) for each family."""
    families = {"Gaussian (isotropic)": [], "Heaviside (random direction)": [], "Heaviside (axis-aligned)": []}
    for _ in range(count):
        c, s = rng.random(2), 0.1 + 0.3 * rng.random()
        families["Gaussian (isotropic)"].append(
            (lambda X, c=c, s=s: np.exp(-((X - c) ** 2).sum(1) / (2 * s * s)), gaussian_integral(c, s)))
        p, a = rng.random(2), rng.random() * 2 * np.pi
        v = np.array([np.cos(a), np.sin(a)])
        families["Heaviside (random direction)"].append(
            (lambda X, p=p, v=v: ((X - p) @ v > 0).astype(float), halfplane_fraction(v, p @ v)))
        k, t = rng.integers(2), rng.random()
        families["Heaviside (axis-aligned)"].append((lambda X, k=k, t=t: (X[:, k] > t).astype(float), 1 - t))
    return families


def point_sets(fsot, work, n, seed):
    out = {}
    for name, axis in (("FSOT", 0.0), ("FSOT, axis priority 0.3", 0.3)):
        scene = write_scene(work / f"s_{n}_{seed}_{axis}.json",
                            preset_scene(fsot, "blue-noise", n, seed, axis_probability=axis))
        path = work / f"fsot_{n}_{seed}_{axis}.txt"
        run_fsot(fsot, "run", scene, "-q", "-o", path)
        out[name] = path
    for name, kind in (("white noise", "white"), ("Owen-scrambled Sobol", "sobol")):
        path = work / f"{kind}_{n}_{seed}.txt"
        run_fsot(fsot, "sample", kind, "--points", n, "--seed", seed, "-o", path)
        out[name] = path
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fsot", default="build/app/fsot")
    ap.add_argument("--realisations", type=int, default=5)
    ap.add_argument("--max-points", type=int, default=4096)
    ap.add_argument("--integrands", type=int, default=64)
    ap.add_argument("--work", help="folder for the point sets (default: a temporary one)")
    ap.add_argument("-o", "--output", default="docs/images/fig14-integration.png")
    args = ap.parse_args()
    work = pathlib.Path(args.work or tempfile.mkdtemp(prefix="fsot_fig14_"))
    work.mkdir(parents=True, exist_ok=True)
    families = integrands(args.integrands, np.random.default_rng(14))
    sizes = [n for n in (2 ** k for k in range(4, 17)) if n <= args.max_points]
    mse = {}  # (family, set) -> list over sizes
    for n in sizes:
        sums = {}
        for seed in range(1, args.realisations + 1):
            for set_name, path in point_sets(args.fsot, work, n, seed).items():
                X = read_points(path)
                for family, fs in families.items():
                    err = np.mean([(f(X).mean() - exact) ** 2 for f, exact in fs])
                    sums[(family, set_name)] = sums.get((family, set_name), 0.0) + err / args.realisations
        for key, v in sums.items():
            mse.setdefault(key, []).append(v)
        print(f"{n} points done", flush=True)
    fig, axes = plt.subplots(1, len(families), figsize=(12, 3.8))
    styles = {"white noise": ("grey", "--"), "Owen-scrambled Sobol": ("tab:green", "-"),
              "FSOT": ("tab:blue", "-"), "FSOT, axis priority 0.3": ("tab:red", "-")}
    for ax, family in zip(axes, families):
        for set_name, (colour, ls) in styles.items():
            ax.loglog(sizes, mse[(family, set_name)], color=colour, ls=ls, marker="o", ms=3, label=set_name)
        ax.set_title(family, fontsize="medium")
        ax.set_xlabel("points N")
        ax.grid(True, which="both", lw=0.3)
    axes[0].set_ylabel(f"MSE ({args.integrands} integrands, {args.realisations} realisations)")
    axes[0].legend(fontsize="small")
    fig.tight_layout()
    pathlib.Path(args.output).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.output, dpi=100)
    print(f"wrote {args.output}")
    with open(pathlib.Path(args.output).with_suffix(".csv"), "w", newline="") as f:
        out = csv.writer(f)  # quotes the set names that hold commas
        out.writerow(["family", "set", *sizes])
        for (family, set_name), v in mse.items():
            out.writerow([family, set_name, *(f"{x:.6g}" for x in v)])


if __name__ == "__main__":
    main()
