#!/usr/bin/env python3
"""The docs do not rot: what README.md and docs/*.md show must exist in the built `rubble`.

usage: check_docs.py --rubble BUILD/bin/rubble --source SOURCE_DIR

Checks, and prints every failure as FILE:LINE: WHAT (exit 1 if any):
  commands  every `rubble VERB` in a code block or inline code names a subcommand, and every
            --option / -x written after it on that command line is in `rubble VERB --help`;
            an option shown alone (`--threads N`) is checked against the subcommand its section
            is about (a heading `rubble VERB`), else against every subcommand's options.
  keys      every scene key shown (`section.key` in inline code, `--set key=value`, the key
            column of the tables in docs/scenes.md) is a key the scene loader reads, as
            `rubble run SCENE --keys` lists it over the scenes in scenes/ (and the variants
            below); array indices are normalised (`fem.materials.3.fc` ~ `fem.materials.0.fc`).
  reverse   every key a scene reads is documented in docs/scenes.md.
  links     every relative markdown link points at a file that exists (and a heading there).
"""
import argparse
import pathlib
import re
import subprocess
import sys
import tempfile

# Scenes whose options make the loader read keys that the plain scene files do not reach.
VARIANTS = [
    ("scenes/flume.toml", ["flume.barrier=elastic"]),
    ("scenes/building_impact.toml", ["fem.meshes.0.material=stiff_elastic"]),
    ("scenes/building_gravity.toml",
     ['building.openings=[{wall="rear", storey=0, bay=0, offset=0.8, sill=0.0, width=0.9, height=2.1}]']),
    ("scenes/wave_bar.toml", ["particles.source=list", "particles.positions=[[0.5, 0.5, 0.5]]", "particles.radii=[0.01]"]),
    ("scenes/wave_bar.toml", ["particles.source=file", "particles.file={csv}"]),
]
FILE_SUFFIXES = (".h5", ".json", ".toml", ".csv", ".png", ".xdmf", ".md", ".py", ".cpp", ".hpp", ".sh", ".txt")
OPTION = re.compile(r"(?<![\w.=/:-])(--[a-z][a-z0-9_-]*|-[a-zA-Z](?![\w-]))")
# `rubble VERB` at the start of a line or span, or `.../rubble VERB` anywhere (build/bin/rubble).
COMMAND = re.compile(r"(?:^\s*(?:\S*/)?|(?<=[\s(])\S*/)rubble\s+(--?[a-z][a-z-]*|[a-z][a-z-]*)")
DOTTED = re.compile(r"^([a-z_][a-z0-9_]*(?:\.[A-Za-z0-9_*]+)+)\s*(?:=.*)?$")
SET_ARG = re.compile(r"--set\s+['\"]?([A-Za-z_][\w.*]*)\s*=")
BARE = re.compile(r"^[a-z_][a-z0-9_]*$")


class Report:
    def __init__(self):
        self.failures = []

    def fail(self, where, what):
        self.failures.append(f"{where}: {what}")


def normalise(key):
    return ".".join("N" if part.isdigit() else part for part in key.split("."))


# --- reading the markdown ----------------------------------------------------------------------

def markdown_files(source):
    return [source / "README.md"] + sorted((source / "docs").glob("*.md"))


def blocks_and_spans(path):
    """(code-block command lines, inline code spans, table rows, headings), each with its line number
    and the nearest heading above it."""
    lines = path.read_text(encoding="utf-8").splitlines()
    commands, spans, rows, headings = [], [], [], []
    heading = ""
    in_block = False
    for number, line in enumerate(lines, 1):
        if line.startswith("```"):
            in_block = not in_block
            continue
        if in_block:
            stripped = line.strip()
            # A command continues on the next line after a backslash, or on an indented line
            # that opens with an option or an optional [--option] (the synopses of docs/commands.md).
            if commands and commands[-1][3] and (commands[-1][0].endswith("\\") or
                                                 (line[:1].isspace() and stripped[:1] in "[-")):
                text, n, h, _ = commands[-1]
                commands[-1] = (text.rstrip("\\") + " " + stripped, n, h, True)
            else:
                commands.append((stripped, number, heading, bool(COMMAND.search(stripped))))
            continue
        if line.startswith("#"):
            heading = line.lstrip("#").strip()
            headings.append(heading)
        for span in re.findall(r"`([^`]+)`", line):
            spans.append((span.replace("\\|", "|"), number, heading, line))
        if line.startswith("|"):
            rows.append((line, number, heading))
    return [(t, n, h) for t, n, h, _ in commands], spans, rows, headings


def command_segments(text):
    """(verb, the text after it) for every `rubble VERB` in a command line, up to a comment,
    a pipe, a redirect or the next command."""
    out = []
    for m in COMMAND.finditer(text):
        rest = text[m.end():]
        rest = re.split(r"\s#|\s\|\s|\s&&|;|\s>|\s2>", rest)[0]
        out.append((m.group(1), rest))
    return out


def section_verb(heading):
    m = re.search(r"rubble\s+([a-z][a-z-]*)", heading)
    return m.group(1) if m else None


def slug(heading):
    text = heading.strip().lower().replace("`", "")
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


# --- asking rubble -----------------------------------------------------------------------------

def run(args, cwd):
    r = subprocess.run(args, cwd=cwd, capture_output=True, text=True, timeout=300)
    return r.returncode, r.stdout, r.stderr


def help_options(rubble, verb, cwd):
    code, out, err = run([rubble] + ([verb] if verb else []) + ["--help"], cwd)
    if code != 0:
        return None
    options = set()
    for line in out.splitlines():
        stripped = line.strip()
        if stripped.startswith("-"):
            for name in stripped.split()[0].split(","):
                if name.startswith("-"):
                    options.add(name)
    return options


def subcommands(rubble, cwd):
    code, out, _ = run([rubble, "--help"], cwd)
    verbs, in_list = set(), False
    for line in out.splitlines():
        if line.strip().upper().startswith("SUBCOMMANDS"):
            in_list = True
            continue
        if in_list and line.startswith("  ") and line.strip():
            verbs.add(line.split()[0])
        elif in_list and line.strip() and not line.startswith(" "):
            in_list = False
    return verbs


def scene_keys(rubble, source, report):
    keys = {}
    cases = [(str(p.relative_to(source)), []) for p in sorted((source / "scenes").glob("*.toml"))] + VARIANTS
    tmp = tempfile.TemporaryDirectory()
    csv = pathlib.Path(tmp.name) / "particles.csv"  # for particles.source = "file"
    csv.write_text("x,y,z,r\n0.5,0.5,0.5,0.01\n")
    for scene, overrides in cases:
        args = [rubble, "run", scene, "--keys"]
        for o in overrides:
            args += ["--set", o.replace("{csv}", str(csv))]
        code, out, err = run(args, source)
        if code != 0:
            report.fail(scene, f"rubble run {scene} --keys exited {code}: {err.strip()}")
            continue
        for line in out.splitlines():
            key, _, value = line.partition(" = ")
            keys.setdefault(normalise(key), (scene, value))
    return keys


# --- the checks --------------------------------------------------------------------------------

def check_commands(source, rubble, report):
    verbs = subcommands(rubble, source)
    if not verbs:
        report.fail("rubble --help", "lists no subcommands")
        return
    options = {v: help_options(rubble, v, source) or set() for v in verbs}
    options[None] = help_options(rubble, None, source) or set()
    every = set().union(*options.values())
    for path in markdown_files(source):
        name = path.relative_to(source)
        commands, spans, _, _ = blocks_and_spans(path)
        lines = [(t, n, h) for t, n, h in commands] + [(s, n, h) for s, n, h, _ in spans]
        for text, number, heading in lines:
            segments = command_segments(text)
            for verb, rest in segments:
                where = f"{name}:{number}"
                if verb.startswith("-"):
                    if verb not in options[None]:
                        report.fail(where, f"`rubble {verb}`: no such option of rubble")
                    continue
                if verb not in verbs:
                    report.fail(where, f"`rubble {verb}`: no such subcommand (rubble has {', '.join(sorted(verbs))})")
                    continue
                for option in OPTION.findall(rest):
                    if option not in options[verb]:
                        report.fail(where, f"`rubble {verb} ... {option}`: not an option of rubble {verb}")
            if not segments and text.startswith("-") and OPTION.match(text):
                option = OPTION.match(text).group(1)
                verb = section_verb(heading)
                known = verb in verbs
                if option not in (options[verb] if known else every):
                    report.fail(f"{name}:{number}", f"`{text}`: {option} is not an option of "
                                + (f"rubble {verb}" if known else "any rubble subcommand"))


def documented_keys(source):
    """[(key, file:line)] of every scene key the docs show, and the documented set docs/scenes.md
    gives for the reverse check (keys, plus (prefix, leaf) mentions in its tables' rows)."""
    shown, scenes_doc, scenes_wild = [], set(), set()
    for path in markdown_files(source):
        name = path.relative_to(source)
        commands, spans, rows, _ = blocks_and_spans(path)
        for text, number, _ in commands + [(s, n, h) for s, n, h, _ in spans]:
            for key in SET_ARG.findall(text):
                if "." in key:
                    shown.append((key, f"{name}:{number}"))
        for span, number, _, _ in spans:
            m = DOTTED.match(span.strip())
            if m and not m.group(1).endswith(FILE_SUFFIXES):
                shown.append((m.group(1), f"{name}:{number}"))
        if path.name != "scenes.md":
            continue
        for span, number, _, _ in spans:
            m = DOTTED.match(span.strip())
            if m:
                scenes_doc.add(normalise(m.group(1)))
        header, last = None, -1
        for row, number, _ in rows:
            cells = [c.strip() for c in re.split(r"(?<!\\)\|", row)[1:-1]]
            if number != last + 1:
                header, last = cells, number  # a table's first row
                continue
            last = number
            if set("".join(cells)) <= set("-: ") or header[:2] != ["key", "default"]:
                continue  # the separator row, or a table that is not one of scene keys
            prefix = ""
            for span in re.findall(r"`([^`]+)`", cells[0]):
                span = span.strip()
                table = re.match(r"^\[\[([\w.]+)\]\]$", span)
                dotted = DOTTED.match(span)
                if table:
                    prefix = table.group(1) + ".N"
                    scenes_doc.add(prefix)
                elif dotted and dotted.group(1).endswith(".*"):
                    scenes_wild.add((prefix, dotted.group(1)[:-2]))
                elif dotted:
                    shown.append((dotted.group(1), f"{name}:{number}"))
                    scenes_doc.add(normalise(dotted.group(1)))
                    prefix = dotted.group(1).rsplit(".", 1)[0]
                elif BARE.match(span):
                    full = f"{prefix}.{span}" if prefix else span
                    shown.append((full, f"{name}:{number}"))
                    scenes_doc.add(normalise(full))
            # Keys named in the row's other cells (the material types' keys, a wall type's keys).
            for cell in cells[1:]:
                for span in re.findall(r"`([^`]+)`", cell):
                    if BARE.match(span.strip()) and prefix:
                        scenes_doc.add(normalise(f"{prefix}.{span.strip()}"))
    return shown, scenes_doc, scenes_wild


def check_keys(source, rubble, report):
    real = scene_keys(rubble, source, report)
    if not real:
        return
    prefixes = set()
    for key in real:
        parts = key.split(".")
        prefixes.update(".".join(parts[:k]) for k in range(1, len(parts)))
    sections = {key.split(".")[0] for key in real if "." in key}
    shown, scenes_doc, scenes_wild = documented_keys(source)
    for key, where in shown:
        if "*" in key or any(c.isupper() for c in key):
            continue  # a pattern (`contact.*`) or a placeholder (`building.KEY`)
        if "." in key and key.split(".")[0] not in sections:
            continue  # not a scene key (`summary.json`-like names are filtered before)
        n = normalise(key)
        if n not in real and n not in prefixes:
            report.fail(where, f"scene key `{key}` is not read by the scene loader (rubble run SCENE --keys)")
    for key, (scene, _) in sorted(real.items()):
        if key in scenes_doc:
            continue
        if any(key.startswith(p + ".") and f"{s}.{key[len(p) + 1:]}" in scenes_doc for p, s in scenes_wild):
            continue
        report.fail("docs/scenes.md", f"scene key `{key}` (read for {scene}) is not documented")


def check_links(source, report):
    for path in markdown_files(source):
        name = path.relative_to(source)
        text = path.read_text(encoding="utf-8")
        for number, line in enumerate(text.splitlines(), 1):
            for target in re.findall(r"\]\(([^)\s]+)\)", line):
                if re.match(r"^[a-z]+:", target):
                    continue
                file, _, anchor = target.partition("#")
                linked = (path.parent / file).resolve() if file else path
                if not linked.exists():
                    report.fail(f"{name}:{number}", f"link to {target}: no such file")
                    continue
                if anchor and linked.suffix == ".md":
                    _, _, _, headings = blocks_and_spans(linked)
                    if anchor not in {slug(h) for h in headings}:
                        report.fail(f"{name}:{number}", f"link to {target}: no such heading in {linked.name}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rubble", required=True, help="the built rubble executable")
    parser.add_argument("--source", required=True, help="the source tree (README.md, docs/, scenes/)")
    a = parser.parse_args()
    source = pathlib.Path(a.source).resolve()
    rubble = str(pathlib.Path(a.rubble).resolve())
    report = Report()
    check_commands(source, rubble, report)
    check_keys(source, rubble, report)
    check_links(source, report)
    for failure in report.failures:
        print(failure)
    files = len(markdown_files(source))
    print(f"check_docs: {files} files, {len(report.failures)} problems")
    return 1 if report.failures else 0


if __name__ == "__main__":
    sys.exit(main())
