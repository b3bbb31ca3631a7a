"""python3 -m screwik.reachability: a coarse UR5 map computed serially, on a 2-worker
LocalCluster and on a scheduler with two workers started here (all on 127.0.0.1, no dashboard)
gives equal arrays; a run killed mid-way and then finished equals an uninterrupted one; the stored
solutions reach their voxel and orientation by FK. Every process started here is killed in a
finally block, and every wait has a timeout."""

import json
import os
import pathlib
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import screwik
from conftest import REPOSITORY, TIME_SCALE, InterruptAfter
from screwik import reachability

VOXELS = 5
ORIENTATIONS = 6
WAIT_S = 120 * TIME_SCALE  # the most any process or cluster of a test is waited for


def assert_maps_equal(a, b):
    keys = ["centers", "reachable_fraction", "manipulability", "reachable", "best_q",
            "best_orientation", "voxel_size", "orientations", "settings"]
    for key in keys:
        if a[key].dtype.kind == "f":
            np.testing.assert_array_equal(a[key], b[key], err_msg=key)  # NaN equals NaN here
        else:
            assert np.array_equal(a[key], b[key]), key


def rotation_matrix(quaternion):
    w, x, y, z = quaternion
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def run_command(*args, timeout=WAIT_S):
    return subprocess.run([sys.executable, "-m", "screwik.reachability", *args],
                          capture_output=True, text=True, timeout=timeout)


def stop(process):
    if process.poll() is None:
        process.terminate()
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait(timeout=10)


@pytest.fixture(scope="module")
def ur5():
    return screwik.load_robot("ur5")


@pytest.fixture(scope="module")
def serial_map(ur5, tmp_path_factory):
    out = tmp_path_factory.mktemp("serial") / "map.npz"
    result = reachability.build_map(ur5, VOXELS, ORIENTATIONS, out, workers=0, chunk_voxels=7,
                                    progress=False)
    with np.load(out) as stored:
        assert_maps_equal(result, stored)
    assert not (out.parent / "map.npz.chunks").exists()
    return result


def test_the_map_holds_the_fields_of_the_issue(serial_map, ur5):
    V, M = VOXELS**3, ORIENTATIONS
    assert serial_map["centers"].shape == (V, 3)
    assert serial_map["reachable_fraction"].shape == (V,)
    assert serial_map["manipulability"].shape == (V,)
    assert serial_map["reachable"].shape == (V, M) and serial_map["reachable"].dtype == bool
    assert serial_map["best_q"].shape == (V, ur5.dof)
    assert serial_map["orientations"].shape == (M, 4)
    settings = json.loads(str(serial_map["settings"]))
    assert settings["chain"] == "lm" and settings["options"]["time_budget_ms"] is None
    assert settings["options"]["max_restarts"] == reachability.DEFAULT_MAX_RESTARTS
    np.testing.assert_array_equal(serial_map["reachable_fraction"],
                                  serial_map["reachable"].mean(1))
    # Neighbouring voxels are one edge apart, z fastest, x slowest.
    centers, size = serial_map["centers"], float(serial_map["voxel_size"])
    np.testing.assert_allclose(centers[1] - centers[0], [0, 0, size])
    np.testing.assert_allclose(centers[VOXELS**2] - centers[0], [size, 0, 0])


def test_stored_solutions_reach_their_voxel_by_fk(serial_map, ur5):
    found = serial_map["best_orientation"] >= 0
    assert 0 < found.sum() < VOXELS**3  # the coarse map has reachable and unreachable voxels
    assert np.all(serial_map["reachable"].any(1) == found)
    tol_pos = 1e-9 * ur5.length_scale
    for v in np.flatnonzero(found):
        q = serial_map["best_q"][v]
        R = rotation_matrix(serial_map["orientations"][serial_map["best_orientation"][v]])
        T = ur5.fk(q)
        assert np.linalg.norm(T[:3, 3] - serial_map["centers"][v]) <= 10 * tol_pos
        assert np.linalg.norm(T[:3, :3] - R) <= 1e-8
        assert serial_map["manipulability"][v] == ur5.jacobian_measures(q)[0]
    assert np.all(np.isnan(serial_map["best_q"][~found]))
    assert np.all(np.isnan(serial_map["manipulability"][~found]))
    # A corner of the box is farther from the base than the arm reaches (sum of its links).
    assert np.linalg.norm(serial_map["centers"][0]) > 425 + 392 + 109 + 95 + 82 + 89
    assert serial_map["reachable_fraction"][0] == 0.0


def test_orientations_are_a_deterministic_near_uniform_set():
    q = reachability.orientation_set(200)
    np.testing.assert_array_equal(q, reachability.orientation_set(200))
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, rtol=0, atol=1e-15)
    assert np.all(q[:, 0] >= 0)
    # Near-uniform: no two closer than a third of the spacing of a uniform grid of 200 cells
    # (on SO(3), volume pi**2 in the angle metric), and E[R] of the uniform measure is 0.
    cosine = np.abs(q @ q.T) - 2 * np.eye(len(q))
    nearest = 2 * np.arccos(np.minimum(cosine.max(1), 1.0))
    assert nearest.min() > (np.pi**2 / 200) ** (1 / 3) / 3
    mean = np.mean([rotation_matrix(quaternion) for quaternion in q], 0)
    assert np.abs(mean).max() < 0.05


@pytest.mark.parametrize("workers", [1, 2])
def test_a_local_cluster_map_equals_the_serial_map(workers, serial_map, ur5, tmp_path):
    out = tmp_path / "map.npz"
    result = reachability.build_map(ur5, VOXELS, ORIENTATIONS, out, workers=workers,
                                    chunk_voxels=4, progress=False)
    assert_maps_equal(result, serial_map)


def test_a_scheduler_and_two_worker_processes_give_the_same_map(serial_map, tmp_path):
    scheduler_file = tmp_path / "scheduler.json"
    processes = []
    try:
        processes.append(subprocess.Popen(
            [sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1",
             "--port", "0", "--no-dashboard", "--scheduler-file", str(scheduler_file)],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        for _ in range(2):
            processes.append(subprocess.Popen(
                [sys.executable, "-m", "distributed.cli.dask_worker", "--scheduler-file",
                 str(scheduler_file), "--host", "127.0.0.1", "--nthreads", "1", "--no-nanny",
                 "--no-dashboard"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        from dask.distributed import Client

        deadline = time.monotonic() + WAIT_S
        address = None
        while address is None:
            assert time.monotonic() < deadline and processes[0].poll() is None
            time.sleep(0.1)
            try:  # written once the scheduler listens; may be read while being written
                address = json.loads(scheduler_file.read_text())["address"]
            except (OSError, ValueError, KeyError):
                pass
        assert address.startswith("tcp://127.0.0.1:")
        with Client(address, timeout="30s") as client:
            client.wait_for_workers(2, timeout=WAIT_S)
        out = tmp_path / "map.npz"
        run = run_command("--robot", "ur5", "--voxels", str(VOXELS), "--orientations",
                          str(ORIENTATIONS), "--out", str(out), "--scheduler", address,
                          "--chunk-voxels", "9")
        assert run.returncode == 0, run.stderr
        assert "14/14 chunks" in run.stderr  # 125 voxels in chunks of 9
        with np.load(out) as stored:
            assert_maps_equal(stored, serial_map)
    finally:
        for process in reversed(processes):
            stop(process)


# A serial run of one voxel per chunk with many restarts, so that it is still going when it is
# killed or interrupted (a sanitized build is slow enough with fewer).
SLOW_RUN = ["--robot", "ur5", "--voxels", str(VOXELS), "--orientations", "8", "--workers", "0",
            "--chunk-voxels", "1", "--max-restarts", str(int(300 / TIME_SCALE))]


def chunks_in(folder):
    return len(list(folder.glob("chunk-*[0-9].npz")))


def stopped_after_three_chunks(out, signal_number):
    """Runs SLOW_RUN to out, sends it signal_number once 3 chunks are on disk, and returns its exit
    status and stderr."""
    process = subprocess.Popen([sys.executable, "-m", "screwik.reachability", *SLOW_RUN, "--out",
                                str(out)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                               text=True)
    try:
        deadline = time.monotonic() + WAIT_S
        while chunks_in(pathlib.Path(str(out) + ".chunks")) < 3:
            assert process.poll() is None, "the run ended before it could be stopped"
            assert time.monotonic() < deadline
            time.sleep(0.005)
        process.send_signal(signal_number)
        _, stderr = process.communicate(timeout=WAIT_S)
    finally:
        stop(process)
    return process.returncode, stderr


def test_a_killed_run_resumes_to_the_uninterrupted_map(ur5, tmp_path):
    out = tmp_path / "map.npz"
    chunks = tmp_path / "map.npz.chunks"
    stopped_after_three_chunks(out, signal.SIGKILL)
    assert not out.exists(), "the run finished before it was killed"
    before = chunks_in(chunks)
    assert 3 <= before < VOXELS**3

    finish = run_command(*SLOW_RUN, "--out", str(out))
    assert finish.returncode == 0, finish.stderr
    resumed = int(finish.stderr.split("resuming, ")[1].split(" of ")[0])
    assert before <= resumed < VOXELS**3
    assert not chunks.exists()

    whole = tmp_path / "whole.npz"
    again = run_command(*SLOW_RUN, "--out", str(whole), "--quiet")
    assert again.returncode == 0, again.stderr
    with np.load(out) as a, np.load(whole) as b:
        assert_maps_equal(a, b)


def test_a_resume_with_other_settings_is_refused(ur5, tmp_path):
    out = tmp_path / "map.npz"
    folder = tmp_path / "map.npz.chunks"
    folder.mkdir()
    (folder / "state.json").write_text(json.dumps({"settings": {}, "chunks": 1}))
    with pytest.raises(ValueError, match="other settings"):
        reachability.build_map(ur5, 2, 2, out, workers=0, progress=False)


def test_bad_arguments_are_clear_errors(tmp_path):
    run = run_command("--robot", "no-such-robot", "--voxels", "2", "--orientations", "2",
                      "--out", str(tmp_path / "m.npz"), "--workers", "0")
    assert run.returncode == 2 and "no-such-robot" in run.stderr
    run = run_command("--robot", "ur5", "--voxels", "0", "--orientations", "2", "--out",
                      str(tmp_path / "m.npz"), "--workers", "0")
    assert run.returncode == 2 and "--voxels must be at least 1" in run.stderr
    run = run_command("--robot", "ur5", "--voxels", "2", "--orientations", "0", "--out",
                      str(tmp_path / "m.npz"), "--workers", "0")
    assert run.returncode == 2 and "orientation count must be at least 1" in run.stderr
    assert not os.path.exists(tmp_path / "m.npz")


def test_the_plot_is_written(serial_map, tmp_path):
    path = tmp_path / "map.png"
    reachability.plot_map(serial_map, path)
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


class _Interrupted(Exception):
    pass


def _failing_after(calls):
    """solve_chunk that solves `calls` chunks, then raises _Interrupted (a run that fails)."""
    real = reachability.solve_chunk
    count = [0]

    def solve(*args):
        if count[0] == calls:
            raise _Interrupted()
        count[0] += 1
        return real(*args)

    return solve


def _counting():
    real = reachability.solve_chunk
    calls = []

    def solve(*args):
        calls.append(1)
        return real(*args)

    return solve, calls


def _partial_run(ur5, out, monkeypatch, chunks=2):
    """A serial run of 3**3 voxels in chunks of 4 that fails after `chunks` chunks."""
    monkeypatch.setattr(reachability, "solve_chunk", _failing_after(chunks))
    with pytest.raises(_Interrupted):
        reachability.build_map(ur5, 3, 4, out, workers=0, chunk_voxels=4, progress=False)
    monkeypatch.undo()
    folder = out.parent / (out.name + ".chunks")
    assert sorted(p.name for p in folder.glob("chunk-*")) == \
        [f"chunk-{i:06d}.npz" for i in range(chunks)]
    return folder


def test_a_truncated_chunk_is_named_before_any_solving(ur5, tmp_path, monkeypatch):
    out = tmp_path / "map.npz"
    folder = _partial_run(ur5, out, monkeypatch)
    chunk = folder / "chunk-000001.npz"
    chunk.write_bytes(chunk.read_bytes()[:200])
    solve, calls = _counting()
    monkeypatch.setattr(reachability, "solve_chunk", solve)
    with pytest.raises(ValueError, match=r"chunk-000001\.npz: unreadable chunk"):
        reachability.build_map(ur5, 3, 4, out, workers=0, chunk_voxels=4, progress=False)
    assert calls == []


def test_a_changed_chunk_fails_its_hash_before_any_solving(ur5, tmp_path, monkeypatch):
    out = tmp_path / "map.npz"
    folder = _partial_run(ur5, out, monkeypatch)
    chunk = folder / "chunk-000000.npz"
    with np.load(chunk) as data:
        arrays = {key: data[key] for key in data.files}
    arrays["reachable"] = ~arrays["reachable"]  # valid shapes, other values
    np.savez(chunk, **arrays)
    solve, calls = _counting()
    monkeypatch.setattr(reachability, "solve_chunk", solve)
    with pytest.raises(ValueError, match=r"chunk-000000\.npz: its content does not match"):
        reachability.build_map(ur5, 3, 4, out, workers=0, chunk_voxels=4, progress=False)
    assert calls == []
    # Intact chunks are resumed from: chunk 0 removed, chunk 1 kept, the 6 not on disk are solved
    # (7 in all).
    chunk.unlink()
    result = reachability.build_map(ur5, 3, 4, out, workers=0, chunk_voxels=4, progress=False)
    assert len(calls) == 6
    whole = reachability.build_map(ur5, 3, 4, tmp_path / "whole.npz", workers=0, chunk_voxels=4,
                                   progress=False)
    assert_maps_equal(result, whole)


def test_a_run_that_fails_before_its_first_chunk_blocks_no_later_run(ur5, tmp_path,
                                                                      monkeypatch):
    out = tmp_path / "map.npz"
    monkeypatch.setattr(reachability, "solve_chunk", _failing_after(0))
    with pytest.raises(_Interrupted):
        reachability.build_map(ur5, 2, 2, out, workers=0, progress=False)
    monkeypatch.undo()
    assert not (tmp_path / "map.npz.chunks" / "state.json").exists()
    # Other settings, the same output: not refused.
    reachability.build_map(ur5, 2, 3, out, workers=0, max_restarts=2, progress=False)
    assert out.exists()


def test_ctrl_c_stops_a_serial_map_within_its_chunk(ur5, tmp_path, monkeypatch):
    # One chunk of 4**3 voxels x 8 orientations: the interrupt must stop the solve_batch of that
    # chunk, not wait for its end. accept counts the queries solved.
    real = reachability._solver
    interrupt = InterruptAfter(3)

    class Counted:
        def __init__(self, solver):
            self.solver, self.robot = solver, solver.robot

        def solve_batch(self, targets, threads):
            return self.solver.solve_batch(targets, threads=threads, accept=interrupt.accept)

    monkeypatch.setattr(reachability, "_solver", lambda *args: Counted(real(*args)))
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        with pytest.raises(KeyboardInterrupt):
            with interrupt:
                reachability.build_map(ur5, 4, 8, tmp_path / "map.npz", workers=0,
                                       chunk_voxels=64, max_restarts=200, progress=False)
    finally:
        signal.signal(signal.SIGINT, previous)
    assert 3 <= interrupt.calls() < 50  # of the 204 an uninterrupted run solves
    assert not (tmp_path / "map.npz").exists()
    assert not (tmp_path / "map.npz.chunks" / "state.json").exists()


def test_two_runs_on_one_scheduler_get_their_own_maps(serial_map, ur5, tmp_path):
    # Two runs at once, of the same grid with other restarts, on a scheduler and two workers
    # started here; each must get its own map, equal to its serial one.
    runs = {"few": {"max_restarts": 0}, "many": {"max_restarts": 10}}
    serial = {"many": serial_map,
              "few": reachability.build_map(ur5, VOXELS, ORIENTATIONS, tmp_path / "few-serial.npz",
                                            workers=0, progress=False, **runs["few"])}
    assert serial["few"]["reachable"].sum() < serial["many"]["reachable"].sum()
    results, errors = {}, []

    def run(name, address):
        try:
            results[name] = reachability.build_map(
                ur5, VOXELS, ORIENTATIONS, tmp_path / f"{name}.npz", scheduler=address,
                chunk_voxels=4,
                progress=False, **runs[name])
        except Exception as error:  # reported below, on the test's thread
            errors.append(error)

    from dask.distributed import LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=False, protocol="tcp://",
                      host="127.0.0.1",
                      dashboard_address=None) as cluster:
        threads = [threading.Thread(target=run, args=(name, cluster.scheduler_address))
                   for name in runs]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join(timeout=WAIT_S)
        assert not any(thread.is_alive() for thread in threads)
    assert errors == []
    for name in runs:
        assert_maps_equal(results[name], serial[name])
        settings = json.loads(str(results[name]["settings"]))
        assert settings["options"]["max_restarts"] == runs[name]["max_restarts"]


def test_ctrl_c_ends_the_command_with_130_keeping_its_chunks(tmp_path):
    out = tmp_path / "map.npz"
    status, stderr = stopped_after_three_chunks(out, signal.SIGINT)
    assert status == 130, stderr
    assert "interrupted" in stderr and "Traceback" not in stderr
    assert not out.exists()
    assert 3 <= chunks_in(tmp_path / "map.npz.chunks") < VOXELS**3
    assert (tmp_path / "map.npz.chunks" / "state.json").exists()


def test_a_tip_tool_and_base_pose_choose_the_robot_mapped(tmp_path):
    if not screwik.urdf_support():
        pytest.skip("built without URDF support")
    urdf = str(REPOSITORY / "tests" / "data" / "robots" / "z1.urdf")
    tool = "0 0 0.1 1 0 0 0"
    base = "1 0 0 0 0 0 1"
    out = tmp_path / "z1.npz"
    assert reachability.main(["--robot", urdf, "--tip", "link06", "--tool", tool, "--base-pose",
                              base, "--voxels", "1", "--orientations", "1", "--out", str(out),
                              "--workers", "0", "--quiet"]) == 0
    robot = (screwik.load_robot(urdf, tip="link06").with_tool([0, 0, 0.1, 1, 0, 0, 0])
             .with_base([1, 0, 0, 0, 0, 0, 1]))
    with np.load(out) as result:
        settings = json.loads(str(result["settings"]))
        assert result["best_q"].shape == (1, 6)
    assert settings["model_sha256"] == robot.model_sha256()
    run = run_command("--robot", urdf, "--tip", "link06", "--tool", "0 0 0.1", "--voxels", "1",
                      "--orientations", "1", "--out", str(out), "--workers", "0")
    assert run.returncode == 2 and "--tool takes 7 numbers" in run.stderr
