#!/usr/bin/env python3
"""Scale of the impact force: runs the building-impact scene with a stiff elastic building (the
scene's stiff_elastic, E 300 GPa), a 6 m block on a frictionless ground, 0.3 m, 0.45 s, for four
samples (v, h), and prints the impact-face force over rho v^2 h w (w the block's width), averaged
over the surge windows and the quasi-steady part (0.15-0.45 s), with the Froude number v / sqrt(g h).

usage: study_impact_scale.py --rubble build/bin/rubble [--threads 2] [--set KEY=VALUE ...]
"""
import argparse
import json
import pathlib
import subprocess
import sys
import tempfile

import h5py
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
WIDTH = 3.15  # m: the block spans the building's width (scenes.md "Building impact")
SAMPLES = [(6.0, 3.0), (4.0, 2.0), (10.0, 2.0), (3.0, 5.0)]
WINDOWS = [(0.0, 0.02), (0.02, 0.05), (0.05, 0.1), (0.1, 0.15), (0.15, 0.45)]
SCENE_SETS = ["fem.meshes.0.material=stiff_elastic", "debris.length=6", "debris.ground_friction=0", "simulation.end_time=0.45",
              "mesh.element_size=0.3", "particles.d_min=0.25", "particles.d_max=0.35", "output.fields=false"]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rubble", required=True)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--set", action="append", default=[], help="extra scene overrides, KEY=VALUE")
    args = parser.parse_args()
    heads = " | ".join(f"{a:g}–{b:g} s" for a, b in WINDOWS)
    print(f"| v (m/s) | h (m) | Fr = v/√(gh) | {heads} |")
    print("|---" * (3 + len(WINDOWS)) + "|")
    with tempfile.TemporaryDirectory() as tmp:
        for v, h in SAMPLES:
            out = pathlib.Path(tmp) / f"v{v}_h{h}"
            cmd = [args.rubble, "run", str(ROOT / "scenes" / "building_impact.toml"), "--threads", str(args.threads), "--quiet",
                   "--out", str(out), "--set", f"sample.v={v}", "--set", f"sample.h={h}"]
            for s in SCENE_SETS + args.set:
                cmd += ["--set", s]
            done = subprocess.run(cmd)
            if done.returncode != 0:
                print(f"| {v:g} | {h:g} | refused (exit {done.returncode}) |", flush=True)
                continue
            summary = json.loads((out / "summary.json").read_text())
            rho = summary["sample"]["rho"]
            with h5py.File(out / "timeseries.h5", "r") as f:
                t = f["time"][:]
                force = f["response/impact_force"][:]
            scale = rho * v * v * h * WIDTH
            ratios = []
            for a, b in WINDOWS:
                inside = (t > a) & (t <= b)
                ratios.append(f"{force[inside].mean() / scale:.2f}" if inside.any() else "")
            print(f"| {v:g} | {h:g} | {v / np.sqrt(9.81 * h):.2f} | " + " | ".join(ratios) + " |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
