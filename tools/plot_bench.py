#!/usr/bin/env python3
"""Plots the CSV files of `fsot bench` (docs/bench.md).

    tools/plot_bench.py DIR

Writes into DIR:
  case_NAME.png   left: the case's headline (worst subset) against optimizer time, one curve
                  per backend, the goal dotted, quoted figures of other programs as marked points
                  (or lines where the source gives only a time or only a quality); right: every
                  subset's headline measure against iterations
  sweep_n.png, sweep_classes.png, sweep_dim.png
                  time per iteration and working memory of the scaling sweeps

Needs python3-matplotlib (tools/install-deps installs it); run it with the system Python
(/usr/bin/python3). `fsot bench` runs it by itself where it can.
"""
import argparse
import csv
import math
import pathlib
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt

BACKEND_COLOURS = {"cpu": "tab:blue", "cuda": "tab:green"}
TARGET_STYLES = {"exact": "-", "sampled": "--", "auto": ":"}


def rows(path):
    if not path.exists():
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    try:
        v = float(text)
    except (TypeError, ValueError):
        return math.nan
    return v


def finite(v):
    return not math.isnan(v) and not math.isinf(v)


def headline_curves(curves, runs):
    """{(case, backend): [(iteration, seconds, worst headline)]} and per-subset series."""
    headline = {(r["case"], r["backend"]): r["headline"] for r in runs if r["status"] == "ok"}
    worst = defaultdict(dict)
    subsets = defaultdict(lambda: defaultdict(list))
    for r in curves:
        key = (r["case"], r["backend"])
        if headline.get(key) != r["measure"]:
            continue
        it, s, v = int(r["iteration"]), number(r["seconds"]), number(r["value"])
        if not finite(v):
            continue
        prev = worst[key].get(it)
        worst[key][it] = (s, v if prev is None else max(prev[1], v))
        subsets[key][r["subset"]].append((it, v))
    out = {k: sorted((it, s, v) for it, (s, v) in d.items()) for k, d in worst.items()}
    return out, subsets, headline


def plot_case(case, runs, curves, subsets, headline, quoted, out):
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.5))
    measure = None
    goal = math.nan
    for r in runs:
        key = (r["case"], r["backend"])
        if r["case"] != case or key not in curves:
            continue
        measure = headline[key]
        goal = number(r["goal"])
        pts = [(s, v) for it, s, v in curves[key] if it > 0 and s > 0]
        colour = BACKEND_COLOURS.get(r["backend"])
        if pts:
            left.plot([p[0] for p in pts], [p[1] for p in pts], marker=".", color=colour,
                      label=r["description"] or r["backend"])
        styles = ["-", "--", ":", "-."]
        for i, (name, series) in enumerate(sorted(subsets[key].items())):
            series = sorted(p for p in series if p[0] > 0)
            right.plot([p[0] for p in series], [p[1] for p in series], ls=styles[i % 4],
                       color=colour, lw=1, label=f"{r['backend']}: {name}")
    if measure is None:
        plt.close(fig)
        return None
    if finite(goal):
        left.axhline(goal, color="grey", ls=":", lw=1, label=f"goal {goal:g}")
    for q in quoted:
        if q["case"] != case or q["measure"] != measure:
            continue
        s, v = number(q["seconds"]), number(q["quality"])
        label = f"quoted: {q['label']}"
        if finite(s) and finite(v):
            left.plot([s], [v], marker="*", ms=12, ls="none", color="tab:red", label=label)
        elif finite(s):
            left.axvline(s, color="tab:red", ls="--", lw=0.8, label=label + " (time only)")
        elif finite(v):
            left.axhline(v, color="tab:orange", ls="-.", lw=0.8, label=label + " (quality only)")
    left.set_xscale("log")
    left.set_yscale("log")
    left.set_xlabel("optimizer seconds (finished work)")
    left.set_ylabel(f"{measure}, worst subset")
    left.set_title(f"{case}: error against time")
    left.legend(fontsize="x-small")
    right.set_xscale("log")
    right.set_yscale("log")
    right.set_xlabel("iteration")
    right.set_ylabel(f"{measure} per subset")
    right.set_title("every subset")
    right.legend(fontsize="xx-small", ncol=2)
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.12, top=0.9, wspace=0.25)
    name = f"case_{case}.png"
    fig.savefig(out / name, dpi=120)
    plt.close(fig)
    return name


SWEEP_AXES = {"n": ("n", "points n"), "classes": ("classes", "classes (union + slices)"),
              "dim": ("dim", "dimension")}


def plot_sweep(sweep, data, out):
    key, xlabel = SWEEP_AXES[sweep]
    pts = [r for r in data if r["sweep"] == sweep and r["status"] == "ok"]
    if not pts:
        return None
    fig, (a, c, b) = plt.subplots(1, 3, figsize=(15, 4.5))
    series = defaultdict(list)
    for r in pts:
        series[(r["backend"], r["target"])].append(r)
    for (backend, target), rs in sorted(series.items()):
        rs.sort(key=lambda r: number(r[key]))
        x = [number(r[key]) for r in rs]
        style = dict(color=BACKEND_COLOURS.get(backend), ls=TARGET_STYLES.get(target, "-"), marker="o")
        label = f"{backend}, {target}"
        spi = [number(r["seconds_per_iteration"]) for r in rs]
        a.plot(x, spi, label=label, **style)
        kept = [number(r["mean_kept"]) * number(r["projections"]) for r in rs]
        c.plot(x, [t * 1e9 / k for t, k in zip(spi, kept)], label=label, **style)
        b.plot(x, [number(r["bytes_per_point_per_dim"]) for r in rs], label=label, **style)
    scale = "log" if sweep != "dim" else "linear"
    for ax, ylabel in ((a, "seconds per iteration (K = 64)"),
                       (c, "ns per kept point and projection"),
                       (b, "working memory, bytes per point per dimension")):
        ax.set_xscale(scale)
        ax.set_yscale("log")
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
    b.axhline(64, color="grey", ls=":", lw=1, label="goal: 64 B per point per dim")
    for ax in (a, c, b):
        ax.legend(fontsize="x-small")
    fig.suptitle(f"scaling with {xlabel}")
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.12, top=0.9, wspace=0.25)
    name = f"sweep_{sweep}.png"
    fig.savefig(out / name, dpi=120)
    plt.close(fig)
    return name


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", type=pathlib.Path)
    args = parser.parse_args()
    d = args.dir
    runs, curves_rows = rows(d / "runs.csv"), rows(d / "curves.csv")
    quoted, sweeps = rows(d / "quoted.csv"), rows(d / "sweeps.csv")
    curves, subsets, headline = headline_curves(curves_rows, runs)
    written = []
    for case in dict.fromkeys(r["case"] for r in runs):
        name = plot_case(case, runs, curves, subsets, headline, quoted, d)
        if name:
            written.append(name)
    for sweep in SWEEP_AXES:
        name = plot_sweep(sweep, sweeps, d)
        if name:
            written.append(name)
    for name in written:
        print(name)


if __name__ == "__main__":
    main()
