#!/usr/bin/env python3
"""Several `rubble convergence` studies side by side (one panel each): every quantity's value
against run time, normalised by the study's reference (1 = the reference), each point labelled by
the knob's value. Unlike plot_convergence.py's log-log error plot it also shows the finest run and
errors of either sign, so a response that wanders instead of converging is seen as such.

usage: plot_studies.py OUT.png STUDY_DIR...   (Debian python3-matplotlib)
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import rubble_files  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("png")
    parser.add_argument("studies", nargs="+")
    a = parser.parse_args()
    fig, axes = plt.subplots(1, len(a.studies), figsize=(4.2 * len(a.studies), 3.8), squeeze=False)
    for ax, study in zip(axes[0], a.studies):
        doc = rubble_files.load_json(pathlib.Path(study) / "convergence.json", rubble_files.CONVERGENCE)
        runs = [r for r in doc["runs"] if r["ok"]]
        for q, quantity in enumerate(doc["quantities"]):
            ref = quantity["reference"]
            if ref == 0:
                continue
            t = [r["wall_seconds"] for r in runs]
            y = [r["quantity"][q] / ref for r in runs]
            ax.plot(t, y, "o-", label=quantity["name"].split(".")[-1])
            for ti, yi, r in zip(t, y, runs):
                ax.annotate(r["value"], (ti, yi), textcoords="offset points", xytext=(3, 3), fontsize=7)
        ax.axhline(1.0, color="grey", lw=0.8, ls=":")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("run time (s)")
        ax.set_title(f"{pathlib.Path(study).name}\n({doc['param']})", fontsize=9)
        ax.grid(True, which="both", alpha=0.2)
    axes[0][0].set_ylabel("value / reference")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(a.png, dpi=90)


if __name__ == "__main__":
    main()
