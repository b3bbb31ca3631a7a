"""Ctrl-C stops every long call: a KeyboardInterrupt (SIGINT sent to this process while the call
runs, once a few solves are done) ends solve_batch and solve_trajectory after far fewer solves
than they were given, raises KeyboardInterrupt, and leaves the Solver usable. Solves are counted,
not timed."""

import signal

import numpy as np
import pytest

import screwik
from conftest import InterruptAfter

# Restarts of every solve: a pose the UR5 cannot reach (unreachable_pose) runs all of them, about
# 5 ms in a Release build.
RESTARTS = 200


@pytest.fixture(autouse=True)
def keyboard_interrupt_on_sigint():
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


def reachable_pose(robot):
    return robot.fk(robot.nominal_configuration() + 0.3)


def unreachable_pose():
    T = np.eye(4)
    T[:3, 3] = [5000.0, 0.0, 0.0]
    return T


def test_ctrl_c_stops_solve_batch(ur5):
    # Reachable and unreachable targets by turns: accept counts the reachable ones solved.
    solver = screwik.Solver(ur5, max_restarts=RESTARTS)
    count = 2000  # about 5 s on two threads, uninterrupted
    targets = np.array([reachable_pose(ur5), unreachable_pose()] * (count // 2))
    with pytest.raises(KeyboardInterrupt):
        with InterruptAfter(4) as interrupt:
            solver.solve_batch(targets, threads=2, accept=interrupt.accept)
    assert 4 <= interrupt.calls() < count // 20
    # The batch's threads have ended, and the Solver solves again.
    assert solver.solve(reachable_pose(ur5)).converged
    assert solver.solve_batch(targets[:4], threads=2).converged.tolist() == [True, False] * 2


def test_ctrl_c_stops_solve_trajectory(ur5):
    # Reachable and unreachable poses by turns: accept is called once per reachable point (its
    # warm start converges), and each unreachable point runs every restart.
    solver = screwik.Solver(ur5, max_restarts=RESTARTS)
    count = 1000  # about 2.5 s, uninterrupted
    poses = np.array([reachable_pose(ur5), unreachable_pose()] * (count // 2))
    times = np.arange(count, dtype=float)
    seed = ur5.nominal_configuration() + 0.3
    with pytest.raises(KeyboardInterrupt):
        with InterruptAfter(2) as interrupt:
            solver.solve_trajectory(times, poses, seed=seed, accept=interrupt.accept)
    assert 2 <= interrupt.calls() < count // 20
    track = solver.solve_trajectory(times[:4], poses[:4], seed=seed, accept=lambda q: True)
    assert list(track.converged) == [True, False, True, False]
