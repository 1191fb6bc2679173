#!/usr/bin/env python3
"""Peak memory per particle of a DEM-only scene with and without the FE code linked in: the same
frictional gas of N spheres stepped by bench_dem_memory (Simulation::run, the whole pipeline) and by
bench_dem_memory_kernels (the broad phase and the two DEM kernels, an executable without FE code).
The bytes per particle are the slope of peak RSS between two sizes (each the median of --reps
runs), so each program's start-up footprint drops out. Also counts the rubble::fem symbols in
each executable.

usage: study_dem_memory.py [--bin build/bin] [--n 50000,200000] [--steps 200] [--reps 3] [--out FILE.md]
"""
import argparse
import json
import pathlib
import subprocess


def fem_symbols(exe):
    out = subprocess.run(["nm", "-C", str(exe)], capture_output=True, text=True, check=True).stdout
    return sum(1 for line in out.splitlines() if "rubble::fem::" in line)


def peak(exe, n, steps, reps):
    runs = [json.loads(subprocess.run([str(exe), str(n), str(steps)], capture_output=True, text=True, check=True).stdout)
            for _ in range(reps)]
    runs.sort(key=lambda r: r["peak_rss_bytes"])
    return runs[len(runs) // 2]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default="build/bin")
    ap.add_argument("--n", default="50000,200000")
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--out")
    args = ap.parse_args()
    sizes = [int(v) for v in args.n.split(",")]
    if len(sizes) != 2 or sizes[0] >= sizes[1]:
        raise SystemExit("--n takes two sizes, smaller first")
    rows, slope = [], {}
    for name in ("bench_dem_memory", "bench_dem_memory_kernels"):
        exe = pathlib.Path(args.bin) / name
        runs = [peak(exe, n, args.steps, args.reps) for n in sizes]
        per = (runs[1]["peak_rss_bytes"] - runs[0]["peak_rss_bytes"]) / (runs[1]["particles"] - runs[0]["particles"])
        slope[runs[0]["mode"]] = per
        rows.append((runs[0]["mode"], fem_symbols(exe), runs, per))
    lines = [f"| program | rubble::fem symbols | peak RSS at N = {sizes[0]} / {sizes[1]} (MB) | contacts at N = {sizes[1]} | bytes per particle |",
             "|---|---:|---:|---:|---:|"]
    for mode, symbols, runs, per in rows:
        rss = " / ".join(f"{r['peak_rss_bytes'] / 1e6:.1f}" for r in runs)
        lines.append(f"| {mode} | {symbols} | {rss} | {runs[1]['contacts']} | {per:.0f} |")
    lines.append("")
    lines.append(f"pipeline / kernels bytes per particle: {slope['pipeline'] / slope['kernels']:.3f}")
    text = "\n".join(lines) + "\n"
    print(text, end="")
    if args.out:
        pathlib.Path(args.out).write_text(text)


if __name__ == "__main__":
    main()
