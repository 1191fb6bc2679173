#!/usr/bin/env python3
"""Peer benchmark: time rubble, LIGGGHTS and YADE on the same settled packing (benchmarks/peers/README.md),
interleaved run by run, and write a markdown table (--out) plus the raw numbers (--json).

    python3 benchmarks/peers/run_peers.py --n 10000 --threads 1 --reps 1
"""
import argparse
import csv
import json
import math
import os
import platform
import random
import re
import shlex
import shutil
import statistics
import string
import subprocess
import sys
import time
import tomllib
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
CODES = ("rubble", "liggghts", "yade")
CSV_HEADER = ["id", "x", "y", "z", "r", "vx", "vy", "vz", "wx", "wy", "wz"]
LOOP_RE = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")


class BenchError(RuntimeError):
    pass


def log(msg):
    print(f"[run_peers {time.strftime('%H:%M:%S')}] {msg}", flush=True)


# ---------------------------------------------------------------- scene constants (from settle.toml)

def scene_constants():
    """The material and contact values every code uses, read from settle.toml so they live once."""
    with open(HERE / "settle.toml", "rb") as f:
        s = tomllib.load(f)
    p, c, w = s["particles"], s["contact"], s["walls"][0]
    k = dict(d_min=p["d_min"], d_max=p["d_max"], density=p["density"], young=p["young"],
             poisson=p["poisson"], norm_k=c["norm_k"], shear_k=c["shear_k"],
             damping_normal=c["damping_normal"], damping_tangential=c["damping_tangential"],
             friction=c["friction"], wall_friction=w["friction"], skin=s["simulation"]["skin"],
             gravity=s["simulation"]["gravity"], aspect=p["aspect"],
             solid_fraction=p["solid_fraction"], seed=p["seed"])
    if k["friction"] != k["wall_friction"]:
        raise BenchError("settle.toml: LIGGGHTS/YADE inputs assume wall friction == particle friction")
    return k


def mean_pair_constants(k):
    """LIGGGHTS hooke/stiffness needs one k_n, k_t, gamma_n, gamma_t per type pair: the DES values
    (Eq. 16-17) of two spheres of the mean diameter (d_min + d_max) / 2."""
    r = 0.25 * (k["d_min"] + k["d_max"])
    bulk = k["young"] / (3.0 * (1.0 - 2.0 * k["poisson"]))
    kn = k["norm_k"] * (bulk * r) ** 2 / (2.0 * bulk * r)
    kt = k["shear_k"] * kn
    mstar = 0.5 * k["density"] * 4.0 / 3.0 * math.pi * r ** 3
    # absolute_damping off: the damping force is m* gamma v, so gamma = c / m* = 2 eta sqrt(k / m*)
    return dict(radius=r, kn=kn, kt=kt, mstar=mstar,
                gamman=2.0 * k["damping_normal"] * math.sqrt(kn / mstar),
                gammat=2.0 * k["damping_tangential"] * math.sqrt(kt / mstar))


# ---------------------------------------------------------------- packings

def read_packing_csv(path):
    with open(path) as f:
        reader = csv.DictReader(f)
        missing = [h for h in CSV_HEADER if h not in (reader.fieldnames or [])]
        if missing:
            raise BenchError(f"{path}: missing columns {missing} (expected {','.join(CSV_HEADER)})")
        return [{h: (int(row[h]) if h == "id" else float(row[h])) for h in CSV_HEADER} for row in reader]


def write_packing_csv(path, rows):
    tmp = Path(str(path) + ".tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(CSV_HEADER)
        for p in rows:
            w.writerow([p["id"]] + [repr(p[h]) for h in CSV_HEADER[1:]])
    tmp.replace(path)


def walls_from_extent(rows):
    """Box of the packing's surface extent (x +- r); top at the highest sphere's top."""
    lo = [min(p[a] - p["r"] for p in rows) for a in "xyz"]
    hi = [max(p[a] + p["r"] for p in rows) for a in "xyz"]
    return {"min": lo, "max": hi, "from": "packing extent (summary.json had no walls)"}


def rubble_packing(args, n, k):
    """Settle n spheres with rubble once (cached); returns the CSV path and the container box."""
    cache = args.work / "cache" / str(n)
    csv_path, summary_path = cache / "particles_final.csv", cache / "summary.json"
    if not (csv_path.exists() and summary_path.exists()):
        tmp = args.work / "cache" / f"{n}.tmp"
        shutil.rmtree(tmp, ignore_errors=True)
        tmp.parent.mkdir(parents=True, exist_ok=True)
        cmd = [str(args.rubble), "run", str(HERE / "settle.toml"), "--set", f"particles.count={n}",
               "--threads", str(max(args.threads)), "--out", str(tmp), "--quiet"]
        log(f"settling N={n} with rubble: {shlex.join(cmd)}")
        run_checked(cmd, args.work / "cache" / f"{n}.settle.log", args.timeout)
        for f in ("particles_final.csv", "summary.json"):
            if not (tmp / f).exists():
                raise BenchError(f"rubble settle run wrote no {tmp / f}")
        shutil.rmtree(cache, ignore_errors=True)
        tmp.replace(cache)
    rows = read_packing_csv(csv_path)
    summary = json.loads(summary_path.read_text())
    walls = next(({"min": w["min"], "max": w["max"], "from": "summary.json walls"}
                  for w in summary.get("walls", []) if "min" in w and "max" in w), None)
    return csv_path, walls or walls_from_extent(rows), len(rows), "rubble settle.toml"


def lattice(n, k, rng):
    """n spheres of diameters U(d_min, d_max) on a jittered FCC lattice (neighbour distance 1.02 d_max)
    filling, from z = 0 upwards, the square footprint rubble's region = "auto" gives n spheres."""
    dmin, dmax = k["d_min"], k["d_max"]
    mean_d3 = (dmax ** 4 - dmin ** 4) / (4.0 * (dmax - dmin))
    width = (n * math.pi / 6.0 * mean_d3 / (k["solid_fraction"] * k["aspect"])) ** (1.0 / 3.0)
    nn = 1.02 * dmax
    cell = nn * math.sqrt(2.0)
    jitter = 0.45 * (nn - dmax) / math.sqrt(3.0)
    per_side = int((width - dmax) / cell) + 1
    basis = [(0, 0, 0), (0.5, 0.5, 0), (0.5, 0, 0.5), (0, 0.5, 0.5)]
    sites, iz = [], 0
    while len(sites) < n:
        for layer in (0.0, 0.5):
            for bx, by, bz in basis:
                if bz != layer:
                    continue
                for ix in range(per_side):
                    for iy in range(per_side):
                        x, y = 0.5 * dmax + (ix + bx) * cell, 0.5 * dmax + (iy + by) * cell
                        if x <= width - 0.5 * dmax and y <= width - 0.5 * dmax:
                            sites.append((x, y, 0.5 * dmax + (iz + layer) * cell))
        iz += 1
    rows = []
    for i, (x, y, z) in enumerate(sites[:n]):
        j = [rng.uniform(-jitter, jitter) for _ in range(3)]
        rows.append(dict(id=i, x=x + j[0], y=y + j[1], z=z + j[2], r=0.5 * rng.uniform(dmin, dmax),
                         vx=0.0, vy=0.0, vz=0.0, wx=0.0, wy=0.0, wz=0.0))
    top = max(width * k["aspect"], max(p["z"] + p["r"] for p in rows))
    return rows, {"min": [0.0, 0.0, 0.0], "max": [width, width, top], "from": "synthetic lattice box"}


def synthetic_packing(args, n, k):
    """A jittered lattice settled by LIGGGHTS for --settle-time (cached): a stand-in for rubble's."""
    cache = args.work / "cache" / f"synthetic-{n}"
    csv_path, meta_path = cache / "particles_final.csv", cache / "packing.json"
    if not (csv_path.exists() and meta_path.exists()):
        require_tools(["liggghts"], args)
        cache.mkdir(parents=True, exist_ok=True)
        rows, walls = lattice(n, k, random.Random(k["seed"]))
        # long enough for the top layer to fall the lattice height and come to rest
        height = max(p["z"] for p in rows)
        settle_time = args.settle_time or max(0.3, 1.5 * math.sqrt(2.0 * height / 9.81))
        steps = int(round(settle_time / args.dt))
        data = cache / "lattice.data"
        write_liggghts_data(data, rows, walls, k)
        dump = cache / "settled.dump"
        threads = max(args.threads)
        log(f"settling synthetic N={n} with LIGGGHTS: {steps} steps of {args.dt:g} s on {threads} procs")
        cmd = mpirun(threads) + liggghts_cmd(cache / "log.settle", data, walls, k, args.dt, steps, dump)
        run_checked(cmd, cache / "settle.out", args.timeout, logfile=cache / "log.settle")
        settled = read_last_dump(dump)
        if len(settled) != n:
            raise BenchError(f"LIGGGHTS settling lost particles: {len(settled)} of {n} left")
        write_packing_csv(csv_path, settled)
        meta_path.write_text(json.dumps({"particles": n, "walls": walls, "settle_steps": steps,
                                         "dt": args.dt, "source": "synthetic lattice + LIGGGHTS"},
                                        indent=1))
        dump.unlink()
    meta = json.loads(meta_path.read_text())
    source = f"synthetic lattice, LIGGGHTS-settled {meta['settle_steps']} x {meta['dt']:g} s"
    return csv_path, meta["walls"], meta["particles"], source


def read_last_dump(path):
    lines = Path(path).read_text().splitlines()
    start = max(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[start].split()[2:]
    rows = []
    for line in lines[start + 1:]:
        v = dict(zip(cols, line.split()))
        rows.append(dict(id=int(v["id"]) - 1, x=float(v["x"]), y=float(v["y"]), z=float(v["z"]),
                         r=float(v["radius"]), vx=float(v["vx"]), vy=float(v["vy"]), vz=float(v["vz"]),
                         wx=float(v["omegax"]), wy=float(v["omegay"]), wz=float(v["omegaz"])))
    return rows


# ---------------------------------------------------------------- per-code inputs and runs

def write_liggghts_data(path, rows, walls, k):
    lo, hi = walls["min"], walls["max"]
    m = k["d_max"]
    ztop = max(hi[2], max(p["z"] + p["r"] for p in rows)) + 0.5 * (hi[2] - lo[2]) + m
    with open(path, "w") as f:
        f.write("LIGGGHTS data file written by run_peers.py (atom_style granular)\n\n")
        f.write(f"{len(rows)} atoms\n1 atom types\n\n")
        f.write(f"{lo[0] - m!r} {hi[0] + m!r} xlo xhi\n{lo[1] - m!r} {hi[1] + m!r} ylo yhi\n")
        f.write(f"{lo[2] - m!r} {ztop!r} zlo zhi\n\nAtoms\n\n")
        for i, p in enumerate(rows):
            f.write(f"{i + 1} 1 {2 * p['r']!r} {k['density']!r} {p['x']!r} {p['y']!r} {p['z']!r}\n")
        f.write("\nVelocities\n\n")
        for i, p in enumerate(rows):
            f.write(f"{i + 1} {p['vx']!r} {p['vy']!r} {p['vz']!r} {p['wx']!r} {p['wy']!r} {p['wz']!r}\n")


def mpirun(procs):
    cmd = ["mpirun", "-np", str(procs), "--oversubscribe", "--bind-to", "none"]
    if os.geteuid() == 0:
        cmd.insert(1, "--allow-run-as-root")
    return cmd


def liggghts_cmd(logfile, data, walls, k, dt, steps, dump=None):
    c = mean_pair_constants(k)
    var = dict(data=data, dt=repr(dt), steps=steps, skin=repr(k["skin"]), kn=repr(c["kn"]),
               kt=repr(c["kt"]), gn=repr(c["gamman"]), gt=repr(c["gammat"]), mu=repr(k["friction"]),
               xlo=repr(walls["min"][0]), xhi=repr(walls["max"][0]), ylo=repr(walls["min"][1]),
               yhi=repr(walls["max"][1]), zlo=repr(walls["min"][2]), dump=dump or "none",
               settle=int(dump is not None))
    cmd = ["liggghts", "-in", str(HERE / "in.liggghts"), "-log", str(logfile), "-screen", "none",
           "-echo", "none"]
    for name, value in var.items():
        cmd += ["-var", name, str(value)]
    return cmd


def run_checked(cmd, output, timeout, env=None, logfile=None):
    """Run cmd from the repo root, its output to a file; on failure raise with the output's tail (and
    the ERROR lines of logfile, where the program writes its messages)."""
    with open(output, "w") as out:
        try:
            proc = subprocess.run(cmd, stdout=out, stderr=subprocess.STDOUT, timeout=timeout,
                                  env=env, cwd=ROOT)
        except subprocess.TimeoutExpired:
            raise BenchError(f"timed out after {timeout} s: {shlex.join(cmd)} (output in {output})")
    if proc.returncode != 0:
        tail = "\n".join(Path(output).read_text(errors="replace").splitlines()[-15:])
        if logfile and Path(logfile).exists():
            errors = [l for l in Path(logfile).read_text(errors="replace").splitlines() if "ERROR" in l]
            tail += "\n--- ERROR lines of " + str(logfile) + ":\n" + "\n".join(errors[-5:])
        raise BenchError(f"exit {proc.returncode}: {shlex.join(cmd)}\n--- last lines of {output}:\n{tail}")


def peak_rss_kib(path):
    """Sum of the %M lines /usr/bin/time wrote (one per process; MPI ranks append to one file)."""
    values = [int(l) for l in Path(path).read_text().split("\n") if l.strip().isdigit()]
    if not values:
        raise BenchError(f"{path}: no peak-RSS value from /usr/bin/time")
    return sum(values), len(values)


def timed(path):
    return ["/usr/bin/time", "-f", "%M", "-a", "-o", str(path)]


def run_rubble(args, case, rundir):
    steps = args.steps
    w = case["walls"]
    tmpl = string.Template((HERE / "throughput.toml.in").read_text())
    scene = rundir / "throughput.toml"
    text = tmpl.substitute(
        end_time=repr(steps * args.dt), dt=repr(args.dt), skin=repr(case["k"]["skin"]),
        file=str(case["csv"]), xmin=repr(w["min"][0]), ymin=repr(w["min"][1]), zmin=repr(w["min"][2]),
        xmax=repr(w["max"][0]), ymax=repr(w["max"][1]), zmax=repr(w["max"][2]))
    with open(HERE / "settle.toml", "rb") as f:
        settle = tomllib.load(f)
    filled = tomllib.loads(text)
    material = ("d_min", "d_max", "density", "young", "poisson")
    for table_name in ("contact", "particles"):
        for key, value in filled[table_name].items():
            if table_name == "particles" and key not in material:
                continue
            if key in settle[table_name] and settle[table_name][key] != value:
                raise BenchError(f"throughput.toml.in: [{table_name}] {key} = {value!r} but settle.toml "
                                 f"has {settle[table_name][key]!r}; keep the two scenes alike")
    scene.write_text(text)
    out = rundir / "out"
    cmd = timed(rundir / "rss") + [str(args.rubble), "run", str(scene), "--threads", str(case["T"]),
                                   "--out", str(out), "--quiet"]
    run_checked(cmd, rundir / "stdout.txt", args.timeout)
    s = json.loads((out / "summary.json").read_text())
    for key in ("particle_steps_per_second", "steps", "particles"):
        if key not in s:
            raise BenchError(f"{out / 'summary.json'} has no '{key}'")
    return dict(steps=s["steps"], particles=s["particles"], pps=s["particle_steps_per_second"],
                loop_seconds=s["particles"] * s["steps"] / s["particle_steps_per_second"],
                wall_seconds=s.get("wall_seconds"), stable=s.get("stable"), dt=s.get("dt"))


def run_liggghts(args, case, rundir):
    cmd = mpirun(case["T"]) + timed(rundir / "rss") + liggghts_cmd(
        rundir / "log.liggghts", case["data"], case["walls"], case["k"], args.dt, args.steps)
    run_checked(cmd, rundir / "stdout.txt", args.timeout, logfile=rundir / "log.liggghts")
    loops = LOOP_RE.findall((rundir / "log.liggghts").read_text())
    if not loops:
        raise BenchError(f"{rundir / 'log.liggghts'}: no 'Loop time of ...' line")
    seconds, procs, steps, atoms = loops[-1]
    seconds, steps, atoms = float(seconds), int(steps), int(atoms)
    return dict(steps=steps, particles=atoms, pps=atoms * steps / seconds, loop_seconds=seconds,
                procs=int(procs))


def run_yade(args, case, rundir):
    cfg = dict(case["k"], csv=str(case["csv"]), walls=case["walls"], dt=args.dt,
               steps=args.yade_steps, out=str(rundir / "yade.json"))
    (rundir / "config.json").write_text(json.dumps(cfg, indent=1))
    env = dict(os.environ, OMP_NUM_THREADS=str(case["T"]))
    cmd = timed(rundir / "rss") + ["yade", "-j", str(case["T"]), "-n", "-x",
                                   str(HERE / "yade_bench.py"), str(rundir / "config.json")]
    run_checked(cmd, rundir / "stdout.txt", args.timeout, env=env)
    r = json.loads((rundir / "yade.json").read_text())
    return dict(steps=r["steps"], particles=r["particles"], pps=r["particle_steps_per_second"],
                loop_seconds=r["loop_seconds"], contacts=r["contacts"], en=r["en"],
                damping_ratio_check=r["damping_ratio_check"], threads_reported=r["threads"])


RUNNERS = {"rubble": run_rubble, "liggghts": run_liggghts, "yade": run_yade}


# ---------------------------------------------------------------- tools, table, main

def require_tools(codes, args):
    need = {"rubble": [], "liggghts": ["liggghts", "mpirun"], "yade": ["yade"]}
    problems = []
    for code in codes:
        if code == "rubble":
            if not (args.rubble.is_file() and os.access(args.rubble, os.X_OK)):
                problems.append(f"rubble: no executable at {args.rubble} (build it, or pass --rubble PATH)")
        for tool in need[code]:
            if shutil.which(tool) is None:
                problems.append(f"{code}: '{tool}' is not on PATH (scripts/install-deps.sh --peers installs it)")
    if not Path("/usr/bin/time").exists():
        problems.append("/usr/bin/time is missing (Debian package 'time'), needed for peak RSS")
    if problems:
        raise BenchError("missing codes — install them or leave them out with --codes:\n  " +
                         "\n  ".join(problems))


def summarise(runs, codes, ns, threads):
    rows = []
    for n in ns:
        for t in threads:
            by = {c: [r for r in runs if r["code"] == c and r["N"] == n and r["T"] == t and "pps" in r]
                  for c in codes}
            for c in codes:
                ok = by[c]
                row = dict(code=c, N=n, T=t, reps=len(ok), failed=sum(
                    1 for r in runs if r["code"] == c and r["N"] == n and r["T"] == t and "error" in r))
                if ok:
                    pps = [r["pps"] for r in ok]
                    med = statistics.median(pps)
                    row.update(steps=sorted({r["steps"] for r in ok}), median_pps=med,
                               min_pps=min(pps), max_pps=max(pps),
                               spread=(max(pps) - min(pps)) / med,
                               rss_bytes_per_particle=statistics.median(
                                   1024.0 * r["rss_kib"] / r["particles"] for r in ok))
                if c == "rubble" and ok:
                    for peer in ("liggghts", "yade"):
                        if peer in codes and by[peer]:
                            # each rep ran the codes back to back: pair them so drift cancels
                            mine = {r["rep"]: r["pps"] for r in ok}
                            pairs = [mine[r["rep"]] / r["pps"] for r in by[peer] if r["rep"] in mine]
                            if pairs:
                                row[f"ratio_{peer}"] = statistics.median(pairs)
                rows.append(row)
    return rows


def fmt_rate(x):
    return f"{x:.3g}" if x < 1e3 else f"{x / 1e6:.3f} M"


def table(rows, meta):
    out = [f"# rubble vs LIGGGHTS vs YADE — settled packing, particle-steps/s (loop only)", "",
           f"- {meta['date']}, {meta['machine']}; dt = {meta['dt']:g} s, skin = {meta['skin']:g} m, "
           f"{meta['reps']} interleaved repetitions per row; 1-min load average before a run "
           f"{meta['load'][0]:.2f} to {meta['load'][1]:.2f} (other work on the machine slows every code)",
           f"- packing: {meta['packing']}",
           "- spread = (max - min) / median over the repetitions; ratios = median over repetitions of "
           "rubble / peer, each pair run back to back",
           "- peak RSS = /usr/bin/time %M of the whole process (sum over MPI ranks for LIGGGHTS), "
           "per particle; includes each program's fixed start-up footprint", ""]
    if meta["yade_steps"] != meta["steps"]:
        out.insert(5, f"- YADE ran {meta['yade_steps']} steps, the others {meta['steps']}")
    out += ["| code | N | T | steps | median p-steps/s | spread | rubble/LIGGGHTS | rubble/YADE | "
            "peak RSS B/particle |", "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        if "median_pps" not in r:
            out.append(f"| {r['code']} | {r['N']} | {r['T']} | — | failed ({r['failed']}) | | | | |")
            continue
        ratio = lambda p: f"{r[f'ratio_{p}']:.2f}" if f"ratio_{p}" in r else "—"
        note = f" ({r['failed']} failed)" if r["failed"] else ""
        out.append(f"| {r['code']} | {r['N']} | {r['T']} | {'/'.join(map(str, r['steps']))} | "
                   f"{fmt_rate(r['median_pps'])}{note} | {100 * r['spread']:.0f} % | {ratio('liggghts')} | "
                   f"{ratio('yade')} | {r['rss_bytes_per_particle']:.0f} |")
    return "\n".join(out) + "\n"


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ints = lambda s: [int(v) for v in s.split(",") if v]
    ap.add_argument("--n", type=ints, default=[10000, 50000, 200000], help="particle counts (10000,50000,200000)")
    ap.add_argument("--threads", type=ints, default=[1, 2], help="threads / MPI ranks (1,2)")
    ap.add_argument("--reps", type=int, default=3, help="interleaved repetitions (3)")
    ap.add_argument("--steps", type=int, default=1000, help="timed steps for rubble and LIGGGHTS (1000)")
    ap.add_argument("--yade-steps", type=int, help="timed steps for YADE (default: --steps)")
    ap.add_argument("--dt", type=float, default=2.5e-5, help="time step, s, the same in every code (2.5e-5)")
    ap.add_argument("--rubble", type=Path, default=ROOT / "build/bin/rubble", help="rubble executable")
    ap.add_argument("--codes", default="rubble,liggghts,yade", help="codes to run (rubble,liggghts,yade)")
    ap.add_argument("--out", type=Path, default=ROOT / "results/peers.md", help="markdown table")
    ap.add_argument("--json", type=Path, help="raw numbers (default: --out with .json)")
    ap.add_argument("--work", type=Path, default=ROOT / "results/peers",
                    help="packing cache and run folders (results/peers)")
    ap.add_argument("--synthetic", action="store_true",
                    help="use a LIGGGHTS-settled jittered lattice instead of rubble's settle run")
    ap.add_argument("--settle-time", type=float,
                    help="synthetic settling time, s (default: 1.5 x the fall time of the lattice height)")
    ap.add_argument("--timeout", type=int, default=3600, help="limit per run, s (3600)")
    a = ap.parse_args(argv)
    a.codes = [c.strip() for c in a.codes.split(",") if c.strip()]
    bad = [c for c in a.codes if c not in CODES]
    if bad or not a.codes:
        ap.error(f"--codes: unknown {bad}; choose from {','.join(CODES)}")
    if not a.n or not a.threads or a.reps < 1 or a.steps < 1:
        ap.error("--n, --threads need values; --reps, --steps must be >= 1")
    a.yade_steps = a.yade_steps or a.steps
    a.rubble = a.rubble.resolve()
    a.work = a.work.resolve()
    a.json = (a.json or a.out.with_suffix(".json")).resolve()
    a.out = a.out.resolve()
    return a


def main(argv=None):
    args = parse_args(argv)
    k = scene_constants()
    require_tools(args.codes, args)
    if (os.cpu_count() or 1) < max(args.threads):
        log(f"warning: {max(args.threads)} threads on {os.cpu_count()} cores: oversubscribed")
    runs, packings = [], []
    stamp = time.strftime("%Y%m%d-%H%M%S")
    for n in args.n:
        csv_path, walls, count, source = (synthetic_packing if args.synthetic else rubble_packing)(args, n, k)
        packings.append(f"N={count}: {source}; box {walls['from']}")
        case_dir = args.work / "runs" / stamp / str(count)
        case_dir.mkdir(parents=True, exist_ok=True)
        data = case_dir / "packing.data"
        if "liggghts" in args.codes:
            write_liggghts_data(data, read_packing_csv(csv_path), walls, k)
        for t in args.threads:
            case = dict(k=k, csv=csv_path, walls=walls, data=data, T=t)
            for rep in range(args.reps):
                for code in args.codes:
                    rundir = case_dir / f"{code}-T{t}-rep{rep}"
                    rundir.mkdir(parents=True, exist_ok=True)
                    rec = dict(code=code, N=count, T=t, rep=rep, started=time.time(),
                               load_before=os.getloadavg()[0])
                    try:
                        rec.update(RUNNERS[code](args, case, rundir))
                        rec["rss_kib"], rec["rss_processes"] = peak_rss_kib(rundir / "rss")
                        log(f"{code:8s} N={count} T={t} rep {rep}: {rec['pps']:.4g} particle-steps/s "
                            f"({rec['steps']} steps in {rec['loop_seconds']:.2f} s), "
                            f"{1024 * rec['rss_kib'] / count:.0f} B/particle")
                    except BenchError as e:
                        rec["error"] = str(e)
                        log(f"{code} N={count} T={t} rep {rep} FAILED: {e}")
                    rec["seconds"] = time.time() - rec["started"]
                    runs.append(rec)
        data.unlink(missing_ok=True)  # the LIGGGHTS copy of the packing; the CSV stays in the cache
    rows = summarise(runs, args.codes, sorted({r["N"] for r in runs}), args.threads)
    meta = dict(date=time.strftime("%Y-%m-%d %H:%M"), machine=f"{platform.node()} {cpu_name()} "
                f"({os.cpu_count()} cores)", dt=args.dt, skin=k["skin"], reps=args.reps,
                steps=args.steps, yade_steps=args.yade_steps, packing="; ".join(packings),
                load=[min(r["load_before"] for r in runs), max(r["load_before"] for r in runs)],
                liggghts_mean_pair=mean_pair_constants(k) if "liggghts" in args.codes else None,
                command=shlex.join([sys.argv[0]] + (argv if argv is not None else sys.argv[1:])))
    md = table(rows, meta)
    for path, text in ((args.out, md), (args.json, json.dumps(dict(meta=meta, scene=k, rows=rows,
                                                                      runs=runs), indent=1))):
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(str(path) + ".tmp")
        tmp.write_text(text)
        tmp.replace(path)
    print(md)
    log(f"wrote {args.out} and {args.json}")
    return 1 if any("error" in r for r in runs) else 0


def cpu_name():
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


if __name__ == "__main__":
    try:
        sys.exit(main())
    except BenchError as e:
        print(f"run_peers: {e}", file=sys.stderr)
        sys.exit(2)
