#!/usr/bin/env python3
"""The same servo with the camera and the arm written in Python, as a user's own would be: the observer
grabs an image (here rendered by the simulator at the arm's pose) and matches it with siftvs.SiftMatcher;
the arm integrates each twist. Run: PYTHONPATH=build/release/python python3 examples/python/python_camera_and_arm.py"""
import numpy as np

import siftvs


class Arm(siftvs.Robot):
    """A free-flying camera: wMc moved by each twist for one period."""

    def __init__(self, wMc):
        super().__init__()
        self.wMc = wMc

    def apply_twist(self, twist, period):
        self.wMc = siftvs.integrate_twist(self.wMc, twist, period)

    def pose(self):
        return self.wMc

    def move_to(self, wMc):
        self.wMc = wMc


class Camera(siftvs.Observer):
    """Grabs the view from the arm's pose and matches it against the reference."""

    def __init__(self, sim, arm):
        super().__init__()
        self.sim, self.arm = sim, arm
        self.matcher = siftvs.SiftMatcher(sim.camera)
        self.matcher.set_reference(sim.reference_image)

    def observe(self):
        return self.matcher.match(self.sim.render(self.arm.wMc))


def main():
    sim = siftvs.sim.Simulation("poster")
    arm = Arm(sim.pose_of(np.array([30.0, -20.0, 30.0, 8.0, -8.0, 30.0])))   # mm, deg from the goal
    camera = Camera(sim, arm)
    controller = siftvs.make_controller("decoupled:full", dof=6, desired_depth=sim.desired_depth)
    outcome = siftvs.ServoLoop(camera, controller, arm, max_iterations=200).run()
    goal_M_camera = np.linalg.inv(sim.reference_pose) @ arm.wMc
    print(f"{outcome.reason} after {outcome.iterations} iterations, "
          f"{1e3 * np.linalg.norm(goal_M_camera[:3, 3]):.3f} mm from the goal")


if __name__ == "__main__":  # Arm and Camera are imported by test/python and scripts/bench_python_loop.py
    main()
