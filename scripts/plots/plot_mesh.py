#!/usr/bin/env python3
"""Draws a `rubble mesh` building: the front elevation (the impact face, x = 0, seen from upstream)
and the side elevation (y = 0) with the elements nearest the viewer coloured by component (farther
ones, seen through openings, darker), the monitor lines A, B, C and the member feet on the side seen,
and the rebar within 0.3 m of the side seen through the concrete.

usage: plot_mesh.py MESH.h5 OUT.png   (Debian python3-h5py, python3-matplotlib, python3-numpy)
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
import numpy as np  # noqa: E402
import rubble_files  # noqa: E402  (the file formats; beside this script)

COMPONENTS = {1: ("wall", "#c9b79c"), 2: ("column", "#7f8c8d"), 3: ("beam", "#5d6d7e"), 4: ("slab", "#aab7b8"),
              5: ("foundation", "#6e5a4e")}
MARKS = {"line_A": ("tab:red", "A"), "line_B": ("tab:blue", "B"), "line_C": ("tab:green", "C"),
         "wall_foot": ("tab:orange", "wall foot"), "column_foot": ("tab:purple", "column foot")}


def nearest_faces(lo, hi, component, view_axis, axes):
    """Rectangles of the elements nearest a viewer on the low side of view_axis, one per projected cell."""
    u, w = axes
    keys = np.round(np.stack([lo[:, u], lo[:, w]], axis=1), 9)
    order = np.lexsort((lo[:, view_axis], keys[:, 1], keys[:, 0]))
    keys_sorted = keys[order]
    first = np.ones(len(order), dtype=bool)
    first[1:] = np.any(keys_sorted[1:] != keys_sorted[:-1], axis=1)
    pick = order[first]
    rects = [[(lo[e, u], lo[e, w]), (hi[e, u], lo[e, w]), (hi[e, u], hi[e, w]), (lo[e, u], hi[e, w])] for e in pick]
    # farther faces (seen through openings) darker
    depth = lo[pick, view_axis] - lo[:, view_axis].min()
    shade = 1.0 - 0.55 * depth / max(np.ptp(lo[:, view_axis]), 1e-12)
    colours = [np.array(matplotlib.colors.to_rgb(COMPONENTS.get(int(component[e]), ("none", "white"))[1])) * k
               for e, k in zip(pick, shade)]
    return rects, colours


def elevation(ax, f, view_axis, axes, title, rebar_near=None):
    nodes = f["nodes"][:]
    hexes = f["hexahedra"][:]
    component = f["hexahedron_component"][:] if "hexahedron_component" in f else np.zeros(len(hexes), np.uint8)
    lo, hi = nodes[hexes[:, 0]], nodes[hexes[:, 6]]
    rects, colours = nearest_faces(lo, hi, component, view_axis, axes)
    ax.add_collection(PolyCollection(rects, facecolors=colours, edgecolors="0.25", linewidths=0.15))
    u, w = axes
    if rebar_near is not None and "beams" in f:
        beams = f["beams"][:]
        a, b = nodes[beams[:, 0]], nodes[beams[:, 1]]
        near = (np.minimum(a[:, view_axis], b[:, view_axis]) < rebar_near)
        segs = np.stack([a[near][:, [u, w]], b[near][:, [u, w]]], axis=1)
        ax.add_collection(LineCollection(segs, colors="tab:red", linewidths=0.4, alpha=0.6))
    if "node_sets" in f:
        for name, (colour, label) in MARKS.items():
            if name in f["node_sets"] and len(f["node_sets"][name]):
                p = nodes[f["node_sets"][name][:]]
                p = p[p[:, view_axis] < nodes[:, view_axis].min() + 0.35]  # the sets on the side seen
                if len(p):
                    ax.plot(p[:, u], p[:, w], "o", ms=2.2, color=colour, label=label)
    ax.autoscale()
    ax.set_aspect("equal")
    ax.set_xlabel("xyz"[u] + " (m)")
    ax.set_ylabel("xyz"[w] + " (m)")
    ax.set_title(title, fontsize=10)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh")
    parser.add_argument("png")
    a = parser.parse_args()
    with rubble_files.open_h5(a.mesh, rubble_files.MESH) as f:
        # the legend gathers the marks of both views

        fig, (front, side) = plt.subplots(1, 2, figsize=(13, 5.2), gridspec_kw={"width_ratios": [3.15, 6.4]})
        elevation(front, f, 0, (1, 2), "front (impact face, x = 0)")
        elevation(side, f, 1, (0, 2), "side (y = 0), rebar within 0.3 m of it in red", rebar_near=0.3)
        handles = [Patch(facecolor=c, edgecolor="0.25", label=n) for n, c in COMPONENTS.values()]
        marks = {}
        for ax in (front, side):
            for h, l in zip(*ax.get_legend_handles_labels()):
                marks.setdefault(l, h)
        markers, labels = list(marks.values()), list(marks.keys())
        fig.legend(handles + markers, [h.get_label() for h in handles] + labels, loc="lower center", ncol=10,
                   fontsize=8, frameon=False)
        fig.tight_layout(rect=(0, 0.06, 1, 1))
        fig.savefig(a.png, dpi=150)
    print(f"plot_mesh: wrote {a.png}")


if __name__ == "__main__":
    sys.exit(rubble_files.run(main))
