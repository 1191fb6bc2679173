#!/usr/bin/env python3
"""Plots a rubble run directory: the energy ledger over time, the force on each wall, the force of the
particles on the mesh (DEM-FEM coupling) and the FE monitors.

usage: plot_run.py RUN_DIR [--out FILE.png]    (reads RUN_DIR/timeseries.h5; Debian python3-h5py,
python3-matplotlib)
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import rubble_files  # noqa: E402  (the file formats; beside this script)



def attribute(dataset, key, default=""):
    """A string attribute of a series (the engine writes each ledger term's meaning and role)."""
    value = dataset.attrs.get(key, default)
    return value.decode() if isinstance(value, bytes) else str(value)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", type=pathlib.Path)
    parser.add_argument("--out", type=pathlib.Path, help="PNG (default RUN_DIR/run.png)")
    args = parser.parse_args()
    path = args.run_dir / "timeseries.h5"
    if not path.exists():
        print(f"plot_run: {path}: no such file", file=sys.stderr)
        return 2
    with rubble_files.open_h5(path, rubble_files.TIMESERIES) as ts:
        t = ts["time"][:]
        energy = {k: ts["energy"][k][:] for k in ts["energy"]}
        # The ledger as the engine declares it (kEnergyTerms): label and role of every term.
        ledger = [(k, attribute(ts["energy"][k], "meaning", k), attribute(ts["energy"][k], "role"))
                  for k in ts["energy"] if k != "balance_error"]
        walls = {name: {k: ts["walls"][name][k][:] for k in ts["walls"][name]} for name in ts.get("walls", {})}
        monitors = {name: {k: ts["monitors"][name][k][:] for k in ts["monitors"][name]} for name in ts.get("monitors", {})}
        mesh = {name: {k: ts["coupling"][name][k][:] for k in ts["coupling"][name]} for name in ts.get("coupling", {})}
    potential = energy["potential_gravity"] - energy["potential_gravity"][0]
    rows = 2 + bool(walls) + bool(mesh) + bool(monitors)
    fig, axes = plt.subplots(rows, 1, figsize=(8, 3.2 * rows), sharex=True)
    ax = axes[0]
    ax.plot(t, -potential, label="gravity potential released", color="k", lw=1.5)
    colours = plt.get_cmap("tab20").colors
    shown = [(k, lab, role) for k, lab, role in ledger if role != "potential" and abs(energy[k]).max() > 0]
    for n, (key, label, role) in enumerate(shown):
        ax.plot(t, energy[key], "--" if role == "diagnostic" else "-", label=label, color=colours[n % len(colours)])
    ax.set_ylabel("energy, J")
    ax.legend(fontsize=7, ncol=2)
    ax.set_title(f"{args.run_dir.name}: energy ledger")
    axes[1].semilogy(t, energy["balance_error"] + 1e-16)
    axes[1].set_ylabel("balance error (relative)")
    row = 2
    if walls:
        for name, f in walls.items():
            axes[row].plot(t, f["force_normal"], label=f"{name}: normal")
            axes[row].plot(t, f["force_tangential"], "--", label=f"{name}: tangential")
        axes[row].set_ylabel("force on wall, N")
        axes[row].legend(fontsize=7)
        row += 1
    if mesh:
        for name, f in mesh.items():
            axes[row].plot(t, f["force_normal"], label=f"{name}: normal")
            axes[row].plot(t, f["force_tangential"], "--", label=f"{name}: tangential")
        axes[row].set_ylabel("particles on the mesh, N")
        axes[row].legend(fontsize=7)
    if monitors:
        ax = axes[-1]
        for name, m in monitors.items():
            for c in "xyz":
                u = m[f"displacement_{c}"]
                if abs(u).max() > 0:
                    ax.plot(t, u, label=f"{name}: u_{c}")
        ax.set_ylabel("monitor displacement, m")
        ax.legend(fontsize=7)
    axes[-1].set_xlabel("time, s")
    fig.tight_layout()
    out = args.out or args.run_dir / "run.png"
    fig.savefig(out, dpi=110)
    print(f"plot_run: wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(rubble_files.run(main))
