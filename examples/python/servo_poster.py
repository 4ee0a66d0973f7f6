#!/usr/bin/env python3
"""The free camera servoes to the poster's reference view from a look-at start (the siftvs Python module).
Run from the build tree: PYTHONPATH=build/release/python python3 examples/python/servo_poster.py"""
import numpy as np

import siftvs

sim = siftvs.sim.Simulation("poster")                      # MuJoCo scene, 640x480, reference view taken
start = sim.look_at_starts(1, seed=1)[0]                   # ViT-VS's look-at protocol, first start
sim.move_to_start(start)
controller = siftvs.make_controller("decoupled:full", dof=6, desired_depth=sim.desired_depth)
loop = siftvs.ServoLoop(sim.observer, controller, sim.robot, max_iterations=200)
outcome = loop.run()
error = sim.ground_truth()                                 # the simulator's truth: scoring only
print(f"start {np.round(start, 1)} (mm, deg): {outcome.reason} after {outcome.iterations} iterations, "
      f"{1e3 * np.linalg.norm(error[:3, 3]):.3f} mm from the goal")
