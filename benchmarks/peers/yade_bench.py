# YADE 2023.02a script for the peer benchmark: the rubble packing scene (ViscElMat linear spring-dashpot,
# DES stiffness rule, Coulomb friction, open-top box of walls), timed over O.run(steps, True) alone.
# Usage (run_peers.py does this): yade -j T -n -x yade_bench.py CONFIG.json; mapping in README.md.
import csv
import json
import math
import sys
import time

from yade import O, Vector3
from yade.utils import sphere, wall, kineticEnergy
from yade.wrapper import (ForceResetter, InsertionSortCollider, Bo1_Sphere_Aabb, Bo1_Wall_Aabb,
                          InteractionLoop, Ig2_Sphere_Sphere_ScGeom, Ig2_Wall_Sphere_ScGeom,
                          Ip2_ViscElMat_ViscElMat_ViscElPhys, Law2_ScGeom_ViscElPhys_Basic,
                          NewtonIntegrator, ViscElMat)

cfg = json.load(open(sys.argv[1]))
bulk = cfg["young"] / (3.0 * (1.0 - 2.0 * cfg["poisson"]))
# ViscElMat builds k_n = 2 E r1 r2 / (r1 + r2); the DES rule is NormK K r1 r2 / (r1 + r2).
yade_young = 0.5 * cfg["norm_k"] * bulk


def material(en):
    return ViscElMat(young=yade_young, poisson=cfg["shear_k"], density=cfg["density"],
                     frictionAngle=math.atan(cfg["friction"]), en=en, et=en)


def engines(verlet):
    return [ForceResetter(),
            InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()], verletDist=verlet,
                                  targetInterv=0),
            InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()],
                            [Ip2_ViscElMat_ViscElMat_ViscElPhys()],
                            [Law2_ScGeom_ViscElPhys_Basic()]),
            NewtonIntegrator(damping=0.0, gravity=tuple(cfg["gravity"]))]


def damping_ratio_of(en):
    """The ratio c_n / (2 sqrt(m* k_n)) YADE derives from a restitution en (it solves Schwager &
    Poschel 2007 per contact); measured on one overlapping pair."""
    O.reset()
    m = O.materials.append(material(en))
    O.bodies.append(sphere((0, 0, 0), 0.0075, material=m))
    O.bodies.append(sphere((0, 0, 0.0149), 0.0075, material=m))
    O.engines = engines(0.0)
    O.dt = 1e-7
    O.run(1, True)
    phys = list(O.interactions)[0].phys
    mstar = 0.5 * O.bodies[0].state.mass
    return phys.cn / (2.0 * math.sqrt(mstar * phys.kn))


# en such that YADE's per-contact c_n equals 2 eta sqrt(m* k_n) (eta decreases with en)
lo, hi = 1e-3, 0.999
for _ in range(40):
    mid = 0.5 * (lo + hi)
    if damping_ratio_of(mid) > cfg["damping_normal"]:
        lo = mid
    else:
        hi = mid
en = 0.5 * (lo + hi)
eta_check = damping_ratio_of(en)

O.reset()
mat = O.materials.append(material(en))
lo_c, hi_c = cfg["walls"]["min"], cfg["walls"]["max"]
O.bodies.append([wall(lo_c[2], axis=2, material=mat),
                 wall(lo_c[0], axis=0, material=mat), wall(hi_c[0], axis=0, material=mat),
                 wall(lo_c[1], axis=1, material=mat), wall(hi_c[1], axis=1, material=mat)])
spheres = []
with open(cfg["csv"]) as f:
    for row in csv.DictReader(f):
        b = sphere((float(row["x"]), float(row["y"]), float(row["z"])), float(row["r"]), material=mat)
        b.state.vel = Vector3(float(row["vx"]), float(row["vy"]), float(row["vz"]))
        b.state.angVel = Vector3(float(row["wx"]), float(row["wy"]), float(row["wz"]))
        spheres.append(b)
O.bodies.append(spheres)
# YADE enlarges each bound by verletDist on every side: pairs closer than 2*verletDist are kept and
# the collider reruns once a body moved ~verletDist, the meaning of a Verlet skin of 2*verletDist;
# targetInterv=0 keeps that fixed (YADE's default shrinks each bound to the motion it has seen).
O.engines = engines(0.5 * cfg["skin"])
O.dt = cfg["dt"]

O.run(1, True)  # first collider sort and contact creation: setup, not timed
start = time.perf_counter()
O.run(cfg["steps"], True)
loop = time.perf_counter() - start

n = len(spheres)
result = {"code": "yade", "particles": n, "steps": cfg["steps"], "threads": O.numThreads,
          "loop_seconds": loop, "particle_steps_per_second": n * cfg["steps"] / loop,
          "contacts": O.interactions.countReal(), "kinetic_energy": kineticEnergy(),
          "en": en, "damping_ratio_check": eta_check, "young_yade": yade_young}
with open(cfg["out"], "w") as f:
    json.dump(result, f, indent=1)
print("yade_bench:", json.dumps(result))
sys.exit(0)
