"""Shared helpers of the figure scripts (tools/fig14_integration.py, tools/fig15_progressive.py,
tools/error_tile_check.py): running fsot, reading its files, the test integrands' exact integrals.

Needs python3-numpy (tools/install-deps); run with the system Python (/usr/bin/python3).
"""
import csv
import json
import math
import pathlib
import subprocess

import numpy as np


def run_fsot(fsot, *args):
    """Runs `fsot ARGS...`, raising with fsot's message when it fails."""
    result = subprocess.run([str(fsot), *map(str, args)], capture_output=True, text=True)
    if result.returncode != 0:
        raise SystemExit(f"fsot {' '.join(map(str, args))}: {result.stderr.strip()}")
    return result.stderr


def preset_scene(fsot, name, points=None, seed=None, **optimizer):
    """The built-in preset NAME as a scene (`fsot presets --show NAME`), with the point count,
    the seed and optimizer settings replaced where given: figures use the presets as shipped."""
    result = subprocess.run([str(fsot), "presets", "--show", name], capture_output=True, text=True)
    if result.returncode != 0:
        raise SystemExit(f"fsot presets --show {name}: {result.stderr.strip()}")
    scene = json.loads(result.stdout)
    if points is not None:
        scene["points"]["count"] = points
    if seed is not None:
        optimizer["seed"] = seed
    scene["optimizer"].update(optimizer)
    return scene


def write_scene(path, scene):
    pathlib.Path(path).write_text(json.dumps(scene, indent=1))
    return path


def read_points(path):
    return np.atleast_2d(np.loadtxt(path))


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: np.array([float(r[key]) for r in rows]) for key in rows[0]}


def halfplane_fraction(normal, offset):
    """Exact measure of {u in [0,1]^2 : u . normal > offset} (the trapezoid CDF of a . U1 + b . U2)."""
    a, b = abs(normal[0]), abs(normal[1])
    # reflect so that both components are non-negative: u -> 1 - u along negative components
    shift = (normal[0] if normal[0] < 0 else 0) + (normal[1] if normal[1] < 0 else 0)
    s = offset - shift
    a, b = max(a, b), min(a, b)
    if s <= 0:
        return 1.0
    if s >= a + b:
        return 0.0
    if b < 1e-12:
        return 1.0 - s / a
    if s < b:
        cdf = s * s / (2 * a * b)
    elif s < a:
        cdf = (2 * s - b) / (2 * a)
    else:
        cdf = 1 - (a + b - s) ** 2 / (2 * a * b)
    return 1.0 - cdf


def gaussian_integral(centre, sigma):
    q = sigma * math.sqrt(2)
    return float(np.prod([sigma * math.sqrt(math.pi / 2) * (math.erf((1 - c) / q) + math.erf(c / q)) for c in centre]))
