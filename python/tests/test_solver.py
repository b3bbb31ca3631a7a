"""Solving: results verified by FK, batches equal to single solves on any thread count, targets
in every accepted form, errors as ValueError, progress and stop, and the GIL released."""

import threading

import numpy as np
import pytest

import screwik
from conftest import pose_errors, random_configuration


def quaternion_wxyz(R):
    """A unit quaternion (w, x, y, z) of a rotation matrix (Shepperd's method, largest component)."""
    t = np.trace(R)
    candidates = [t, R[0, 0], R[1, 1], R[2, 2]]
    k = int(np.argmax(candidates))
    if k == 0:
        w = np.sqrt(1 + t) / 2
        return np.array([w, (R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w),
                         (R[1, 0] - R[0, 1]) / (4 * w)])
    i, j, m = [(0, 1, 2), (1, 2, 0), (2, 0, 1)][k - 1]
    s = np.sqrt(1 + R[i, i] - R[j, j] - R[m, m]) * 2
    v = np.zeros(3)
    v[i] = s / 4
    v[j] = (R[j, i] + R[i, j]) / s
    v[m] = (R[m, i] + R[i, m]) / s
    return np.concatenate([[(R[m, j] - R[j, m]) / s], v])


def reachable_targets(robot, rng, count):
    return np.stack([robot.fk(random_configuration(robot, rng)) for _ in range(count)])


def assert_reached(robot, q, target, tol_rot=1e-9, tol_pos=None):
    tol_pos = 1e-9 * robot.length_scale if tol_pos is None else tol_pos
    err_rot, err_pos = pose_errors(robot, q, target)
    assert err_rot <= tol_rot * 1.0001 and err_pos <= tol_pos * 1.0001, (err_rot, err_pos)
    limits = robot.limits
    assert np.all(q >= limits[:, 0]) and np.all(q <= limits[:, 1])


def test_backends_lists_lm_with_a_description():
    names = screwik.backends()
    assert "lm" in names and names["lm"]
    assert screwik.default_chain() == "lm"


def test_solver_defaults_are_the_libraries_and_the_docstring_lists_them(ur5):
    solver = screwik.Solver(ur5)
    assert solver.name == "lm"
    assert solver.options == {"tol_rot": 1e-9, "tol_pos": None, "max_iterations": 100,
                              "time_budget_ms": None, "max_restarts": 100, "random_seed": 1,
                              "lambda_": None, "select": "first", "posture": "none",
                              "preferred": None, "posture_weights": None, "max_posture_steps": 30,
                              "consistency_limits": None}
    for text in ["tol_rot=1e-09", "max_iterations=100", "max_restarts=100", "random_seed=1",
                 "time_budget_ms=None", "lambda_=None", 'select="first"', 'posture="none"',
                 "max_posture_steps=30", "settings=None"]:
        assert text in screwik.Solver.__doc__, text


def test_solve_reaches_targets_verified_by_fk(ur5, rng):
    solver = screwik.Solver(ur5)
    for target in reachable_targets(ur5, rng, 20):
        result = solver.solve(target)
        assert result.status == "converged" and result.converged
        assert result.backend == "lm"
        assert result.iterations > 0 and result.time_us > 0 and result.restart >= 0
        assert_reached(ur5, result.q, target)
        err_rot, err_pos = pose_errors(ur5, result.q, target)
        np.testing.assert_allclose([result.err_rot, result.err_pos], [err_rot, err_pos],
                                   atol=1e-12)
        # The angle between the rotations, from the rotation's trace, independently of Err_R.
        relative = target[:3, :3].T @ ur5.fk(result.q)[:3, :3]
        cos_angle = np.clip((np.trace(relative) - 1.0) / 2.0, -1.0, 1.0)
        assert abs(result.err_angle - np.arccos(cos_angle)) <= 1e-7


def test_targets_as_position_and_quaternion_are_the_same_pose(ur5, rng):
    solver = screwik.Solver(ur5)
    target = reachable_targets(ur5, rng, 1)[0]
    quaternion = quaternion_wxyz(target[:3, :3])
    seven = np.concatenate([target[:3, 3], quaternion])
    from_matrix = solver.solve(target)
    for form in [seven, list(seven), (target[:3, 3], quaternion)]:
        result = solver.solve(form)
        assert result.converged
        assert_reached(ur5, result.q, target, tol_rot=1e-8)
    np.testing.assert_allclose(solver.solve(seven).q, from_matrix.q, atol=1e-6)


def test_a_seed_is_where_the_solve_starts(ur5, rng):
    solver = screwik.Solver(ur5, max_restarts=0)
    q = random_configuration(ur5, rng)
    result = solver.solve(ur5.fk(q), seed=q)  # already there: no step needed
    assert result.converged and result.iterations == 0
    np.testing.assert_allclose(result.q, np.arctan2(np.sin(q), np.cos(q)), atol=1e-12)


def test_unreachable_target_returns_its_best_q_with_its_status(ur5):
    far = np.eye(4)
    far[0, 3] = 1e5
    result = screwik.Solver(ur5, max_restarts=2).solve(far)
    assert result.status in {"local_minimum", "iteration_limit"}
    assert not result.converged and result.message
    assert result.q.shape == (6,)


def test_solver_options_are_checked(ur5):
    with pytest.raises(ValueError, match="no option 'tolerance'"):
        screwik.Solver(ur5, tolerance=1)
    with pytest.raises(ValueError, match="option 'tol_rot' must be a finite number >= 0"):
        screwik.Solver(ur5, tol_rot=float("nan"))
    with pytest.raises(ValueError, match="option 'max_restarts' must be an integer >= 0"):
        screwik.Solver(ur5, max_restarts=-1)
    with pytest.raises(ValueError, match="option 'time_budget_ms' must be >= 0"):
        screwik.Solver(ur5, time_budget_ms=-1)
    with pytest.raises(ValueError, match="must be a number"):
        screwik.Solver(ur5, lambda_="big")
    with pytest.raises(ValueError, match="no-such-backend"):  # the library's message
        screwik.Solver(ur5, chain="lm+no-such-backend")
    with pytest.raises(ValueError, match="stall_iterationz"):
        screwik.Solver(ur5, settings={"stall_iterationz": 4})
    solver = screwik.Solver(ur5, chain="lm", tol_pos=0.01, lambda_=2e-6, random_seed=7,
                            settings={"lm.stall_iterations": 4})
    assert solver.options["tol_pos"] == 0.01 and solver.options["random_seed"] == 7


@pytest.mark.parametrize("target, match", [
    (np.eye(3), r"got shape \(3, 3\)"),
    (np.full((4, 4), np.nan), "NaN"),
    (np.diag([2.0, 1.0, 1.0, 1.0]), "SO\\(3\\)"),       # the library's message
    ([0, 0, 0, 2, 0, 0, 0], "norm 2, not 1"),
    (([0, 0], [1, 0, 0, 0]), "needs 3 and 4 values"),
    ("pose", "not an array of numbers"),
])
def test_bad_targets_are_clear_value_errors(ur5, target, match):
    with pytest.raises(ValueError, match=match):
        screwik.Solver(ur5).solve(target)


def test_bad_seed_is_a_value_error(ur5):
    with pytest.raises(ValueError, match="seed needs 6 joint values"):
        screwik.Solver(ur5).solve(np.eye(4), seed=[0, 0])


def test_batch_results_are_verified_by_fk(rng):
    robot = screwik.load_robot("wam7r")
    solver = screwik.Solver(robot)
    targets = reachable_targets(robot, rng, 50)
    batch = solver.solve_batch(targets, threads=2)
    assert len(batch) == 50 and batch.q.shape == (50, 7)
    assert batch.converged.dtype == bool and batch.converged.all()
    assert batch.status == ["converged"] * 50
    assert not batch.stopped
    for i, target in enumerate(targets):
        assert_reached(robot, batch.q[i], target)
        np.testing.assert_allclose([batch.err_rot[i], batch.err_pos[i]],
                                   pose_errors(robot, batch.q[i], target), atol=1e-12)


@pytest.mark.parametrize("chain", ["kdl-lma", "kdl-nr-jl"])
def test_a_kdl_batch_that_can_be_stopped_solves_as_solve_does(chain, ur5, rng):
    # A batch can always be stopped (Ctrl-C), so KDL runs it in the slices of a run that can be
    # stopped: they must be those of solve(), or LMA loses its successes.
    if chain not in screwik.backends():
        pytest.skip(f"this build has no {chain}")
    solver = screwik.Solver(ur5, chain, max_restarts=0, tol_rot=1e-5,
                            tol_pos=1e-5 * ur5.length_scale)
    targets = reachable_targets(ur5, rng, 40)
    batch = solver.solve_batch(targets, threads=2)
    alone = [solver.solve(target) for target in targets]
    assert batch.converged.mean() > 0.5
    assert list(batch.converged) == [result.converged for result in alone]
    np.testing.assert_array_equal(batch.q, [result.q for result in alone])


def test_batch_equals_single_solves_and_is_the_same_on_one_and_two_threads(ur5, rng):
    # No time budget: the restart bound binds, so results are reproducible bit for bit.
    solver = screwik.Solver(ur5, max_restarts=20)
    targets = reachable_targets(ur5, rng, 150)
    seeds = [None if i % 3 else random_configuration(ur5, rng) for i in range(len(targets))]
    one = solver.solve_batch(targets, seeds=seeds, threads=1)
    two = solver.solve_batch(targets, seeds=seeds, threads=2)
    assert (one.restart > 0).any(), "no target needed a restart: the test shows less"
    np.testing.assert_array_equal(one.q, two.q)
    np.testing.assert_array_equal(one.err_rot, two.err_rot)
    np.testing.assert_array_equal(one.err_pos, two.err_pos)
    np.testing.assert_array_equal(one.iterations, two.iterations)
    np.testing.assert_array_equal(one.restart, two.restart)
    assert one.status == two.status
    for i in range(0, len(targets), 10):
        single = solver.solve(targets[i], seed=seeds[i])
        np.testing.assert_array_equal(single.q, one.q[i])


def test_batch_of_positions_with_quaternions_and_seed_array(ur5, rng):
    solver = screwik.Solver(ur5)
    goals = np.stack([random_configuration(ur5, rng) for _ in range(10)])
    poses = np.stack([ur5.fk(q) for q in goals])
    seven = np.stack([np.concatenate([T[:3, 3], quaternion_wxyz(T[:3, :3])]) for T in poses])
    batch = solver.solve_batch(seven, seeds=goals, threads=2)
    assert batch.converged.all()
    for i in range(10):
        assert_reached(ur5, batch.q[i], poses[i], tol_rot=1e-8)


def test_bad_batches_are_clear_value_errors(ur5, rng):
    solver = screwik.Solver(ur5)
    good = reachable_targets(ur5, rng, 3)
    nan = good.copy()
    nan[1, 0, 3] = np.nan
    skewed = good.copy()
    skewed[2, :3, :3] *= 2
    cases = [
        (dict(targets=good[0]), r"\(N, 4, 4\) array .* got shape \(4, 4\)"),
        (dict(targets=nan), r"targets\[1\] contains NaN"),
        (dict(targets=skewed), r"targets\[2\]: .*SO\(3\)"),
        (dict(targets=good, seeds=np.zeros((3, 5))), r"\(N, dof\) = \(3, 6\)"),
        (dict(targets=good, seeds=[None, None]), "2 entries for 3 targets"),
        (dict(targets=good, seeds=[None, [0, 0, np.nan, 0, 0, 0], None]), r"seeds\[1\]: value 2"),
        (dict(targets=good, threads=0), "threads must be"),
        (dict(targets=good, progress=3), "progress must be callable"),
    ]
    for kwargs, match in cases:
        with pytest.raises(ValueError, match=match):
            solver.solve_batch(**kwargs)


def test_progress_counts_every_target_and_false_stops_the_batch(ur5, rng):
    solver = screwik.Solver(ur5)
    targets = reachable_targets(ur5, rng, 200)
    seen = []
    solver.solve_batch(targets, threads=2, progress=lambda done, total: seen.append((done, total)))
    assert seen == [(k, 200) for k in range(1, 201)]

    stopped = solver.solve_batch(targets, threads=2, progress=lambda done, total: done < 5)
    assert stopped.stopped
    unsolved = [i for i, m in enumerate(stopped.message) if "the batch was stopped" in m]
    assert 0 < len(unsolved) <= 200 - 5
    assert all(stopped.status[i] == "stopped" for i in unsolved)
    assert np.isnan(stopped.q[unsolved]).all()


def test_an_exception_in_progress_stops_the_batch_and_is_raised(ur5, rng):
    calls = []

    def progress(done, total):
        calls.append(done)
        if done == 3:
            raise KeyError("stop here")

    with pytest.raises(KeyError, match="stop here"):
        screwik.Solver(ur5).solve_batch(reachable_targets(ur5, rng, 100), threads=2,
                                        progress=progress)
    assert calls == [1, 2, 3]


def test_two_python_threads_solve_at_once(ur5, rng):
    """Thread A solves a long batch; thread B solves single targets meanwhile. B counts the solves
    it completed while A was inside solve_batch: with the GIL held by A's batch, B could not run
    Python at all between A entering and leaving it (at most one solve straddles the edges)."""
    solver = screwik.Solver(ur5)
    batch_targets = reachable_targets(ur5, rng, 4000)
    single_targets = reachable_targets(ur5, rng, 50)
    barrier = threading.Barrier(2)
    a_inside = threading.Event()
    a_done = threading.Event()
    outcome = {}

    def thread_a():
        barrier.wait()
        a_inside.set()
        outcome["batch"] = solver.solve_batch(batch_targets, threads=2)
        a_done.set()

    def thread_b():
        barrier.wait()
        a_inside.wait()
        inside, results = 0, []
        k = 0
        while not a_done.is_set():
            target = single_targets[k % len(single_targets)]
            result = solver.solve(target)
            results.append((target, result))
            inside += not a_done.is_set()
            k += 1
        outcome["inside"] = inside
        outcome["singles"] = results

    threads = [threading.Thread(target=thread_a), threading.Thread(target=thread_b)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=300)
    assert not any(t.is_alive() for t in threads)
    assert outcome["inside"] >= 3, outcome["inside"]
    assert outcome["batch"].converged.all()
    for i in range(0, len(batch_targets), 100):
        assert_reached(ur5, outcome["batch"].q[i], batch_targets[i])
    for target, result in outcome["singles"]:
        assert result.converged
        assert_reached(ur5, result.q, target)
