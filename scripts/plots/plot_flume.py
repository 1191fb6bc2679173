#!/usr/bin/env python3
"""Plots a flume run directory (PAPER.md §7): the barrier's normal force (raw interval means and the
FFT low-pass), the flow front's position and speed, and a side view of the final deposit against
the barrier with the two deposit lengths.

usage: plot_flume.py RUN_DIR [--out FILE.png]   (reads RUN_DIR/flume.h5, fields.h5 and summary.json;
Debian python3-h5py, python3-matplotlib)
"""
import argparse
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import rubble_files  # noqa: E402  (the file formats; beside this script)


def final_particles(fields):
    """Positions and radii of the last particle snapshot in fields.h5."""
    with rubble_files.open_h5(fields, rubble_files.FIELDS) as f:
        last = sorted(k for k in f if k.startswith("snapshot_") and "position" in f[k])[-1]
        return f[last]["position"][:], f[last]["radius"][:]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", type=pathlib.Path)
    parser.add_argument("--out", type=pathlib.Path, help="PNG (default RUN_DIR/flume.png)")
    args = parser.parse_args()
    path = args.run_dir / "flume.h5"
    if not path.exists():
        print(f"plot_flume: {path}: no such file (not a flume run, or it did not finish)", file=sys.stderr)
        return 2
    summary = rubble_files.load_json(args.run_dir / "summary.json", rubble_files.SUMMARY)
    flume = summary["flume"]
    with rubble_files.open_h5(path, rubble_files.FLUME) as f:
        t = f["time"][:]
        raw, smooth = f["barrier_force"][:], f["barrier_force_smoothed"][:]
        front, speed = f["front_position"][:], f["front_velocity"][:]

    fig = plt.figure(figsize=(12, 8))
    grid = fig.add_gridspec(2, 2)
    ax = fig.add_subplot(grid[0, :])
    ax.plot(t, raw, color="0.7", lw=0.7, label="raw (mean over each output interval)")
    ax.plot(t, smooth, color="C3", lw=1.6, label=f"FFT low-pass {flume['low_pass_cutoff']:g} Hz")
    ax.set_xlabel("time, s")
    ax.set_ylabel("barrier normal force, N")
    ax.set_title(f"{args.run_dir.name}: {flume['barrier']} barrier, peak {flume['peak_force_smoothed']:.1f} N smoothed")
    ax.legend(fontsize=8)

    ax = fig.add_subplot(grid[1, 0])
    ax.plot(t, front, color="C0", label="front position")
    ax.axhline(flume["barrier_position"], color="k", lw=0.8, ls=":", label="barrier")
    ax.set_xlabel("time, s")
    ax.set_ylabel("front, m down the channel")
    ax2 = ax.twinx()
    ax2.plot(t, speed, color="C1", lw=1, label="front speed")
    ax2.set_ylabel("front speed, m/s")
    ax.legend(fontsize=8, loc="upper left")
    ax2.legend(fontsize=8, loc="lower right")

    ax = fig.add_subplot(grid[1, 1])
    fields = args.run_dir / "fields.h5"
    if fields.exists():
        x, r = final_particles(fields)
        a = math.radians(flume["angle_deg"])
        down, up = np.array([math.cos(a), 0.0, -math.sin(a)]), np.array([math.sin(a), 0.0, math.cos(a)])
        s, n = x @ down, x @ up
        barrier = flume["barrier_position"]
        held = s <= barrier
        ax.scatter(s[held], n[held], s=(r[held] / r.max()) * 4, color="C2")
        ax.axvline(barrier, color="k", lw=1.5)
        tail = barrier - flume["deposit_length_perpendicular"]
        ax.annotate("", xy=(tail, -0.01), xytext=(barrier, -0.01), arrowprops={"arrowstyle": "<->"})
        ax.text(0.5 * (tail + barrier), -0.02, f"{flume['deposit_length_perpendicular']:.3f} m", ha="center", va="top", fontsize=8)
        height = flume["deposit_length_parallel"]
        ax.annotate("", xy=(barrier + 0.01, 0.0), xytext=(barrier + 0.01, height), arrowprops={"arrowstyle": "<->"})
        ax.text(barrier + 0.015, 0.5 * height, f"{height:.3f} m", va="center", fontsize=8)
        ax.set_xlim(tail - 0.1, barrier + 0.1)
        ax.set_ylim(-0.05, max(0.5, height + 0.1))
        ax.set_aspect("equal")
    ax.set_xlabel("down the channel, m")
    ax.set_ylabel("above the floor, m")
    ax.set_title("final deposit (side view)", fontsize=9)
    fig.tight_layout()
    out = args.out or args.run_dir / "flume.png"
    fig.savefig(out, dpi=100)
    print(f"plot_flume: wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(rubble_files.run(main))
