"""Shared fixtures of the Python module's tests: one poster simulation per session (MuJoCo and OSMesa are
set up once) and a start 30 mm, 8 deg off its reference pose."""
import numpy as np
import pytest

import siftvs


@pytest.fixture(scope="session")
def sim():
    return siftvs.sim.Simulation("poster")


@pytest.fixture(scope="session")
def start_pose(sim):
    return sim.pose_of(np.array([30.0, -20.0, 30.0, 8.0, -8.0, 30.0]))
