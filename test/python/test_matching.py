"""siftvs.SiftMatcher and the controllers from Python: the same correspondences and twist as the C++ calls,
bit for bit; the image read in place; the GIL released while SIFT runs."""
import os
import re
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


def share_of_a_spinning_thread(call, repeats=5):
    """While call() runs, how much a pure-Python thread advances, against its speed when left alone
    (median over repeats): near 1 when call releases the GIL, near 0 when it holds it."""
    count, stop = [0], [False]

    def spin():
        while not stop[0]:
            count[0] += 1

    spinner = threading.Thread(target=spin)
    spinner.start()
    try:
        time.sleep(0.05)
        c0, t0 = count[0], time.perf_counter()
        time.sleep(0.1)
        rate = (count[0] - c0) / (time.perf_counter() - t0)
        shares = []
        for _ in range(repeats):
            c0, t0 = count[0], time.perf_counter()
            call()
            t1, c1 = time.perf_counter(), count[0]
            shares.append((c1 - c0) / (rate * (t1 - t0)))
    finally:
        stop[0] = True
        spinner.join()
    shares.sort()
    return shares[len(shares) // 2]


def test_match_releases_the_gil(sim, start_pose):
    """A Python thread keeps running while match() detects and matches; it stops while a call that holds
    the GIL (a regular expression backtracking) runs, which shows the measure can tell the two apart."""
    image = sim.render(start_pose)
    matcher = siftvs.SiftMatcher(sim.camera, follow=False)
    matcher.set_reference(sim.reference_image)

    def detect_and_match():
        matcher.reset_tracking()
        matcher.match(image)

    held = share_of_a_spinning_thread(lambda: re.match(r"(a+)+b", "a" * 22))
    released = share_of_a_spinning_thread(detect_and_match)
    assert held < 0.2, held
    assert released > 0.3, released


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
