#!/usr/bin/env python3
"""Whole-scene benchmarks (`make bench`): one building-impact sample (v 6 m/s, h 3 m, rho 1800, 0.15 s)
at three resolutions (element size with particles of the same size) and the 2 s flume with its rigid
and its elastic barrier, each on the same thread count. Reports wall time (relaxation and run),
particle-steps/s, element-steps/s, the share of each pipeline stage, the hourglass-to-internal energy
ratio, the energy balance and the responses, as a Markdown table.

usage: bench_scenes.py --rubble build/bin/rubble [--threads 2] [--quick | --building] [--out results/bench/scenes.md]
  --quick     the 0.3 m and 0.2 m building only (no 0.1 m, no flume)
  --building  the three building resolutions, no flume
"""
import argparse
import json
import pathlib
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
BUILDING = [  # element size, particle diameters
    (0.3, 0.25, 0.35),
    (0.2, 0.15, 0.25),
    (0.1, 0.075, 0.125),
]


def run(rubble, scene, sets, threads, out):
    cmd = [rubble, "run", str(ROOT / "scenes" / scene), "--threads", str(threads), "--quiet", "--out", str(out)]
    for s in sets:
        cmd += ["--set", s]
    start = time.monotonic()
    done = subprocess.run(cmd, capture_output=True, text=True)
    total = time.monotonic() - start
    if done.returncode != 0:
        print(f"bench_scenes: {' '.join(cmd)} exited {done.returncode}: {done.stderr.strip()}", file=sys.stderr)
    return json.loads((out / "summary.json").read_text()), total


def stage_shares(summary):
    """Share of each stage in the engines' time (summary stages{} maps stage to engine names)."""
    seconds = summary.get("engine_seconds", {})
    total = sum(seconds.values()) or 1.0
    shares = {}
    for stage, engines in summary["stages"].items():
        share = sum(seconds.get(e, 0.0) for e in engines) / total
        if share >= 0.005:
            shares[stage] = share
    return ", ".join(f"{k} {100 * v:.0f} %" for k, v in sorted(shares.items(), key=lambda kv: -kv[1]))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rubble", required=True)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--building", action="store_true")
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("results/bench/scenes.md"))
    args = parser.parse_args()
    lines = [f"# Whole-scene benchmarks ({args.threads} threads)", "",
             "## Building impact: v 6 m/s, h 3 m, rho 1800 kg/m3, 0.15 s", "",
             "| element, particles (m) | particles | hexahedra + beams | steps | relaxation (s) | run (s) | total (s) "
             "| particle-steps/s | element-steps/s | stages | hourglass / internal | balance | drift | D_wall (m) | D_column (m) "
             "| eroded | peak force (MN) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as tmp:
        for size, d_min, d_max in BUILDING[:2] if args.quick else BUILDING:
            out = pathlib.Path(tmp) / f"building_{size}"
            s, total = run(args.rubble, "building_impact.toml",
                           [f"mesh.element_size={size}", f"particles.d_min={d_min}", f"particles.d_max={d_max}"], args.threads, out)
            r = s["response"]
            lines.append(
                f"| {size}, {d_min}-{d_max} | {s['particles']} | {s['elements']} + {s['beams']} | {s['steps']} "
                f"| {s['relaxation']['wall_seconds']:.1f} | {s['wall_seconds']:.1f} | {total:.1f} "
                f"| {s['particle_steps_per_second'] / 1e6:.2f} M | {s['element_steps_per_second'] / 1e6:.2f} M | {stage_shares(s)} "
                f"| {s['fem']['hourglass_to_internal']:.3f} | {s['energy']['max_balance_error']:.1e} | {r['drift_ratio_rear']:.4f} "
                f"| {r['d_wall']:.4f} | {r['d_column']:.4f} | {r['eroded_elements']} | {r['peak_impact_force'] / 1e6:.2f} |")
            print(lines[-1], flush=True)
        if not (args.quick or args.building):
            lines += ["", "## Flume (PAPER.md §7), 2 s", "",
                      "| barrier | particles | steps | run (s) | particle-steps/s | max overlap / r | balance | front arrival (s) "
                      "| peak force raw / smoothed (N) | deposit perpendicular (m) | deposit parallel (m) | overflow |",
                      "|---|---|---|---|---|---|---|---|---|---|---|---|"]
            # the elastic barrier's penalty at SLSFAC 0.002: LS-DYNA's default 0.1 against 0.02 m PMMA-like
            # elements limits the step to 2.6e-6 s (781k steps); 0.002 gives 7.4e-6 s with overlaps still small
            for barrier, sets in (("rigid", []), ("elastic", ["coupling.slsfac=0.002"])):
                out = pathlib.Path(tmp) / f"flume_{barrier}"
                s, total = run(args.rubble, "flume.toml", [f"flume.barrier={barrier}"] + sets, args.threads, out)
                f = s["flume"]
                lines.append(
                    f"| {barrier} | {s['particles']} | {s['steps']} | {s['wall_seconds']:.1f} "
                    f"| {s['particle_steps_per_second'] / 1e6:.2f} M | {s['max_overlap_ratio']:.2f} | {s['energy']['max_balance_error']:.1e} "
                    f"| {f['front_arrival_time']:.3f} | {f['peak_force']:.0f} / {f['peak_force_smoothed']:.0f} "
                    f"| {f['deposit_length_perpendicular']:.3f} | {f['deposit_length_parallel']:.3f} | {100 * f['overflow_mass_share']:.1f} % |")
                print(lines[-1], flush=True)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text("\n".join(lines) + "\n")
    print(f"bench_scenes: wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
