"""ParaView's own readers on rubble's fields.xdmf (ctest label "paraview").

Started by any Python, it runs itself again under pvpython (--pvpython, else the one on PATH) and
reports itself skipped (exit 77) when there is none.

1. The probe file (rubble_fields_probe: every component distinct and known) through the reader
   ParaView picks for .xdmf (Xdmf3ReaderS) and the legacy XDMF reader: each stress component sits
   where its (row, column) says, vectors keep x y z, and the particle forces, contacts, walls and
   eroded elements arrive with their cell and point counts.
2. Real runs of `rubble run` (a packing in walls with every extra on; the wave bar with the eroded
   elements asked for): every snapshot loads, with the counts and values of fields.h5.
Exit 0: passed; 1: a check failed (each printed); 77: skipped (no pvpython).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

CHILD = "RUBBLE_PARAVIEW_CHECK_UNDER_PVPYTHON"


def under_pvpython():
    """Runs this script again under pvpython unless it already is; exits 77 without one."""
    if os.environ.get(CHILD):
        return
    given = next((a.split("=", 1)[1] for a in sys.argv[1:] if a.startswith("--pvpython=")), "")
    pvpython = given if given and os.access(given, os.X_OK) else shutil.which("pvpython")
    if not pvpython:
        print("SKIPPED: pvpython not found; scripts/install-deps.sh --paraview installs ParaView (then re-run cmake)")
        sys.exit(77)
    os.environ[CHILD] = "1"
    sys.stdout.flush()
    os.execv(pvpython, [pvpython, "--force-offscreen-rendering", os.path.abspath(__file__), *sys.argv[1:]])


under_pvpython()
from paraview import simple, servermanager  # noqa: E402 (after the hand-over to pvpython)
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet  # noqa: E402
import numpy as np  # noqa: E402

failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)
    return condition


def grid_names(xdmf):
    """Per step of the temporal collection, the names of its grids in file order."""
    temporal = ElementTree.parse(xdmf).getroot().find("Domain").find("Grid")
    return [[g.get("Name") for g in step.findall("Grid")] or [step.get("Name")] for step in temporal.findall("Grid")]


def leaves(data, names, prefix=""):
    """{block name: dataset} of the leaves of a (nested) composite dataset. Xdmf3ReaderS makes the
    grids of a step unnamed pieces of one vtkMultiPieceDataSet: they are named from `names` (the
    step's grids in file order)."""
    found = {}
    if data is None:
        return found
    if data.IsA("vtkMultiPieceDataSet"):
        for k in range(data.GetNumberOfPieces()):
            found[names[k] if k < len(names) else f"piece {k}"] = data.GetPiece(k)
        return found
    if not data.IsA("vtkMultiBlockDataSet"):
        found[prefix or names[0]] = data
        return found
    for b in range(data.GetNumberOfBlocks()):
        meta = data.GetMetaData(b) if data.HasMetaData(b) else None
        name = meta.Get(vtkCompositeDataSet.NAME()) if meta and meta.Has(vtkCompositeDataSet.NAME()) else ""
        found.update(leaves(data.GetBlock(b), names, name))
    return found


def array(dataset, centre, name):
    data = dataset.GetPointData() if centre == "point" else dataset.GetCellData()
    a = data.GetArray(name)
    return None if a is None else vtk_to_numpy(a).reshape(a.GetNumberOfTuples(), -1)


def cell_points(dataset):
    return [[dataset.GetCell(c).GetPointId(k) for k in range(dataset.GetCell(c).GetNumberOfPoints())]
            for c in range(dataset.GetNumberOfCells())]


def open_reader(kind, path):
    if kind == "default":
        reader = simple.OpenDataFile(path)
    elif kind == "XDMFReader":
        reader = simple.XDMFReader(FileNames=[path])
    else:
        reader = getattr(simple, kind)(FileName=[path])
    return reader


def fetch(reader, names, time=None):
    """The reader's output blocks, at `time` when given (ForceTime: Fetch alone takes the scene's
    time); `names`: the step's grid names."""
    if time is None:
        return leaves(servermanager.Fetch(reader), names)
    at = simple.ForceTime(Input=reader, ForcedTime=time, IgnorePipelineTime=1)
    blocks = leaves(servermanager.Fetch(at), names)
    simple.Delete(at)
    return blocks


def full_tensor(s):
    """3 x 3 of rubble's stress row xx yy zz xy yz zx."""
    xx, yy, zz, xy, yz, zx = s
    return np.array([[xx, xy, zx], [xy, yy, yz], [zx, yz, zz]])


def check_stress(reader_name, hexahedra, stress_of_element, label):
    """Every cell's stress in ParaView against the true tensor of its element, component by component."""
    stress = array(hexahedra, "cell", "stress")
    ids = array(hexahedra, "cell", "element_id")
    if not check(stress is not None and ids is not None, f"{label} [{reader_name}]: stress and element_id arrive"):
        return
    check(stress.shape[1] == 9, f"{label} [{reader_name}]: stress has 9 components (got {stress.shape[1]})")
    if stress.shape[1] != 9:
        return
    wrong = [(int(e), k) for row, e in zip(stress, ids[:, 0]) for k in range(9)
             if row[k] != full_tensor(stress_of_element(int(e)))[k // 3, k % 3]]
    check(not wrong, f"{label} [{reader_name}]: stress component k is sigma[k // 3][k % 3] in every cell"
                     + (f" (wrong at (element, k) {wrong[:6]})" if wrong else ""))


def probe_checks(probe, work):
    folder = os.path.join(work, "probe")
    shutil.rmtree(folder, ignore_errors=True)
    subprocess.run([probe, folder], check=True)
    xdmf = os.path.join(folder, "fields.xdmf")
    picked = open_reader("default", xdmf)
    print(f"ParaView opens .xdmf with {picked.GetXMLName()}")
    simple.Delete(picked)
    expected_stress = lambda e: [10.0 * e + k for k in range(1, 7)]
    names = grid_names(xdmf)[0]
    for kind in ("Xdmf3ReaderS", "Xdmf3ReaderT", "XDMFReader"):
        reader = open_reader(kind, xdmf)
        blocks = fetch(reader, names)
        check(set(blocks) >= {"particles", "contacts", "floor", "roof", "hexahedra", "eroded"},
              f"probe [{kind}]: blocks {sorted(blocks)}")
        if "particles" in blocks:
            p = blocks["particles"]
            check(p.GetNumberOfPoints() == 3 and p.GetNumberOfCells() == 3, f"probe [{kind}]: 3 particles, a vertex each")
            for name, offset in (("velocity", 0), ("angular_velocity", 100), ("force", 200), ("torque", 300)):
                values = array(p, "point", name)
                expected = np.array([[10 * q + c + 1 + offset for c in range(3)] for q in range(3)], float)
                check(values is not None and values.shape == (3, 3) and np.array_equal(values, expected),
                      f"probe [{kind}]: particle {name} x y z in place")
        if "contacts" in blocks:
            c = blocks["contacts"]
            check(c.GetNumberOfCells() == 2 and c.GetNumberOfPoints() == 3, f"probe [{kind}]: 2 contacts on the 3 centres")
            check(cell_points(c) == [[0, 1], [1, 2]], f"probe [{kind}]: contact lines join the pairs' centres")
            force = array(c, "cell", "normal_force")
            check(force is not None and list(force[:, 0]) == [7.5, 8.5], f"probe [{kind}]: contact normal_force per line")
        for wall, cells, points in (("floor", 2, 4), ("roof", 1, 3)):
            if wall in blocks:
                check(blocks[wall].GetNumberOfCells() == cells and blocks[wall].GetNumberOfPoints() == points,
                      f"probe [{kind}]: wall {wall} has {cells} triangles on {points} points")
        if "hexahedra" in blocks:
            h = blocks["hexahedra"]
            check(h.GetNumberOfCells() == 2, f"probe [{kind}]: 2 alive hexahedra")
            labels = reader.GetCellDataInformation().GetArray("stress")
            if labels is not None:
                print(f"probe [{kind}]: stress component labels "
                      f"{[labels.GetComponentName(k) for k in range(labels.GetNumberOfComponents())]}")
            check_stress(kind, h, expected_stress, "probe")
            velocity = array(h, "point", "velocity")
            displacement = array(h, "point", "displacement")
            n = np.arange(16)[:, None]
            check(velocity is not None and np.allclose(velocity, n + np.array([0.1, 0.2, 0.3]), rtol=0, atol=1e-12),
                  f"probe [{kind}]: node velocity x y z in place")
            check(displacement is not None and np.allclose(displacement, n * np.array([0.01, 0.02, 0.03]), rtol=0, atol=1e-12),
                  f"probe [{kind}]: node displacement x y z in place")
        if "eroded" in blocks:
            e = blocks["eroded"]
            check(e.GetNumberOfCells() == 1, f"probe [{kind}]: 1 eroded element")
            check(list(array(e, "cell", "element_id")[:, 0]) == [2] and list(array(e, "cell", "damage")[:, 0]) == [1.0],
                  f"probe [{kind}]: the eroded grid holds element 2 with its damage")
        simple.Delete(reader)


PACKING = """
name = "paraview_check"
[simulation]
end_time = 0.25
output_interval = 0.01
[output]
fields_interval = 0.05
particle_forces = true
contact_network = true
wall_meshes = true
[particles]
count = 150
d_min = 0.010
d_max = 0.020
density = 2800.0
region = "auto"
solid_fraction = 0.3
[contact]
friction = 0.5
damping_normal = 0.3
[[walls]]
name = "container"
type = "box"
fit_particles = true
open_top = true
[[walls]]
name = "ground"
type = "plane"
point = [0.0, 0.0, -0.05]
normal = [0.0, 0.0, 1.0]
[[walls]]
name = "post"
type = "solid_box"
min = [1.0, 1.0, 0.0]
max = [1.1, 1.2, 0.3]
[[walls]]
name = "chute"
type = "mesh"
vertices = [[2.0, 0.0, 0.0], [3.0, 0.0, 0.0], [3.0, 1.0, 0.5], [2.0, 1.0, 0.5]]
triangles = [[0, 1, 2], [0, 2, 3]]
"""


def run_rubble(rubble, folder, args):
    shutil.rmtree(os.path.join(folder, "run"), ignore_errors=True)
    done = subprocess.run([rubble, "run", *args, "--out", os.path.join(folder, "run"), "--quiet"],
                          capture_output=True, text=True)
    ok = check(done.returncode == 0, f"rubble run {' '.join(args)} exits 0" + (f": {done.stderr.strip()}" if done.returncode else ""))
    return os.path.join(folder, "run") if ok else None


def snapshots_of(h5):
    return sorted(name for name in h5 if name.startswith("snapshot_"))


def run_checks(rubble, source, work):
    try:
        import h5py
    except ImportError:
        check(False, "h5py imports in pvpython (python3-h5py), for the run checks")
        return
    # A packing in a container, beside a ground plane, a solid post and a mesh chute, every extra on.
    folder = os.path.join(work, "packing")
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    scene = os.path.join(folder, "scene.toml")
    with open(scene, "w") as f:
        f.write(PACKING)
    run = run_rubble(rubble, folder, [scene])
    if run is None:
        return
    with open(os.path.join(run, "summary.json")) as f:
        particles = json.load(f)["particles"]
    xdmf = os.path.join(run, "fields.xdmf")
    reader = open_reader("default", xdmf)
    times = list(reader.TimestepValues)
    with h5py.File(os.path.join(run, "fields.h5"), "r") as h5:
        groups = snapshots_of(h5)
        check(len(times) == len(groups) > 1, f"packing: ParaView sees {len(times)} steps, fields.h5 has {len(groups)}")
        touching = 0
        for time, group, names in zip(times, groups, grid_names(xdmf)):
            g = h5[group]
            blocks = fetch(reader, names, time)
            label = f"packing t = {time:g}"
            p = blocks.get("particles")
            if not check(p is not None and p.GetNumberOfPoints() == p.GetNumberOfCells() == particles,
                         f"{label}: {particles} particles, a vertex each"):
                continue
            check(np.array_equal(array(p, "point", "force"), g["force"][()]), f"{label}: particle force as in fields.h5")
            check(np.array_equal(array(p, "point", "torque"), g["torque"][()]), f"{label}: particle torque as in fields.h5")
            pairs = g["contacts"].shape[0]
            touching += pairs
            c = blocks.get("contacts")
            if pairs == 0:
                check(c is None, f"{label}: no contacts, no contact grid")
            elif check(c is not None and c.GetNumberOfCells() == pairs, f"{label}: {pairs} contact lines"):
                check(np.array_equal(np.array(cell_points(c)), g["contacts"][()]), f"{label}: contact lines join the pairs")
                check(np.array_equal(array(c, "cell", "normal_force")[:, 0], g["contact_normal_force"][()]),
                      f"{label}: contact normal_force as in fields.h5")
            walls = {g["walls"][k].attrs["name"].decode(): g["walls"][k] for k in g["walls"]}
            for name, expected_triangles in (("container", 10), ("ground", 2), ("post", 12), ("chute", 2)):
                w = blocks.get(name)
                check(w is not None and w.GetNumberOfCells() == expected_triangles == walls[name]["triangles"].shape[0]
                      and w.GetNumberOfPoints() == walls[name]["vertices"].shape[0],
                      f"{label}: wall {name}, {expected_triangles} triangles")
        check(touching > 0, "packing: some snapshot has contacts (the check saw a contact grid)")
    simple.Delete(reader)

    # The wave bar: real stresses through ParaView against fields.h5's own, element by element.
    folder = os.path.join(work, "wave_bar")
    os.makedirs(folder, exist_ok=True)
    run = run_rubble(rubble, folder, [os.path.join(source, "scenes", "wave_bar.toml"), "--set", "simulation.end_time=6e-5",
                                      "--set", "output.fields_interval=3e-5", "--set", "output.eroded_elements=true"])
    if run is None:
        return
    xdmf = os.path.join(run, "fields.xdmf")
    reader = open_reader("default", xdmf)
    with h5py.File(os.path.join(run, "fields.h5"), "r") as h5:
        for time, group, names in zip(reader.TimestepValues, snapshots_of(h5), grid_names(xdmf)):
            mesh = h5[group]["mesh"]
            blocks = fetch(reader, names, time)
            h = blocks.get("hexahedra")
            label = f"wave_bar t = {time:g}"
            if check(h is not None and h.GetNumberOfCells() == int(mesh["alive"][()].sum()), f"{label}: the alive elements"):
                stress = mesh["stress"][()]
                check_stress("Xdmf3ReaderS", h, lambda e: stress[e], label)
                check(np.array_equal(array(h, "point", "velocity"), mesh["velocity"][()]), f"{label}: node velocity as in fields.h5")
            check(mesh["eroded"].shape == mesh["alive"].shape and "eroded" not in blocks,
                  f"{label}: eroded flags written, no eroded grid while nothing eroded")
    simple.Delete(reader)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--probe", required=True, help="the rubble_fields_probe executable")
    parser.add_argument("--rubble", required=True, help="the rubble executable")
    parser.add_argument("--source", required=True, help="rubble's source folder (scenes/)")
    parser.add_argument("--work", required=True, help="a scratch folder")
    parser.add_argument("--pvpython", default="", help="--pvpython=PATH: pvpython to run under (default: the one on PATH)")
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    probe_checks(args.probe, args.work)
    run_checks(args.rubble, args.source, args.work)
    print(f"{len(failures)} check(s) failed" if failures else "all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
