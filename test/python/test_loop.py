"""siftvs.ServoLoop from Python: the simulator's camera and robot, and a camera and an arm written in
Python, close the loop to within the paper's 0.5 mm; a listener sees every iteration; a Python observer's
or robot's failure stops the loop in the library's words."""
import os
import sys

import numpy as np
import pytest

import siftvs

sys.path.insert(0, os.path.join(os.environ["SIFTVS_SOURCE_DIR"], "examples", "python"))
import python_camera_and_arm as example  # noqa: E402  (the camera and arm a user writes)


class Arm(example.Arm):
    """The example's arm, counting what the loop asks of it."""

    def __init__(self, wMc):
        super().__init__(wMc)
        self.twists, self.stopped = 0, 0

    def apply_twist(self, twist, period):
        self.twists += 1
        return super().apply_twist(twist, period)

    def stop(self):
        self.stopped += 1


Camera = example.Camera


def millimetres_from_goal(sim, wMc):
    return 1e3 * np.linalg.norm((np.linalg.inv(sim.reference_pose) @ wMc)[:3, 3])


def test_a_python_camera_and_arm_converge(sim, start_pose):
    arm = Arm(start_pose)
    controller = siftvs.make_controller("decoupled:full", dof=6, desired_depth=sim.desired_depth)
    loop = siftvs.ServoLoop(Camera(sim, arm), controller, arm, max_iterations=200)
    records = []
    loop.add_listener(records.append)
    outcome = loop.run()
    assert outcome.settled, outcome
    assert millimetres_from_goal(sim, arm.wMc) < 0.5
    assert len(records) == outcome.iterations == arm.twists
    assert records[0]["commanded"] and records[0]["twist"].shape == (6,)
    assert np.linalg.norm(records[-1]["twist"]) < np.linalg.norm(records[0]["twist"])
    assert arm.stopped >= 1, "whatever ends a run, the robot is stopped"


def test_the_simulators_camera_and_robot_converge(sim):
    start = sim.look_at_starts(1, seed=1)[0]
    sim.move_to_start(start)
    controller = sim.make_controller("decoupled:full", dof=6)
    loop = siftvs.ServoLoop(sim.observer, controller, sim.robot, max_iterations=200)
    truths = []
    loop.set_ground_truth(sim.ground_truth)
    loop.add_listener(lambda r: truths.append(r["truth_translation"]))
    outcome = loop.run()
    assert outcome.settled, outcome
    assert 1e3 * np.linalg.norm(sim.ground_truth()[:3, 3]) < 0.5
    assert np.linalg.norm(truths[0]) > 0.1, "the first record is at the start, metres away"


class Blind(siftvs.Observer):
    def observe(self):
        err = siftvs.Error("the target left the view")
        err.kind = "too few correspondences"
        raise err


class Broken(siftvs.Observer):
    def observe(self):
        raise ValueError("the camera cable came loose")


@pytest.mark.parametrize("observer, reason, words", [(Blind(), "too few matches", "the target left the view"),
                                                      (Broken(), "perception error", "cable came loose")])
def test_an_observers_failure_stops_the_loop(sim, start_pose, observer, reason, words):
    arm = Arm(start_pose)
    controller = siftvs.make_controller("decoupled:full", dof=6, desired_depth=sim.desired_depth)
    outcome = siftvs.ServoLoop(observer, controller, arm).run()
    assert outcome.reason == reason
    assert words in outcome.message
    assert arm.twists == 0 and arm.stopped >= 1


class Jammed(Arm):
    def apply_twist(self, twist, period):
        return "joint 3 jammed"


def test_a_robots_refusal_stops_the_loop(sim, start_pose):
    arm = Jammed(start_pose)
    controller = siftvs.make_controller("decoupled:full", dof=6, desired_depth=sim.desired_depth)
    outcome = siftvs.ServoLoop(Camera(sim, arm), controller, arm).run()
    assert outcome.reason == "robot limit"
    assert "joint 3 jammed" in outcome.message


def test_the_final_stage_on_a_tabletop():
    # the setting for relief: from a second-tabletop start that settles 0.18 mm off with the moments alone, the
    # run with the final stage on the points ends nearer (0.03 mm when measured) and within the strict rule
    table = siftvs.sim.Simulation("tabletop_b")
    start = np.array([-127.48, -408.13, 22.77, -42.78, 14.21, -113.48])
    finals = {}
    for stage in ("none", "points"):
        table.move_to_start(start)
        loop = siftvs.ServoLoop(table.observer, table.make_controller("decoupled:full", dof=6, final_stage=stage),
                                table.robot, max_iterations=200)
        assert loop.run().settled
        finals[stage] = 1e3 * np.linalg.norm(table.ground_truth()[:3, 3])
    assert finals["points"] < 0.5
    assert finals["points"] < finals["none"], finals
    with pytest.raises(siftvs.Error):
        table.make_controller("points", dof=6, final_stage="points")
