"""siftvs.SiftMatcher and the controllers from Python: the same correspondences and twist as the C++ calls,
bit for bit; the image read in place; the GIL released while SIFT runs."""
import os
import subprocess
import threading
import time

import numpy as np

import siftvs


def write_pgm(path, image):
    """A grey image as a binary PGM, which OpenCV reads back exactly."""
    with open(path, "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (image.shape[1], image.shape[0]))
        f.write(np.ascontiguousarray(image).tobytes())


def test_match_and_twist_equal_the_cpp_calls(sim, start_pose, tmp_path):
    reference, current = sim.reference_image, sim.render(start_pose)
    write_pgm(tmp_path / "reference.pgm", reference)
    write_pgm(tmp_path / "current.pgm", current)
    cam = sim.camera
    out = tmp_path / "cpp.txt"
    subprocess.run([os.environ["SIFTVS_REFERENCE_MATCH"], str(tmp_path / "reference.pgm"),
                    str(tmp_path / "current.pgm"), repr(cam.px), repr(cam.py), repr(cam.u0), repr(cam.v0),
                    repr(sim.desired_depth), str(out)], check=True)
    lines = out.read_text().split("\n")
    n = int(lines[0])
    cpp = np.array([[float(v) for v in line.split()] for line in lines[1:1 + n]])
    cpp_twist = np.array([float(v) for v in lines[1 + n].split()])

    matcher = siftvs.SiftMatcher(cam)
    matcher.set_reference(reference)
    current_kp, desired_kp = matcher.match(current)
    assert n > 100
    assert current_kp.shape == (n, 4) and desired_kp.shape == (n, 4)
    assert np.array_equal(current_kp, cpp[:, :4])
    assert np.array_equal(desired_kp, cpp[:, 4:])
    controller = siftvs.make_controller("decoupled:full", dof=6, desired_depth=sim.desired_depth)
    twist = controller.compute(current_kp, desired_kp)
    assert twist.shape == (6,)
    assert np.array_equal(twist, cpp_twist)


def test_moment_servo_gives_the_controllers_twist(sim, start_pose):
    matcher = siftvs.SiftMatcher(sim.camera)
    matcher.set_reference(sim.reference_image)
    c, d = matcher.match(sim.render(start_pose))
    servo = siftvs.MomentServo("decoupled", 6)
    servo.set_desired_depth(sim.desired_depth)
    servo.set_lambda(7.5)
    # MomentServo's own depth feature is the paper's mean SIFT scale; the controllers' default is the spread
    controller = siftvs.make_controller("decoupled:full", dof=6, desired_depth=sim.desired_depth, gain=7.5,
                                        depth_feature="scale")
    assert np.array_equal(servo.compute_control_law(c, d), controller.compute(c, d))


def test_the_image_is_read_in_place():
    image = np.zeros((48, 64), dtype=np.uint8)
    assert siftvs._image_view_address(image) == image.ctypes.data


def test_match_releases_the_gil(sim, start_pose):
    """Two threads matching at once overlap in time: with the GIL held they would take turns."""
    images = [sim.render(start_pose), sim.render(sim.pose_of(np.array([-20.0, 10.0, 20.0, -5.0, 4.0, -20.0])))]
    matchers = []
    for _ in images:
        m = siftvs.SiftMatcher(sim.camera, follow=False)
        m.set_reference(sim.reference_image)
        matchers.append(m)
    spans = [None, None]

    def work(k):
        begin = time.perf_counter()
        for _ in range(3):
            matchers[k].reset_tracking()
            matchers[k].match(images[k])
        spans[k] = (begin, time.perf_counter())

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert max(s[0] for s in spans) < min(s[1] for s in spans), spans


def test_stats_say_what_the_match_did(sim, start_pose):
    matcher = siftvs.SiftMatcher(sim.camera)
    matcher.set_reference(sim.reference_image)
    c, _ = matcher.match(sim.render(start_pose))
    stats = matcher.stats
    assert stats["inliers"] >= len(c) > 0
    assert stats["path"] == "full"
    assert stats["detection_scale"] == 0.6
    matcher.match(sim.render(start_pose))
    assert matcher.stats["path"] == "followed"
