"""Shared fixtures: the repository's model files and a numpy forward kinematics written from the
paper's equations (an independent truth for Robot.fk)."""

import functools
import itertools
import json
import os
import pathlib
import signal
import threading
import time

import numpy as np
import pytest

import screwik

REPOSITORY = pathlib.Path(__file__).resolve().parents[2]
ROBOTS = REPOSITORY / "models" / "robots"
URDFS = REPOSITORY / "models" / "urdf"


def skew(w):
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def screw_exponential(omega, v, theta):
    """exp([S] theta) for a unit screw (omega, v) (Lynch and Park eq. 3.88), or a prismatic one."""
    omega = np.asarray(omega, float)
    v = np.asarray(v, float)
    out = np.eye(4)
    if np.linalg.norm(omega) == 0.0:
        out[:3, 3] = v * theta
        return out
    W = skew(omega)
    R = np.eye(3) + np.sin(theta) * W + (1.0 - np.cos(theta)) * W @ W
    G = np.eye(3) * theta + (1.0 - np.cos(theta)) * W + (theta - np.sin(theta)) * W @ W
    out[:3, :3] = R
    out[:3, 3] = G @ v
    return out


def model_fk(model, q):
    """FK of a JSON model file (its screws and home), by numpy."""
    T = np.eye(4)
    for joint, theta in zip(model["joints"], q):
        omega = joint.get("omega", [0.0, 0.0, 0.0]) if joint["type"] == "revolute" else [0, 0, 0]
        T = T @ screw_exponential(omega, joint["v"], theta)
    return T @ np.array(model["home"], float)


def random_configuration(robot, rng):
    limits = robot.limits
    lower = np.where(np.isfinite(limits[:, 0]), limits[:, 0], -np.pi)
    upper = np.where(np.isfinite(limits[:, 1]), limits[:, 1], np.pi)
    return rng.uniform(lower, upper)


def pose_errors(robot, q, target):
    """(Err_R, Err_P) of eq. 77: ||R_fk - R_target||_F and ||p_fk - p_target||, by Robot.fk."""
    T = robot.fk(q)
    return np.linalg.norm(T[:3, :3] - target[:3, :3]), np.linalg.norm(T[:3, 3] - target[:3, 3])


@pytest.fixture
def ur5():
    return screwik.load_robot("ur5")


@pytest.fixture
def ur5_model():
    return json.loads((ROBOTS / "ur5.json").read_text())


@pytest.fixture
def rng():
    return np.random.default_rng(15)


# How much longer than usual a process may take: a sanitized build sets it (python/CMakeLists.txt),
# since its code runs several times more slowly.
TIME_SCALE = float(os.environ.get("SCREWIK_TEST_TIME_SCALE", "1"))


@pytest.fixture
def screwik_cli():
    path = os.environ.get("SCREWIK_CLI")
    if not path:
        pytest.skip("SCREWIK_CLI is not set (the screwik command was not built)")
    return path


def native_environment():
    """The environment for a native executable such as the screwik command: without the LD_PRELOAD
    that gives /usr/bin/python3 a sanitizer runtime (an ASan executable links its own, and refuses
    to start beside another)."""
    return {key: value for key, value in os.environ.items() if key != "LD_PRELOAD"}


class InterruptAfter:
    """Counts the solutions by an accept hook written in C (partial(next, count)): it runs no
    bytecode, so no signal handler runs inside it on whatever thread calls it, and only the call
    under test can turn the signal into KeyboardInterrupt. A thread of its own sends SIGINT to this
    process once k were counted."""

    def __init__(self, k):
        self.counter = itertools.count(1)
        self.accept = functools.partial(next, self.counter)
        self.k = k
        self.finished = threading.Event()
        self.watcher = threading.Thread(target=self.watch)

    def calls(self):
        return int(repr(self.counter)[len("count("):-1]) - 1

    def watch(self):
        while self.calls() < self.k and not self.finished.is_set():
            time.sleep(0.001)
        if not self.finished.is_set():
            os.kill(os.getpid(), signal.SIGINT)

    def __enter__(self):
        self.watcher.start()
        return self

    def __exit__(self, *exception):
        self.finished.set()
        self.watcher.join()
