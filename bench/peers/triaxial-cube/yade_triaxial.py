# The peer triaxial test in YADE (docs/performance.md, "The triaxial test against YADE"): the
# spheres of grainlab's prepared cube, in six frictionless walls, consolidated at 100 kPa by
# YADE's TriaxialStressController and sheared drained at 1 /s to 15 %, as triaxial.toml does in
# grainlab: friction 0.5, local damping 0.7, the step 0.8 of the critical one. YADE's y is
# grainlab's z (vertical). It prints one JSON line.
#   yade -n -x -j 2 bench/peers/triaxial-cube/yade_triaxial.py specimens/peer-cube/particles.csv
import csv
import json
import math
import sys
import time

from yade import O, utils
from yade.wrapper import (Bo1_Box_Aabb, Bo1_Sphere_Aabb, ForceResetter, FrictMat,
                          GlobalStiffnessTimeStepper, InsertionSortCollider, InteractionLoop,
                          Ig2_Box_Sphere_ScGeom, Ig2_Sphere_Sphere_ScGeom,
                          Ip2_FrictMat_FrictMat_FrictPhys, Law2_ScGeom_FrictPhys_CundallStrack,
                          NewtonIntegrator, PyRunner, TriaxialStressController)
from yade.minieigenHP import Vector3

particles = sys.argv[1] if len(sys.argv) > 1 else "specimens/peer-cube/particles.csv"
E_STAR, KRATIO, DENSITY, FRICTION = 100e6, 1.5, 2650.0, 0.5
SIGMA3, RATE, FINAL, DAMPING, UNBALANCED, TOLERANCE = 1e5, 1.0, 0.15, 0.7, 1e-3, 0.005

# Stiffness: grainlab's k_n = π r_min² E*/(r1 + r2) and YADE's 2 E r1 r2/(r1 + r2) agree for
# equal spheres with E = π E*/2; against a wall YADE's k_n tends to 2 E r, grainlab's π E* r,
# as the wall's modulus grows. YADE's `poisson` is k_s/k_n.
grain = FrictMat(young=math.pi * E_STAR / 2, poisson=1 / KRATIO, density=DENSITY,
                 frictionAngle=math.atan(FRICTION))
wall = FrictMat(young=1e3 * math.pi * E_STAR / 2, poisson=1 / KRATIO, density=0,
                frictionAngle=0)
O.materials.append(grain)
O.materials.append(wall)

spheres = []
with open(particles) as f:
    for row in csv.DictReader(f):
        spheres.append(((float(row["x"]), float(row["z"]), float(row["y"])), float(row["radius"])))
lo = [min(c[k] - r for c, r in spheres) for k in range(3)]
hi = [max(c[k] + r for c, r in spheres) for k in range(3)]
O.bodies.append(utils.aabbWalls([Vector3(*lo), Vector3(*hi)], thickness=0, material=wall))
O.bodies.append([utils.sphere(c, r, material=grain) for c, r in spheres])

triax = TriaxialStressController(thickness=0, stressMask=7, internalCompaction=False,
                                 goal1=-SIGMA3, goal2=-SIGMA3, goal3=-SIGMA3)
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()],
                    [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
    GlobalStiffnessTimeStepper(active=1, timeStepUpdateInterval=100,
                               timestepSafetyCoefficient=0.8),
    triax,
    NewtonIntegrator(damping=DAMPING),
    PyRunner(iterPeriod=100, command="check()"),
]

state = {"stage": "consolidation", "peak_q": 0.0}


def stresses():
    """σ1 (vertical), σ3 (the mean of the lateral walls) [Pa], compression positive."""
    s1 = abs(triax.stress(triax.wall_top_id)[1])
    s3 = 0.5 * (abs(triax.stress(triax.wall_right_id)[0]) + abs(triax.stress(triax.wall_front_id)[2]))
    return s1, s3


def height():
    return O.bodies[triax.wall_top_id].state.pos[1] - O.bodies[triax.wall_bottom_id].state.pos[1]


def check():
    if state["stage"] == "consolidation":
        walls = [abs(triax.stress(i)[k]) for i, k in ((triax.wall_top_id, 1), (triax.wall_bottom_id, 1),
                                                      (triax.wall_left_id, 0), (triax.wall_right_id, 0),
                                                      (triax.wall_back_id, 2), (triax.wall_front_id, 2))]
        error = max(abs(s / SIGMA3 - 1) for s in walls)
        if utils.unbalancedForce() < UNBALANCED and error < TOLERANCE:
            state.update(stage="shear", consolidation_steps=O.iter, h0=height(),
                         consolidated_at=time.time())
            triax.stressMask = 5  # x and z held at σ3, y strain-controlled
            triax.goal2 = -RATE
        return
    s1, s3 = stresses()
    state["peak_q"] = max(state["peak_q"], s1 - s3)
    if (state["h0"] - height()) / state["h0"] >= FINAL:
        state["q_end"] = s1 - s3
        O.pause()


start = time.time()
O.run()
O.wait()
end = time.time()
print(json.dumps({
    "code": "yade", "particles": len(spheres), "threads": O.numThreads,
    "consolidation_steps": state["consolidation_steps"],
    "shear_steps": O.iter - state["consolidation_steps"], "time_step_s": O.dt,
    "consolidation_s": round(state["consolidated_at"] - start, 2),
    "shear_s": round(end - state["consolidated_at"], 2), "wall_s": round(end - start, 2),
    "peak_q_Pa": state["peak_q"], "q_end_Pa": state["q_end"]}))
