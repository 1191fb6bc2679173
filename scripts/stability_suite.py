#!/usr/bin/env python3
"""The stability suite: every case of scenes/stability/cases.toml run through `rubble run` and held
to its stated outcome (stable with a bounded energy balance error and no particle through an intact
face, or refused with the expected exit code and message). Writes DIR/CASE/ (the run), DIR/suite.json
and, with --table, the Markdown table README shows. Exit 1 when a case misses its outcome.

  python3 scripts/stability_suite.py --out out/stability --table out/stability/table.md --rubble build/bin/rubble
  python3 scripts/stability_suite.py --out out/stability --case thin_element --rubble build/bin/rubble
"""
import argparse
import csv
import json
import math
import pathlib
import subprocess
import sys
import time
import tomllib

SUITE = pathlib.Path(__file__).resolve().parent.parent / "scenes" / "stability"
DEFAULT_MAX_BALANCE = 0.01


def load_cases(manifest):
    with open(manifest, "rb") as f:
        cases = tomllib.load(f)["case"]
    names = [c["name"] for c in cases]
    if len(set(names)) != len(names):
        raise SystemExit(f"{manifest}: case names repeat")
    for c in cases:
        if c.get("expect") not in ("stable", "refused"):
            raise SystemExit(f"{manifest}: case {c['name']}: expect must be 'stable' or 'refused'")
        if c["expect"] == "refused" and ("exit" not in c or not c.get("message")):
            raise SystemExit(f"{manifest}: case {c['name']}: a refused case names its exit and message")
    return cases


def outside_box(run_dir, box):
    """Particle ids whose final centre lies outside box = [xmin, ymin, zmin, xmax, ymax, zmax]."""
    path = run_dir / "particles_final.csv"
    if not path.exists():
        raise SystemExit(f"{path}: missing; a case with `intact` needs output.final_particles = true")
    out = []
    with open(path) as f:
        for row in csv.DictReader(f):
            x = [float(row[k]) for k in ("x", "y", "z")]
            if any(not (box[i] <= x[i] <= box[i + 3]) for i in range(3)):
                out.append(int(row["id"]))
    return out


def run_case(rubble, case, out_dir, threads):
    run_dir = out_dir / case["name"]
    cmd = [rubble, "run", str(SUITE / case["scene"]), "--out", str(run_dir), "--quiet"]
    for s in case.get("set", []):
        cmd += ["--set", s]
    if threads:
        cmd += ["--threads", str(threads)]
    start = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    summary_path = run_dir / "summary.json"
    summary = json.loads(summary_path.read_text()) if proc.returncode in (0, 3) and summary_path.exists() else None
    message = proc.stderr.strip()
    failures = []
    if case["expect"] == "stable":
        if proc.returncode != 0:
            failures.append(f"exit {proc.returncode}, expected 0: {message}")
        elif summary is None:
            failures.append("no summary.json")
        else:
            limit = case.get("max_balance", DEFAULT_MAX_BALANCE)
            error = summary["energy"]["balance_error"]
            if not (math.isfinite(error) and error < limit):
                failures.append(f"energy balance error {error:.3g} not below {limit:g}")
            if not summary["stable"]:
                failures.append("summary says unstable")
            if "intact" in case and summary.get("fem", {}).get("eroded_elements", 0) == 0:
                through = outside_box(run_dir, case["intact"])
                if through:
                    failures.append(f"particles {through[:5]} left the box {case['intact']} with no element eroded")
    else:
        if proc.returncode != case["exit"]:
            failures.append(f"exit {proc.returncode}, expected {case['exit']}: {message}")
        for needle in case["message"]:
            if needle not in message:
                failures.append(f"message lacks '{needle}': {message}")
    return {
        "name": case["name"],
        "what": case["what"],
        "expect": case["expect"],
        "exit": proc.returncode,
        "message": message,
        "dt": summary["dt"] if summary else None,
        "limited_by": summary["critical_dt_limited_by"] if summary else None,
        "steps": summary["steps"] if summary else None,
        "balance_error": summary["energy"]["balance_error"] if summary else None,
        "eroded": summary.get("fem", {}).get("eroded_elements") if summary else None,
        "seconds": seconds,
        "failures": failures,
    }


def outcome_text(r):
    if r["exit"] == 0:
        eroded = f", {r['eroded']} eroded" if r["eroded"] else ""
        return f"stable, balance error {r['balance_error']:.1e}{eroded}"
    first = r["message"].splitlines()[0] if r["message"] else ""
    # The cause without the scene path that starts a load-time refusal.
    cause = first.split(".toml: ", 1)[-1].replace("rubble run: ", "")
    if "): " in cause:  # the cause and its limit; the advice that follows is in the run's message
        cause = cause[: cause.index("): ") + 1]
    return f"refused, exit {r['exit']}: {cause}"


def table(results):
    lines = ["| case | what | dt (s) | outcome | cost (s) |", "|---|---|---:|---|---:|"]
    for r in results:
        dt = f"{r['dt']:.2e}" if r["dt"] else "—"
        lines.append(f"| {r['name']} | {r['what']} | {dt} | {outcome_text(r).replace('|', '/')} | {r['seconds']:.1f} |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rubble", required=True, help="the rubble executable")
    ap.add_argument("--out", default="out/stability", help="folder for the runs and suite.json")
    ap.add_argument("--case", action="append", default=[], help="run only this case (repeatable)")
    ap.add_argument("--threads", type=int, default=0, help="threads per run (0: rubble's default)")
    ap.add_argument("--table", help="write the Markdown table here")
    ap.add_argument("--manifest", default=str(SUITE / "cases.toml"))
    args = ap.parse_args()
    cases = load_cases(args.manifest)
    known = {c["name"] for c in cases}
    for name in args.case:
        if name not in known:
            raise SystemExit(f"no case '{name}' in {args.manifest}")
    chosen = [c for c in cases if not args.case or c["name"] in args.case]
    out_dir = pathlib.Path(args.out)
    out_dir.mkdir(parents=True, exist_ok=True)
    results = []
    for case in chosen:
        r = run_case(args.rubble, case, out_dir, args.threads)
        verdict = "ok" if not r["failures"] else "FAILED"
        print(f"{r['name']}: {verdict} ({outcome_text(r)}, {r['seconds']:.1f} s)")
        for f in r["failures"]:
            print(f"  {f}")
        results.append(r)
    if not args.case:
        (out_dir / "suite.json").write_text(json.dumps(results, indent=1) + "\n")
    if args.table:
        pathlib.Path(args.table).write_text(table(results))
    sys.exit(1 if any(r["failures"] for r in results) else 0)


if __name__ == "__main__":
    main()
