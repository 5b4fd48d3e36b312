#!/usr/bin/env python3
"""Plots the CSV files of `fsot analyze` (docs/analysis.md).

    tools/plot_analysis.py DIR [DIR ...] [-o OUT]

Writes into OUT (default: the first DIR):
  radial_average.png     radial power of every subset of every DIR, frequency in units of
                         sqrt(m) (UTK's axis; 1.0 is the frequency of a regular grid of m points)
  anisotropy.png         anisotropy in dB per ring (PSA's definition)
  progressive_error.png  integration MSE against the number of points, log-log, with the
                         1/N slope of white noise for reference (DIRs that have the file)

Needs python3-matplotlib and python3-numpy (tools/install-deps installs both).
"""
import argparse
import csv
import pathlib

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt
import numpy as np


def read_columns(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: np.array([float(r[key]) for r in rows]) for key in rows[0]} if rows else {}


def radial_files(directory):
    return sorted(pathlib.Path(directory).glob("*_radial.csv"))


def series_name(directory, path, many_dirs):
    label = path.name[: -len("_radial.csv")]
    return f"{pathlib.Path(directory).name}: {label}" if many_dirs else label


def plot_radial(dirs, out, column, ylabel, filename, log_y):
    fig, ax = plt.subplots(figsize=(7, 4))
    for d in dirs:
        for path in radial_files(d):
            data = read_columns(path)
            if data:
                ax.plot(data["frequency"], data[column], lw=1, label=series_name(d, path, len(dirs) > 1))
    if column == "power":
        ax.axhline(1.0, color="grey", lw=0.5, ls="--")  # white noise
    ax.set_xlabel("frequency / sqrt(m)  (UTK units; PSA's axis is twice this)")
    ax.set_ylabel(ylabel)
    if log_y:
        ax.set_yscale("log")
    ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(out / filename, dpi=150)
    plt.close(fig)


def plot_progressive(dirs, out):
    curves = [(d, read_columns(pathlib.Path(d) / "progressive_error.csv"))
              for d in dirs if (pathlib.Path(d) / "progressive_error.csv").exists()]
    if not curves:
        return
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, column, title in zip(axes, ["gaussian_mse", "heaviside_mse"], ["Gaussian", "Heaviside"]):
        for d, data in curves:
            ax.loglog(data["points"], data[column], lw=1, label=pathlib.Path(d).name)
        n = curves[0][1]["points"]
        first = curves[0][1][column][0]
        ax.loglog(n, first / n, color="grey", lw=0.5, ls="--", label="1/N")
        ax.set_title(f"{title} integrands")
        ax.set_xlabel("points (prefix size)")
        ax.set_ylabel("mean squared error")
        ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(out / "progressive_error.png", dpi=150)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dirs", nargs="+", help="output folders of fsot analyze")
    parser.add_argument("-o", "--output", help="folder for the plots (default: the first DIR)")
    parser.add_argument("--linear", action="store_true", help="linear power axis (default: log)")
    args = parser.parse_args()
    for d in args.dirs:
        if not radial_files(d):
            parser.error(f"{d}: no *_radial.csv files (is it an fsot analyze output folder?)")
    out = pathlib.Path(args.output or args.dirs[0])
    out.mkdir(parents=True, exist_ok=True)
    plot_radial(args.dirs, out, "power", "radial power P", "radial_average.png", not args.linear)
    plot_radial(args.dirs, out, "anisotropy_db", "anisotropy (dB)", "anisotropy.png", False)
    plot_progressive(args.dirs, out)
    print(f"wrote plots to {out}")


if __name__ == "__main__":
    main()
