#!/usr/bin/env python3
"""Error-tile check (paper Fig. 16/17's question on one picture): a test integrand rendered at
1 sample per pixel with a blue-noise error tile and with white noise, their error images, the
perceived error (the error filtered by the tile's Gaussian perceptual kernel, sigma 1.5 pixels),
its RMS, and the mean error spectra of `fsot analyze` over its random integrands.

    tools/error_tile_check.py [--fsot build/app/fsot] [--preset error-tile-64] [--tile FILE.txt]
                              [--size 256] [--work DIR] [-o docs/images/error-tile-check.png]

The test image is a soft shadow: pixel (x, y) integrates 1[u . n > s] over the tile's two sample
dimensions u, with the edge direction n turning along y and the offset s sweeping along x, so
the exact value runs smoothly from 1 to 0 and every pixel has a different integrand. The tile
repeats over the image (--size pixels a side). Without --tile the preset is run first.
"""
import argparse
import pathlib
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from figure_common import halfplane_fraction, read_csv, read_points, run_fsot

PERCEPTUAL_SIGMA = 1.5  # pixels: the presets' perceptual filter (core/error_tile_presets.cpp)


def render(points, tile, size):
    """Estimate and exact value of the soft-shadow image with one sample per pixel."""
    y, x = np.mgrid[0:size, 0:size]
    angle = 0.15 + 1.2 * y / size
    normal = np.stack([np.cos(angle), np.sin(angle)], -1)
    offset = (x + 0.5) / size * (np.cos(angle) + np.sin(angle))
    samples = points.reshape(tile, tile, 2)[y % tile, x % tile]  # point (j * T + i): row j, column i
    estimate = ((samples * normal).sum(-1) > offset).astype(float)
    exact = np.vectorize(lambda a, s: halfplane_fraction((np.cos(a), np.sin(a)), s))(angle, offset)
    return estimate, exact


def perceived(error):
    """Toroidal convolution with a Gaussian of PERCEPTUAL_SIGMA pixels, normalised to sum 1."""
    n = error.shape[0]
    k = np.fft.fftfreq(n)
    response = np.exp(-2 * np.pi ** 2 * PERCEPTUAL_SIGMA ** 2 * (k[:, None] ** 2 + k[None, :] ** 2))
    return np.real(np.fft.ifft2(np.fft.fft2(error) * response))


def spectrum(path):
    data = np.fromfile(path, dtype="<f4")
    w = int(round(np.sqrt(data.size)))
    return data.reshape(w, w)[::-1]  # stored from ky = -R: flip so that ky grows upwards


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fsot", default="build/app/fsot")
    ap.add_argument("--preset", default="error-tile-64")
    ap.add_argument("--tile", help="an optimised tile of the preset, as .txt")
    ap.add_argument("--size", type=int, default=256)
    ap.add_argument("--work", help="folder for the intermediate files (default: a temporary one)")
    ap.add_argument("-o", "--output", default="docs/images/error-tile-check.png")
    args = ap.parse_args()
    work = pathlib.Path(args.work or tempfile.mkdtemp(prefix="fsot_tile_check_"))
    work.mkdir(parents=True, exist_ok=True)
    tile_file = pathlib.Path(args.tile) if args.tile else work / "tile.txt"
    if not args.tile:
        run_fsot(args.fsot, "run", "--preset", args.preset, "-q", "-o", tile_file)
    T = int(args.preset.split("-")[2])
    white_file = work / "white.txt"
    run_fsot(args.fsot, "sample", "white", "--points", T * T, "--seed", 5, "-o", white_file)
    sets = {"white noise": white_file, f"{args.preset} (FSOT)": tile_file}
    rows = []
    for name, path in sets.items():
        out = work / ("analysis_" + ("white" if name == "white noise" else "tile"))
        run_fsot(args.fsot, "analyze", path, "--preset", args.preset, "--image", "none", "--no-progressive",
                 "-q", "-o", out)
        points = read_points(path)
        estimate, exact = render(points, T, args.size)
        error = estimate - exact
        rows.append((name, error, perceived(error), spectrum(out / "error_spectrum.f32"),
                     read_csv(out / "error_tile.csv")))
    fig, axes = plt.subplots(2, 4, figsize=(15, 7.6))
    limit = max(np.abs(r[2]).max() for r in rows)
    for row, (name, error, blurred, spec, measures) in zip(axes, rows):
        rms = np.sqrt((blurred ** 2).mean())
        row[0].imshow(error, cmap="coolwarm", vmin=-1, vmax=1)
        row[0].set_title(f"{name}: error (1 spp)", fontsize="small")
        row[1].imshow(blurred, cmap="coolwarm", vmin=-limit, vmax=limit)
        row[1].set_title(f"perceived error, RMS {rms:.4f}", fontsize="small")
        e = np.fft.fftshift(np.abs(np.fft.fft2(error - error.mean())) ** 2 / error.size)
        row[2].imshow(np.log10(np.maximum(e, 1e-3)), cmap="gray", vmin=-2, vmax=1)
        row[2].set_title("spectrum of this error image (log)", fontsize="small")
        row[3].imshow(np.log10(np.maximum(spec, 1e-2)), cmap="gray", vmin=-2, vmax=1)
        row[3].set_title("mean error spectrum, random integrands\nlow-freq. power %.3f, perceived RMS %.3f"
                         % (measures["low_frequency_power"][0], measures["perceived_rms"][0]), fontsize="small")
        for ax in row:
            ax.set_xticks([])
            ax.set_yticks([])
    ratio = np.sqrt((rows[1][2] ** 2).mean()) / np.sqrt((rows[0][2] ** 2).mean())
    fig.suptitle(f"soft-shadow test image, {args.size} x {args.size} pixels, the {T} x {T} tile repeated: "
                 f"perceived RMS of the tile / white noise = {ratio:.3f}", fontsize="medium")
    fig.tight_layout()
    pathlib.Path(args.output).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.output, dpi=72)
    print(f"wrote {args.output} (perceived RMS ratio {ratio:.3f})")


if __name__ == "__main__":
    main()
