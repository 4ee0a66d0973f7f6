"""Bad input from Python is refused with siftvs.Error before any work, naming what was expected; the
library's own errors arrive with their kind."""
import numpy as np
import pytest

import siftvs


@pytest.fixture(scope="module")
def matcher(sim):
    m = siftvs.SiftMatcher(sim.camera)
    m.set_reference(sim.reference_image)
    return m


def kind_of(call):
    with pytest.raises(siftvs.Error) as info:
        call()
    assert str(info.value), "an error says why"
    return info.value.kind, str(info.value)


@pytest.mark.parametrize("image, words", [
    (np.zeros((480, 640), dtype=np.float32), "uint8"),
    (np.zeros((480, 640, 3), dtype=np.uint8), "colour"),
    (np.zeros((480,), dtype=np.uint8), "dimensions"),
    (np.zeros((640, 480), dtype=np.uint8).T, "non-contiguous"),
    (np.zeros((480, 1280), dtype=np.uint8)[:, ::2], "non-contiguous"),
    (np.zeros((0, 640), dtype=np.uint8), "empty"),
])
def test_bad_images_are_refused(matcher, image, words):
    kind, message = kind_of(lambda: matcher.match(image))
    assert kind == "invalid argument"
    assert words in message


def test_an_image_of_another_size_is_refused(matcher):
    kind, message = kind_of(lambda: matcher.match(np.zeros((240, 320), dtype=np.uint8)))
    assert kind == "invalid argument"


def test_a_blank_view_is_too_few_correspondences(matcher):
    kind, _ = kind_of(lambda: matcher.match(np.full((480, 640), 128, dtype=np.uint8)))
    assert kind == "too few correspondences"


@pytest.mark.parametrize("px, py", [(float("nan"), 500.0), (500.0, 0.0), (-1.0, 500.0)])
def test_bad_intrinsics_are_refused(px, py):
    kind, _ = kind_of(lambda: siftvs.Camera(px, py, 319.5, 239.5))
    assert kind == "invalid argument"


def test_bad_options_and_names_are_refused(sim):
    assert kind_of(lambda: siftvs.SiftMatcher(sim.camera, downscale=2.0))[0] == "invalid argument"
    assert kind_of(lambda: siftvs.SiftMatcher(sim.camera, geometry="affine"))[0] == "invalid argument"
    assert kind_of(lambda: siftvs.make_controller("hybrid", dof=6, desired_depth=0.6))[0] == "invalid argument"
    assert kind_of(lambda: siftvs.make_controller("decoupled:full", dof=5, desired_depth=0.6))[0] == "invalid argument"
    assert kind_of(lambda: siftvs.make_controller("decoupled:full", dof=6, desired_depth=0.0))[0] == "not initialized"
    assert kind_of(lambda: siftvs.sim.Simulation("no_such_scene.xml"))[0] in ("io error", "model error")
    # the final stage: a SIFT-moment scheme's, by its name table's names, and never a baseline's
    assert siftvs.make_controller("decoupled:full", dof=6, desired_depth=0.6, final_stage="points").gain > 0
    assert kind_of(lambda: siftvs.make_controller("decoupled:full", dof=6, desired_depth=0.6, final_stage="ibvs"))[
        0] == "invalid argument"
    assert kind_of(lambda: siftvs.make_controller("decoupled:full", dof=6, desired_depth=0.6, final_stage="points",
                                                  final_stage_error=0.0))[0] == "invalid argument"


def test_correspondences_of_the_wrong_shape_or_values(sim):
    controller = siftvs.make_controller("decoupled:full", dof=6, desired_depth=0.6)
    good = np.array([[0.1 * k, 0.05 * k, 0.01, 0.0] for k in range(-5, 5)])
    assert kind_of(lambda: controller.compute(good[:, :3], good[:, :3]))[0] == "invalid argument"
    assert kind_of(lambda: controller.compute(good, good[:4]))[0] == "invalid argument"
    bad = good.copy()
    bad[2, 0] = np.nan
    assert kind_of(lambda: controller.compute(bad, good))[0] == "invalid value"
    assert kind_of(lambda: siftvs.integrate_twist(np.eye(4), np.zeros(5), 0.04))[0] == "invalid argument"
    assert kind_of(lambda: siftvs.integrate_twist(np.eye(4), np.zeros(6), float("nan")))[0] == "invalid argument"


def test_every_kind_has_a_name():
    assert len(siftvs.ERROR_KINDS) == len(set(siftvs.ERROR_KINDS)) == 9
    assert issubclass(siftvs.Error, RuntimeError)
