#!/usr/bin/env python3
"""One compact Markdown table per study of benchmarks/studies.sh (results/studies/NAME/convergence.json):
the knob's values, run time, and each quantity with its relative error, then the observed orders and
where each reference comes from. docs/studies.md is made of these.

usage: studies_table.py [--dir results/studies] [NAME ...]
"""
import argparse
import json
import pathlib


def short(v, digits=3):
    return f"{v:.{digits}g}"


def table(study):
    j = json.loads((study / "convergence.json").read_text())
    names = [q["name"] for q in j["quantities"]]
    lines = [f"| {j['param']} | run time (s) | " + " | ".join(names) + " |", "|---|---:|" + "---:|" * len(names)]
    for run in j["runs"]:
        if not run["ok"]:
            lines.append(f"| {run['value']} | {short(run['wall_seconds'])} | " + " | ".join("—" for _ in names) + " |")
            continue
        cells = []
        for q, value, error in zip(j["quantities"], run["quantity"], run["error"]):
            err = short(error, 2) if q["reference"] == 0 else f"{100 * error:.1f} %"
            cells.append(f"{short(value, 4)} ({err})")
        lines.append(f"| {run['value']} | {short(run['wall_seconds'])} | " + " | ".join(cells) + " |")
    def source(q):
        if q["reference_from"].startswith("Richardson"):
            return "Richardson of the three" + q["reference_from"].split("finest runs", 1)[1]
        return "the finest run"
    refs = "Errors against: " + "; ".join(f"{q['name'].split('.')[-1]} {source(q)}" for q in j["quantities"]) + "."
    return "\n".join(lines) + "\n\n" + refs + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dir", default="results/studies")
    ap.add_argument("names", nargs="*")
    args = ap.parse_args()
    root = pathlib.Path(args.dir)
    studies = [root / n for n in args.names] if args.names else sorted(p for p in root.iterdir() if (p / "convergence.json").exists())
    for s in studies:
        print(f"### {s.name}\n\n{table(s)}")


if __name__ == "__main__":
    main()
