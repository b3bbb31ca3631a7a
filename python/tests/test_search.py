"""The hooks a planner drives a search with, from Python: accept, cost, consistency limits, the
lazy solutions() iterator and exceptions raised by a hook. Every search is bounded by its restarts
(no time budget), so the results are reproducible; every solution is checked by FK."""

import numpy as np
import pytest

import screwik
from conftest import pose_errors, random_configuration

UNBOUNDED = float("inf")


def elbow_down(q):
    """The issue's planner test: the elbow (joint 3) bent one way, whatever turn it is given in."""
    return float(np.mod(q[2] + np.pi, 2 * np.pi) - np.pi) <= 0.0


def assert_reached(robot, q, target):
    err_rot, err_pos = pose_errors(robot, q, target)
    assert err_rot <= 1.0001e-9 and err_pos <= 1.0001e-9 * robot.length_scale, (err_rot, err_pos)


def wrapped(d):
    """Joint differences modulo 2 pi: the builtin UR5's joints are continuous."""
    return np.mod(np.asarray(d) + np.pi, 2 * np.pi) - np.pi


def same(a, b):
    return np.allclose(wrapped(np.asarray(a) - np.asarray(b)), 0, atol=1e-6)


@pytest.fixture
def solver(ur5):
    return screwik.Solver(ur5, time_budget_ms=UNBOUNDED, max_restarts=150)


def test_accept_keeps_exactly_the_accepted_solutions_of_the_same_search(ur5, solver, rng):
    for _ in range(3):
        target = ur5.fk(random_configuration(ur5, rng))
        calls = []

        def accept(q):
            calls.append(np.array(q))
            return elbow_down(q)

        everything = solver.solve_all(target)
        accepted = solver.solve_all(target, accept=accept)
        # The restarts are the same whatever accept says: the accepted list is the filtered one.
        expected = [q for q in everything if elbow_down(q)]
        assert len(accepted) == len(expected) and len(accepted) > 0
        for a, e in zip(accepted, expected):
            assert same(a, e)
            assert_reached(ur5, a, target)
        assert len(calls) >= len(everything)
        result = solver.solve(target, accept=elbow_down)
        assert result.converged and elbow_down(result.q)
        assert_reached(ur5, result.q, target)


def test_everything_refused_is_rejected_with_the_refusals_counted(ur5, solver, rng):
    target = ur5.fk(random_configuration(ur5, rng))
    calls = []
    result = solver.solve(target, accept=lambda q: calls.append(1) and False)
    assert result.status == "rejected" and not result.converged
    assert result.rejected_by_accept == len(calls) > 0
    assert result.rejected_by_limits == 0
    assert solver.solve_all(target, accept=lambda q: False) == []


def test_cost_picks_the_solution_of_least_cost_among_those_found(ur5, solver, rng):
    centre = np.array([0.3, -1.0, 0.8, 0.2, -0.5, 1.1])

    def cost(q):
        return float(np.sum(1.0 - np.cos(np.asarray(q) - centre)))

    for _ in range(3):
        target = ur5.fk(random_configuration(ur5, rng))
        result = solver.solve(target, cost=cost)
        assert result.converged and result.selected_by == "custom"
        assert_reached(ur5, result.q, target)
        found = solver.solve_all(target)
        assert cost(result.q) <= min(cost(q) for q in found) + 1e-9


def test_consistency_limits_hold_per_call_and_as_a_solver_option(ur5, rng):
    limits = np.array([0.4, 0.3, 0.5, np.inf, 0.6, 0.35])
    per_call = screwik.Solver(ur5, time_budget_ms=UNBOUNDED, max_restarts=20)
    option = screwik.Solver(ur5, time_budget_ms=UNBOUNDED, max_restarts=20,
                            consistency_limits=limits)
    assert np.array_equal(option.options["consistency_limits"], limits)
    converged = 0
    for _ in range(50):
        theta = random_configuration(ur5, rng)
        seed = theta + rng.uniform(-0.25, 0.25, 6)
        target = ur5.fk(theta)
        a = per_call.solve(target, seed, consistency_limits=limits)
        b = option.solve(target, seed)
        assert a.status == b.status and np.array_equal(a.q, b.q)
        if a.converged:
            converged += 1
            assert_reached(ur5, a.q, target)
            assert np.all(np.abs(wrapped(a.q - seed)) <= limits), (a.q, seed)
    assert converged >= 45
    with pytest.raises(ValueError, match="consistency limit 2"):
        per_call.solve(ur5.fk(theta), consistency_limits=[1, -1, 1, 1, 1, 1])
    with pytest.raises(ValueError, match="6 joints"):
        screwik.Solver(ur5, consistency_limits=[1.0, 2.0])


def test_solutions_are_lazy_distinct_accepted_and_end_when_closed(ur5, rng):
    target = ur5.fk(random_configuration(ur5, rng))
    # A bound that would take long to reach: only closing the iterator ends this search early.
    solver = screwik.Solver(ur5, time_budget_ms=UNBOUNDED, max_restarts=1_000_000)
    stream = solver.solutions(target, accept=elbow_down)
    first, second = next(stream), next(stream)
    for q in (first, second):
        assert elbow_down(q)
        assert_reached(ur5, q, target)
    assert not same(first, second)
    stream.close()
    assert len(list(stream)) < 8, "the iteration ends once closed"

    three = list(solver.solutions(target, max_solutions=3))
    assert len(three) == 3
    stream = solver.solutions(target)
    next(stream)
    del stream  # deleting stops the search too (the test would hang otherwise)


def test_solutions_to_the_budget_are_those_of_solve_all(ur5, solver, rng):
    target = ur5.fk(random_configuration(ur5, rng))
    streamed = list(solver.solutions(target, accept=elbow_down))
    listed = solver.solve_all(target, accept=elbow_down)
    assert len(streamed) == len(listed)
    for a, b in zip(streamed, listed):
        assert np.array_equal(a, b)
    with pytest.raises(ValueError, match="max_solutions"):
        solver.solutions(target, max_solutions=0)


def test_a_hook_that_raises_raises_here_and_the_solver_goes_on(ur5, solver, rng):
    target = ur5.fk(random_configuration(ur5, rng))

    def broken(q):
        raise RuntimeError("collision checker failed")

    with pytest.raises(RuntimeError, match="collision checker failed"):
        solver.solve(target, accept=broken)
    with pytest.raises(RuntimeError, match="collision checker failed"):
        solver.solve(target, cost=broken)
    with pytest.raises(RuntimeError, match="collision checker failed"):
        solver.solve_batch(np.stack([target, target]), threads=2, accept=broken)
    with pytest.raises(RuntimeError, match="collision checker failed"):
        list(solver.solutions(target, accept=broken))
    result = solver.solve(target)
    assert result.converged
    with pytest.raises(ValueError, match="callable"):
        solver.solve(target, accept=3)


def test_batch_takes_accept_and_consistency_limits(ur5, solver, rng):
    thetas = [random_configuration(ur5, rng) for _ in range(10)]
    targets = np.stack([ur5.fk(theta) for theta in thetas])
    batch = solver.solve_batch(targets, threads=2, accept=elbow_down)
    for i in range(len(targets)):
        if batch.converged[i]:
            assert elbow_down(batch.q[i])
            assert_reached(ur5, batch.q[i], targets[i])
    assert batch.converged.sum() >= 5
    limits = np.full(6, 0.3)
    seeds = np.stack(thetas) + 0.1
    limited = solver.solve_batch(targets, seeds, threads=2, consistency_limits=limits)
    assert limited.converged.all()
    assert np.all(np.abs(wrapped(limited.q - seeds)) <= limits)


def test_the_status_docstring_lists_every_status():
    doc = screwik.SolveResult.status.__doc__
    for status in ["converged", "iteration_limit", "time_limit", "local_minimum", "stopped",
                   "rejected", "invalid_input"]:
        assert f"'{status}'" in doc, status
