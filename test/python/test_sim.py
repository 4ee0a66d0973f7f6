"""siftvs.sim from Python: rendering a pose, the benchmark's samplers (the same starts for the same seed),
the ViT-VS texture perturbation."""
import numpy as np

import siftvs


def test_render_gives_the_reference_at_the_reference_pose(sim):
    image = sim.render(sim.reference_pose)
    assert image.dtype == np.uint8 and image.shape == (480, 640)
    assert np.array_equal(image, sim.reference_image)


def test_the_samplers_are_deterministic_and_in_their_ranges(sim):
    a = sim.look_at_starts(5, seed=3)
    assert a.shape == (5, 6)
    assert np.array_equal(a, sim.look_at_starts(5, seed=3))
    assert not np.array_equal(a, sim.look_at_starts(5, seed=4))
    assert np.all(np.abs(a[:, :2]) <= 600.0 + 1e-9), "the box is 1.2 m wide about the desired camera"
    h = sim.hemisphere_starts(4, seed=1, off_axis_deg=(30.0, 70.0), distance_m=(0.5, 0.8))
    assert h.shape == (4, 6) and np.all(np.isfinite(h))


def test_the_first_look_at_start_is_the_benchmarks():
    """siftvs_benchmark's committed look-at runs (docs/results/lookat/clean, seed 1) start where Python does."""
    import csv
    import os
    runs = os.path.join(os.environ["SIFTVS_SOURCE_DIR"], "docs/results/lookat/clean/runs.csv")
    with open(runs, newline="") as f:
        row = next(r for r in csv.DictReader(f) if r["start_index"] == "0")
    expected = np.array([float(row[k]) for k in ("dx_mm", "dy_mm", "dz_mm", "rx_deg", "ry_deg", "rz_deg")])
    starts = siftvs.sim.Simulation("poster", width=160, height=120).look_at_starts(1, seed=1)
    assert np.allclose(starts[0], expected, rtol=0, atol=1e-9), (starts[0], expected)


def test_the_perturbation_is_the_benchmarks_and_changes_the_texture():
    texture = (np.arange(256 * 256) % 251).astype(np.uint8).reshape(256, 256)
    a = siftvs.sim.perturb_texture(texture, "vitvs", seed=7)
    assert a.shape == texture.shape and a.dtype == np.uint8
    assert np.array_equal(a, siftvs.sim.perturb_texture(texture, "vitvs", seed=7))
    assert not np.array_equal(a, texture)


def test_the_katana_is_a_robot_too():
    katana = siftvs.sim.Simulation("katana", width=160, height=120)
    pose = katana.robot.pose()
    assert pose.shape == (4, 4)
    assert np.allclose(pose, katana.reference_pose, atol=1e-6), "it starts at the reference pose"
    katana.move_to_start(np.array([10.0, 0.0, 20.0, 0.0, 0.0, 15.0]))  # 4DOF: x, z and the roll
    moved = np.linalg.inv(katana.reference_pose) @ katana.robot.pose()
    assert 1e3 * np.linalg.norm(moved[:3, 3]) > 15.0
