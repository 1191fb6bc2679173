#!/usr/bin/env python3
"""Spread of one building-impact sample's results under a tiny change of its speed: runs the sample
(default v 6 m/s, h 3 m, rho 1800 kg/m3, 0.2 m) at v + k dv for k = -2..2 and reports each run's
hourglass-to-internal ratio, eroded elements, drift, peak force and energy balance, then their mean,
minimum and maximum. A cracking building responds chaotically: the spread is the error bar of any
one run's figures.

usage: study_impact_spread.py --rubble build/bin/rubble [--dv 0.001] [--threads 2] [--set KEY=VALUE ...]
"""
import argparse
import json
import pathlib
import statistics
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rubble", required=True)
    parser.add_argument("--v", type=float, default=6.0)
    parser.add_argument("--dv", type=float, default=0.001)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--set", action="append", default=[], help="extra scene overrides, KEY=VALUE")
    args = parser.parse_args()
    keys = ["hourglass_to_internal", "eroded_elements", "drift_ratio_rear", "peak_impact_force", "max_balance_error"]
    rows = []
    print("| v (m/s) | hourglass / internal | eroded | drift | peak force (MN) | balance |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(-2, 3):
            v = args.v + k * args.dv
            out = pathlib.Path(tmp) / f"v{k}"
            cmd = [args.rubble, "run", str(ROOT / "scenes" / "building_impact.toml"), "--threads", str(args.threads),
                   "--quiet", "--out", str(out), "--set", f"sample.v={v:.6g}"]
            for s in args.set:
                cmd += ["--set", s]
            done = subprocess.run(cmd)
            if done.returncode != 0:
                print(f"| {v:.4f} | refused (exit {done.returncode}) | | | | |", flush=True)
                continue
            s = json.loads((out / "summary.json").read_text())
            r = s["response"]
            row = {"hourglass_to_internal": s["fem"]["hourglass_to_internal"], "eroded_elements": r["eroded_elements"],
                   "drift_ratio_rear": r["drift_ratio_rear"], "peak_impact_force": r["peak_impact_force"] / 1e6,
                   "max_balance_error": s["energy"]["max_balance_error"]}
            rows.append(row)
            print(f"| {v:.4f} | {row['hourglass_to_internal']:.3f} | {row['eroded_elements']} | {row['drift_ratio_rear']:.4f} "
                  f"| {row['peak_impact_force']:.2f} | {row['max_balance_error']:.1e} |", flush=True)
    if not rows:
        return 1
    for name, f in (("mean", statistics.mean), ("min", min), ("max", max)):
        vals = [f([row[k] for row in rows]) for k in keys]
        print(f"| {name} | {vals[0]:.3f} | {vals[1]:.0f} | {vals[2]:.4f} | {vals[3]:.2f} | {vals[4]:.1e} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
