#!/usr/bin/env python3
"""Plots a `rubble convergence` study (its convergence.json): each quantity's relative error against
run time (left) and against the knob (right), log-log, each point labelled by the knob's value, the
fitted observed order in the legend.

usage: plot_convergence.py STUDY_DIR [OUT.png]   (Debian python3-matplotlib; default STUDY_DIR/convergence.png)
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
    parser.add_argument("study")
    parser.add_argument("png", nargs="?")
    a = parser.parse_args()
    study = pathlib.Path(a.study)
    doc = rubble_files.load_json(study / "convergence.json", rubble_files.CONVERGENCE)
    runs = [r for r in doc["runs"] if r["ok"]]
    fig, (by_time, by_h) = plt.subplots(1, 2, figsize=(11, 4.4))
    for q, quantity in enumerate(doc["quantities"]):
        pts = [(r["wall_seconds"], r["h"], r["error"][q], r["value"]) for r in runs if r["error"][q] > 0.0]
        if not pts:
            continue
        order = quantity["order"]
        label = quantity["name"] + (f" (p = {order:.2f})" if order is not None else "")
        t, h, e, v = zip(*pts)
        line = by_time.loglog(t, e, "o-", lw=1.2, ms=4, label=quantity["name"])[0]
        by_h.loglog(h, e, "o-", lw=1.2, ms=4, color=line.get_color(), label=label)
        for ti, ei, vi in zip(t, e, v):
            by_time.annotate(vi, (ti, ei), textcoords="offset points", xytext=(4, 4), fontsize=7, color=line.get_color())
    if doc.get("budget"):
        for ax in (by_time, by_h):
            ax.axhline(doc["budget"], color="0.4", lw=0.8, ls="--", label="budget")
    by_time.set_xlabel("run time (s)")
    by_time.set_ylabel("error (relative; absolute against a reference of 0)")
    by_time.set_title("error against run time")
    by_h.set_xlabel(doc["param"] + (" (1 / value: larger is finer)" if doc["finer"] == "larger" else ""))
    by_h.set_title("error against the knob")
    for ax in (by_time, by_h):
        ax.grid(True, which="both", lw=0.3, color="0.85")
    by_h.legend(fontsize=7)
    fig.suptitle(f"{pathlib.Path(doc['scene']).name}: {doc['param']}, reference {doc['quantities'][0]['reference_from']}"
                 if doc["quantities"] else doc["param"], fontsize=9)
    fig.tight_layout()
    out = pathlib.Path(a.png) if a.png else study / "convergence.png"
    fig.savefig(out, dpi=110)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(rubble_files.run(main))
