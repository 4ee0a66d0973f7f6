#!/usr/bin/env python3
"""The Python loop's cost per iteration against the C++ loop's, on the same start of the poster scene:
  C++:    siftvs.ServoLoop(sim.observer, controller, sim.robot): the simulator's rendered camera and robot,
          the loop in C++ (Python only starts it);
  Python: siftvs.ServoLoop(Camera(sim, arm), controller, arm) with the camera and the arm written in Python
          (render at the arm's pose, siftvs.SiftMatcher.match, siftvs.integrate_twist), as a user's own.
Both render the same frames and match them with the same defaults. Then the overhead alone: an observer
returning fixed correspondences and a robot that does not move, in C++ (siftvs._FixedObserver,
siftvs._StillRobot) and written in Python, 200 iterations each. Medians of REPEATS runs, in ms.
Usage: bench_python_loop.py [REPEATS]   (PYTHONPATH: the module; prints a Markdown table)"""
import os
import statistics
import sys
import time

import numpy as np

import siftvs

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "python"))
from python_camera_and_arm import Arm, Camera  # noqa: E402  (the example's camera and arm)


class Stub(siftvs.Observer):
    """The same correspondences every time: the trampoline and conversion cost alone."""

    def __init__(self, pair):
        super().__init__()
        self.pair = pair

    def observe(self):
        return self.pair


class Still(siftvs.Robot):
    def apply_twist(self, twist, period):
        return None

    def pose(self):
        return np.eye(4)

    def move_to(self, wMc):
        return None


def per_iteration_ms(make_loop, repeats):
    """Median over runs of the wall time of run() divided by its iterations, and the iterations."""
    times, iterations = [], 0
    for _ in range(repeats):
        loop = make_loop()
        begin = time.perf_counter()
        outcome = loop.run()
        times.append(1e3 * (time.perf_counter() - begin) / max(outcome.iterations, 1))
        iterations = outcome.iterations
    return statistics.median(times), min(times), max(times), iterations


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    sim = siftvs.sim.Simulation("poster")
    start = np.array([30.0, -20.0, 30.0, 8.0, -8.0, 30.0])
    controller = siftvs.make_controller("decoupled:full", dof=6, desired_depth=sim.desired_depth)

    def cpp_loop():
        sim.move_to_start(start)
        return siftvs.ServoLoop(sim.observer, controller, sim.robot, max_iterations=200)

    def python_loop():
        arm = Arm(sim.pose_of(start))
        return siftvs.ServoLoop(Camera(sim, arm), controller, arm, max_iterations=200)

    matcher = siftvs.SiftMatcher(sim.camera)
    matcher.set_reference(sim.reference_image)
    pair = matcher.match(sim.render(sim.pose_of(start)))

    def stub_loop():  # never settles: the twist stays; 200 iterations of pure overhead
        return siftvs.ServoLoop(Stub(pair), controller, Still(), max_iterations=200, settle_mm=0.0, settle_deg=0.0)

    def fixed_loop():  # the same in C++: the loop, the controller and these two without Python
        return siftvs.ServoLoop(siftvs._FixedObserver(*pair), controller, siftvs._StillRobot(), max_iterations=200,
                                settle_mm=0.0, settle_deg=0.0)

    rows = [("C++ loop: the simulator's camera and robot", cpp_loop),
            ("Python loop: camera and arm written in Python", python_loop),
            (f"C++ observer returning the same {len(pair[0])} correspondences, a C++ robot that does nothing",
             fixed_loop),
            (f"the same two written in Python", stub_loop)]
    results = [(name, *per_iteration_ms(make, repeats)) for name, make in rows]
    print(f"siftvs Python module {siftvs.__version__}; {repeats} runs each, ms per iteration (median [min, max])\n")
    print("| loop | ms per iteration | iterations |")
    print("|---|---|---|")
    for name, med, lo, hi, its in results:
        print(f"| {name} | {med:.3f} [{lo:.3f}, {hi:.3f}] | {its} |")
    print(f"\nFor the same work, an observer and a robot written in Python add "
          f"{results[3][1] - results[2][1]:.3f} ms per iteration to the C++ loop ({results[3][1]:.3f} against "
          f"{results[2][1]:.3f} ms: the calls into Python and the numpy conversions of {len(pair[0])} "
          f"correspondences). With rendering and SIFT in the loop the Python loop takes "
          f"{results[1][1] / results[0][1]:.2f}x the C++ one.")


if __name__ == "__main__":
    main()
