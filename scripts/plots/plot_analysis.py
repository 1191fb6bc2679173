#!/usr/bin/env python3
"""Plots the figures of `rubble analyze` from OUT_DIR/analysis.json, like the study's Figs. 11-13.

usage: plot_analysis.py OUT_DIR
writes OUT_DIR/fig11_vulnerability_curves.png (six measures: cases, limit and suggested points and
Weibull fits, the published curves dashed), fig12_vulnerability_surface.png (LOESS surface over h, v
with the cases) and fig13_exceedance.png (P(DS >= state) per interval and the lognormal fits).
Each PNG is written to NAME.tmp and renamed; Debian python3-matplotlib, Agg backend.
"""
import math
import os
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import rubble_files  # noqa: E402  (the file formats; beside this script)

CURVE_MEASURES = ["h", "v", "hv", "hv2", "rhov2", "h_h0"]
EXCEEDANCE_MEASURES = ["hv", "hv2", "fr_h_h0", "fr_hv_h0v0"]
LABELS = {
    "h": "h (m)",
    "v": "v (m/s)",
    "hv": "h v (m$^2$/s)",
    "hv2": "h v$^2$ (m$^3$/s$^2$)",
    "rhov2": r"$\rho$ v$^2$ (kPa)",
    "h_h0": "h / h$_0$",
    "fr_h_h0": "Fr h / h$_0$",
    "fr_hv_h0v0": "Fr h v / (h$_0$ v$_0$)",
}
STATES = {"L2": "slight", "L3": "moderate", "L4": "heavy", "L5": "complete"}
STATE_COLOURS = {"L1": "#4daf4a", "L2": "#377eb8", "L3": "#ff7f00", "L4": "#e41a1c", "L5": "#984ea3"}
# No version or date in the files, so that equal analyses give byte-identical PNGs.
PNG_METADATA = {"Software": None}


def save(fig, path):
    tmp = path.with_name(path.name + ".tmp")
    fig.savefig(tmp, format="png", dpi=110, metadata=PNG_METADATA)
    plt.close(fig)
    os.replace(tmp, path)


def weibull(a, b, x):
    return 1.0 - np.exp(a * np.power(x, b))


def normal_cdf(z):
    return 0.5 * np.array([math.erfc(-t / math.sqrt(2.0)) for t in np.atleast_1d(z)])


def figure11(data, out):
    cases = data["cases"]
    curves = {(c["measure"], c["kind"]): c for c in data["curves"]}
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.5))
    for ax, m in zip(axes.flat, CURVE_MEASURES):
        x = np.array([c["intensity"][m] for c in cases])
        V = np.array([c["vulnerability"] for c in cases])
        ax.scatter(x, V, s=10, color="0.6", label="cases", zorder=1)
        top = max(x.max(), 1e-9)
        xs = np.linspace(top / 400.0, top * 1.05, 400)
        for kind, colour, marker in (("limit", "#e41a1c", "^"), ("suggested", "#377eb8", "o")):
            c = curves.get((m, kind))
            if c is None:
                continue
            px = [p["x"] for p in c["points"]]
            pV = [p["V"] for p in c["points"]]
            ax.scatter(px, pV, s=28, marker=marker, color=colour, edgecolor="k", linewidth=0.4, zorder=3,
                       label=f"{kind} points")
            if c["a"] is not None:
                ax.plot(xs, weibull(c["a"], c["b"], xs), color=colour, lw=1.6, zorder=2,
                        label=f"{kind}: a={c['a']:.3g}, b={c['b']:.3g}, R$^2$={100 * c['r2']:.1f}%")
            pub = c.get("published")
            if pub is not None:
                ax.plot(xs, weibull(pub["a"], pub["b"], xs), color=colour, lw=1.0, ls="--", zorder=2,
                        label=f"{kind}, published")
        ax.axhline(0.8, color="k", lw=0.6, ls=":")
        ax.set_xlabel(LABELS[m])
        ax.set_ylabel("vulnerability V")
        ax.set_ylim(-0.03, 1.05)
        ax.set_xlim(0.0, top * 1.05)
        ax.legend(fontsize=6, loc="lower right")
        ax.grid(alpha=0.3)
    fig.suptitle("Vulnerability curves V = 1 - exp(a x$^b$) (cf. Pu et al., Fig. 11)")
    fig.tight_layout()
    save(fig, out / "fig11_vulnerability_curves.png")


def figure12(data, out):
    s = data["surface"]
    g = s["grid"]
    fig, ax = plt.subplots(figsize=(7.5, 6))
    cases = data["cases"]
    if s["values_by_v_then_h"]:
        h = np.linspace(g["h_min"], g["h_max"], g["nh"])
        v = np.linspace(g["v_min"], g["v_max"], g["nv"])
        values = np.array(s["values_by_v_then_h"], dtype=float)
        shown = np.clip(values, 0.0, 1.0)  # LOESS may overshoot [0, 1] a little; the JSON keeps the raw values
        levels = np.linspace(0.0, 1.0, 21)
        filled = ax.contourf(h, v, shown, levels=levels, cmap="viridis")
        lines = ax.contour(h, v, shown, levels=[0.2, 0.4, 0.6, 0.8], colors="w", linewidths=0.8)
        ax.clabel(lines, fmt="%.1f", fontsize=7)
        fig.colorbar(filled, ax=ax, label="vulnerability V")
        title = (f"LOESS degree {s['degree']}, span {s['span']:g}, normalised: {s['normalisation']}; "
                 f"leave-one-out RMS {s['loo_rmse']:.3f}")
    else:
        title = "surface not computed: " + s.get("error", "")
    ax.scatter([c["h"] for c in cases], [c["v"] for c in cases], c=[c["vulnerability"] for c in cases],
               cmap="viridis", vmin=0.0, vmax=1.0, edgecolor="k", linewidth=0.5, s=22)
    ax.set_xlabel("h (m)")
    ax.set_ylabel("v (m/s)")
    ax.set_title(title, fontsize=8)
    fig.suptitle("Vulnerability surface V(h, v) (cf. Pu et al., Fig. 12)")
    fig.tight_layout()
    save(fig, out / "fig12_vulnerability_surface.png")


def figure13(data, out):
    intervals = {e["measure"]: e for e in data["exceedance_intervals"]}
    fits = {(e["measure"], e["state"]): e for e in data["exceedance"]}
    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    for ax, m in zip(axes.flat, EXCEEDANCE_MEASURES):
        rows = intervals[m]["intervals"]
        x = np.array([r["x"] for r in rows])
        top = max(x.max(), 1e-9) * 1.1
        xs = np.linspace(top / 500.0, top, 500)
        for state, name in STATES.items():
            colour = STATE_COLOURS[state]
            ax.plot(x, [r["p_exceed"][state] for r in rows], "o", color=colour, ms=4, label=f">= {name} ({state})")
            f = fits[(m, state)]
            if f["mu"] is not None:
                ax.plot(xs, normal_cdf((np.log(xs) - f["mu"]) / f["sigma"]), color=colour, lw=1.4)
            if f["x_at_0_8"] is not None:
                ax.axvline(f["x_at_0_8"], color=colour, lw=0.6, ls=":")
            if f.get("published_x_at_0_8") is not None:
                ax.plot([f["published_x_at_0_8"]], [0.8], marker="x", ms=8, mew=2, color=colour, ls="none",
                        label="published 0.8 thresholds (x)" if state == "L2" else None)
        ax.axhline(0.8, color="k", lw=0.6, ls=":")
        ax.set_xlabel(LABELS[m] + f", intervals of {intervals[m]['width']:g}")
        ax.set_ylabel("exceedance probability")
        ax.set_ylim(-0.03, 1.05)
        ax.set_xlim(0.0, top)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="lower right")
    weighting = data["options"]["weighting"]
    fig.suptitle(f"Exceedance probabilities by damage state, {weighting} (cf. Pu et al., Fig. 13)")
    fig.tight_layout()
    save(fig, out / "fig13_exceedance.png")


def main() -> int:
    if len(sys.argv) != 2:
        print("usage: plot_analysis.py OUT_DIR", file=sys.stderr)
        return 2
    out = pathlib.Path(sys.argv[1])
    path = out / "analysis.json"
    if not path.exists():
        print(f"plot_analysis: {path}: no such file", file=sys.stderr)
        return 2
    data = rubble_files.load_json(path, rubble_files.ANALYSIS)
    figure11(data, out)
    figure12(data, out)
    figure13(data, out)
    return 0


if __name__ == "__main__":
    sys.exit(rubble_files.run(main))
