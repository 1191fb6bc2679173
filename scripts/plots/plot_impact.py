#!/usr/bin/env python3
"""Plots a building-impact run directory: the debris force on the building, the rear column's
inter-storey drift ratios, D_wall and D_column, the eroded elements (PAPER Table 7 thresholds drawn),
and the x-displacement along the monitoring lines A, B and C at five times.

usage: plot_impact.py RUN_DIR [--out FILE.png]   (reads RUN_DIR/timeseries.h5 and summary.json;
Debian python3-h5py, python3-matplotlib)
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import rubble_files  # noqa: E402  (the file formats; beside this script)

# PAPER Table 7: drift ratio bounds of the damage states, D_wall and D_column limits (m).
DRIFTS = [(1 / 550, "1/550"), (1 / 100, "1/100"), (1 / 50, "1/50"), (1 / 30, "1/30")]
D_WALL, D_COLUMN_LOW, D_COLUMN_HIGH = 0.001, 0.01, 0.40


def line_profiles(ts, name):
    """Heights (reference z, m) and x-displacements (frames x nodes) of a monitoring line."""
    group = ts["lines"][name]
    nodes = sorted(group, key=lambda k: int(k.split("_")[1]))
    ux = np.stack([group[n]["u_x"][:] for n in nodes], axis=1)
    z = np.array([float(np.asarray(group[n]["u_x"].attrs.get("z", i)).astype(str)) for i, n in enumerate(nodes)])
    return z, ux


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", type=pathlib.Path)
    parser.add_argument("--out", type=pathlib.Path, help="PNG (default RUN_DIR/impact.png)")
    args = parser.parse_args()
    path = args.run_dir / "timeseries.h5"
    if not path.exists():
        print(f"plot_impact: {path}: no such file", file=sys.stderr)
        return 2
    summary = rubble_files.load_json(args.run_dir / "summary.json", rubble_files.SUMMARY)
    with rubble_files.open_h5(path, rubble_files.TIMESERIES) as ts:
        if "response" not in ts:
            print(f"plot_impact: {path}: not a building run (no response/ series)", file=sys.stderr)
            return 2
        t = ts["time"][:]
        r = {k: ts["response"][k][:] for k in ts["response"]}
        lines = {name: line_profiles(ts, name) for name in ts.get("lines", {})}
    sample = summary.get("sample", {})
    title = f"{args.run_dir.name}: v {sample.get('v', '?')} m/s, h {sample.get('h', '?')} m, rho {sample.get('rho', '?')} kg/m3"

    fig = plt.figure(figsize=(12, 9))
    grid = fig.add_gridspec(3, 3)
    ax = fig.add_subplot(grid[0, :2])
    ax.plot(t, r["impact_force"] / 1e3, color="C3")
    ax.set_ylabel("debris force on the building (x), kN")
    ax.set_title(title)
    ax = fig.add_subplot(grid[1, :2], sharex=fig.axes[0])
    for key in sorted(k for k in r if k.startswith("drift_ratio_storey_")):
        ax.plot(t, np.abs(r[key]), label=f"storey {key.rsplit('_', 1)[1]}")
    for value, label in DRIFTS:
        ax.axhline(value, color="0.6", lw=0.8, ls=":")
        ax.text(t[-1], value, label, fontsize=7, va="bottom", ha="right", color="0.4")
    ax.set_yscale("log")
    ax.set_ylabel("|drift ratio|, rear column")
    ax.legend(fontsize=7)
    ax = fig.add_subplot(grid[2, :2], sharex=fig.axes[0])
    ax.plot(t, r["d_wall"] * 1e3, label="D_wall")
    ax.plot(t, r["d_column"] * 1e3, label="D_column")
    for value in (D_WALL, D_COLUMN_LOW):
        ax.axhline(value * 1e3, color="0.6", lw=0.8, ls=":")
    ax.set_ylabel("displacement, mm")
    ax.set_xlabel("time, s")
    ax2 = ax.twinx()
    ax2.plot(t, r["eroded_elements"], color="k", lw=1, ls="--", label="eroded elements")
    ax2.set_ylabel("eroded elements")
    ax.legend(fontsize=7, loc="upper left")
    ax2.legend(fontsize=7, loc="lower right")
    for k, (name, (z, ux)) in enumerate(sorted(lines.items())):
        ax = fig.add_subplot(grid[k, 2])
        for frame in np.linspace(0, len(t) - 1, 5).astype(int):
            ax.plot(ux[frame] * 1e3, z, label=f"t = {t[frame]:.3f} s")
        ax.set_title(name.replace("_", " "), fontsize=9)
        ax.set_xlabel("u_x, mm")
        ax.set_ylabel("z, m")
        if k == 0:
            ax.legend(fontsize=6)
    fig.tight_layout()
    out = args.out or args.run_dir / "impact.png"
    fig.savefig(out, dpi=100)
    print(f"plot_impact: wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(rubble_files.run(main))
