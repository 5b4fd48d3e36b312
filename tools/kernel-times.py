#!/usr/bin/env python3
"""Per-kernel GPU time from an Nsight Compute CSV log (ncu --csv --print-units base --metrics
gpu__time_duration.sum --log-file LOG): one markdown table per log, kernels by total time.
   tools/kernel-times.py LOG ITERATIONS [TITLE]
ncu serialises and replays each kernel, so the times are those of the kernels alone (no overlap,
no launch gaps): their sum is a floor for the iteration, the difference to a timed run is the
launch and synchronisation overhead."""
import csv
import re
import sys


def short(name):
    # template arguments and parameter lists make CUB's names unreadable in a table
    name = re.sub(r"\(.*\)$", "", name)
    depth, out = 0, []
    for ch in name:
        if ch == "<":
            depth += 1
            if depth == 1:
                out.append("<...>")
        elif ch == ">":
            depth -= 1
        elif depth == 0:
            out.append(ch)
    return "".join(out).replace("void ", "").strip()


def main():
    log, iterations = sys.argv[1], int(sys.argv[2])
    title = sys.argv[3] if len(sys.argv) > 3 else log
    lines = [l for l in open(log, errors="replace") if l.startswith('"')]
    totals, counts = {}, {}
    for row in csv.DictReader(lines):
        if row.get("Metric Name") != "gpu__time_duration.sum":
            continue
        k = short(row["Kernel Name"])
        totals[k] = totals.get(k, 0.0) + float(row["Metric Value"].replace(",", ""))
        counts[k] = counts.get(k, 0) + 1
    whole = sum(totals.values())
    print(f"### {title}\n")
    print(f"{sum(counts.values())} kernels, {whole / 1e6:.3f} ms in all, "
          f"{whole / 1e3 / max(iterations, 1):.1f} us per iteration ({iterations} iterations)\n")
    print("| kernel | launches | us per iteration | share |")
    print("| --- | ---: | ---: | ---: |")
    for k in sorted(totals, key=totals.get, reverse=True):
        print(f"| `{k}` | {counts[k]} | {totals[k] / 1e3 / iterations:.1f} | "
              f"{100 * totals[k] / whole:.1f}% |")
    print()


if __name__ == "__main__":
    main()
