#!/usr/bin/env python3
"""Plots a `rubble sample --compare` folder: D_GF against n per method, and the study's Fig. 9
(PDF and CDF of the selected points against the true marginals).

usage: plot_sampling.py DIR    (reads DIR/compare.csv, DIR/variables.json, DIR/points_*.csv;
writes DIR/d_gf_vs_n.png and DIR/marginals.png; Debian python3-matplotlib, python3-numpy)
"""
import argparse
import csv
import json
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COLOURS = {"gf": "tab:red", "sobol": "tab:green", "lhs": "tab:blue", "mcs": "tab:gray"}
LABELS = {"gf": "GF-discrepancy", "sobol": "Sobol", "lhs": "Latin hypercube", "mcs": "Monte Carlo"}
NATURAL = {"gf": "assigned", "sobol": "equal", "lhs": "equal", "mcs": "equal"}
VORONOI = {"gf": "recomputed", "sobol": "voronoi", "lhs": "voronoi", "mcs": "voronoi"}


def marginal(v):
    """(pdf, cdf) of one variables.json entry."""
    fam, a, b = v["family"], v["first"], v["second"]
    if fam == "uniform":
        return (lambda x: np.where((x >= a) & (x <= b), 1.0 / (b - a), 0.0),
                lambda x: np.clip((x - a) / (b - a), 0.0, 1.0))
    if fam == "normal":
        erf = np.vectorize(math.erf)
        return (lambda x: np.exp(-0.5 * ((x - a) / b) ** 2) / (b * math.sqrt(2 * math.pi)),
                lambda x: 0.5 * (1 + erf((x - a) / (b * math.sqrt(2)))))
    s = math.sqrt(math.log1p(b * b))
    mu = math.log(a) - 0.5 * s * s
    erf = np.vectorize(math.erf)
    return (lambda x: np.exp(-0.5 * ((np.log(x) - mu) / s) ** 2) / (x * s * math.sqrt(2 * math.pi)),
            lambda x: 0.5 * (1 + erf((np.log(x) - mu) / (s * math.sqrt(2)))))


def read_points(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array([[float(c) for c in r] for r in rows[1:]])
    return header, data


def plot_discrepancy(rows, out):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    for ax, weights, title in ((axes[0], NATURAL, "natural weights (GF: step-3 P; others 1/n)"),
                               (axes[1], VORONOI, "Voronoi probabilities (GF: recomputed on final points)")):
        for method, w in weights.items():
            sel = sorted((r for r in rows if r["method"] == method and r["weights"] == w), key=lambda r: int(r["n"]))
            if not sel:
                continue
            n = np.array([int(r["n"]) for r in sel])
            med = np.array([float(r["d_gf_median"]) for r in sel])
            ax.loglog(n, med, "o-", color=COLOURS[method], label=LABELS[method], ms=4)
            if int(sel[0]["draws"]) > 1:
                ax.fill_between(n, [float(r["d_gf_p10"]) for r in sel], [float(r["d_gf_p90"]) for r in sel],
                                color=COLOURS[method], alpha=0.2, lw=0)
        n_all = np.array(sorted({int(r["n"]) for r in rows}))
        ax.loglog(n_all, 0.5 / n_all, "k:", lw=1, label="1/(2n)")
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("number of points n")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("D_GF (median; band: 10th-90th percentile)")
    axes[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)


def plot_marginals(folder, variables, out):
    """Fig. 9: top, the GF points' probability per bin over the bin width against the true PDF;
    bottom, the weighted empirical CDFs of GF, LHS and MCS against the true CDF."""
    sets = {m: read_points(folder / f"points_{m}.csv")[1] for m in ("gf", "lhs", "mcs")
            if (folder / f"points_{m}.csv").exists()}
    d = len(variables)
    fig, axes = plt.subplots(2, d, figsize=(4 * d, 6.5), squeeze=False)
    for j, v in enumerate(variables):
        pdf, cdf = marginal(v)
        lo = v["first"] if v["family"] == "uniform" else v["mean"] - 4 * v["sd"]
        hi = v["second"] if v["family"] == "uniform" else v["mean"] + 4 * v["sd"]
        x = np.linspace(lo, hi, 400)
        ax_pdf, ax_cdf = axes[0][j], axes[1][j]
        gf = sets["gf"]
        mass, edges = np.histogram(gf[:, j], bins=12, range=(lo, hi), weights=gf[:, -1])
        ax_pdf.bar(edges[:-1], mass / np.diff(edges), width=np.diff(edges), align="edge", color=COLOURS["gf"],
                   alpha=0.4, label=f"GF, {len(gf)} points (P per bin / width)")
        ax_pdf.plot(x, pdf(x), "k-", lw=1.5, label="true PDF")
        ax_cdf.plot(x, cdf(x), "k-", lw=1.5, label="true CDF")
        for method, data in sets.items():
            order = np.argsort(data[:, j])
            ax_cdf.step(data[order, j], np.cumsum(data[order, -1]), where="post", color=COLOURS[method],
                        label=f"{LABELS[method]} (Voronoi P)", lw=1)
        ax_pdf.set_title(f"{v['name']}: {v['describe']}", fontsize=9)
        ax_cdf.set_xlabel(v["name"])
        ax_pdf.legend(fontsize=7)
        ax_cdf.legend(fontsize=7)
        ax_cdf.grid(True, alpha=0.3)
    axes[0][0].set_ylabel("probability density")
    axes[1][0].set_ylabel("cumulative probability")
    fig.tight_layout()
    fig.savefig(out, dpi=120)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", type=pathlib.Path)
    args = parser.parse_args()
    with open(args.folder / "compare.csv") as f:
        rows = list(csv.DictReader(f))
    variables = json.loads((args.folder / "variables.json").read_text())
    plot_discrepancy(rows, args.folder / "d_gf_vs_n.png")
    plot_marginals(args.folder, variables, args.folder / "marginals.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
