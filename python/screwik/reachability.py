"""A reachability (capability) map of a robot, computed on Dask (Zacharias et al. 2007).

    python3 -m screwik.reachability --robot R --voxels K --orientations M --out map.npz
        [--base LINK] [--tip LINK] [--tool "x y z qw qx qy qz"] [--base-pose "x y z qw qx qy qz"]
        [--workers W | --scheduler tcp://host:port] [--plot map.png]

--base and --tip choose a URDF's chain (`screwik info --robot R` lists its links and leaves);
--tool and --base-pose are the offsets of Robot.with_tool and Robot.with_base, in the model's
length unit, and the map is then of the tool, in the world frame.

The robot's workspace box (a cube, see workspace_box) is divided into K**3 voxels. At each voxel
centre, M tool orientations (orientation_set: a deterministic, near-uniform set on SO(3)) are
solved for, each from the robot's nominal configuration with restarts bounded by count and no
time budget, so that a query's answer depends on its target alone: a serial run, a 1-worker run
and a W-worker run give equal arrays.

Work goes out in chunks of voxels (solve_chunk); each worker builds its solver once, from the
robot's model text (JSON), and needs only this package importable. On Dask, a run's tasks are
named by the hash of its settings and a token of its own, so runs sharing a scheduler never share
a task. Every chunk is written to <out>.chunks/ as it completes, with the SHA-256 of its content
and of the run's settings, so a run that is interrupted (Ctrl-C: exit status 130) resumes where it
stopped when started again with the same arguments: every chunk already there is checked first,
before any solving, and a truncated, changed or foreign one is an error naming its file. The map
is assembled into <out> at the end and the chunks removed.

The .npz holds (V = K**3 voxels, n joints):
    centers             (V, 3)  voxel centres, in the robot's length unit; voxel v = (i*K + j)*K + k
                                for the indices i, j, k along x, y, z
    reachable_fraction  (V,)    fraction of the M orientations solved (the capability map)
    manipulability      (V,)    the best Robot.jacobian_measures manipulability over the solved
                                orientations (unit-invariant); NaN where none was solved
    reachable           (V, M)  bool, orientation m solved at voxel v
    best_q              (V, n)  the solution at the orientation of best manipulability; NaN rows
                                where none was solved
    best_orientation    (V,)    that orientation's index, -1 where none was solved
    voxel_size          ()      the voxels' edge length
    orientations        (M, 4)  the unit quaternions w, x, y, z (w >= 0)
    settings            ()      a JSON string: robot, solver chain and options, seed, grid
"""

import argparse
import hashlib
import json
import math
import os
import pathlib
import sys
import time
import uuid
import zipfile

import numpy as np

import screwik

# Alexa, "Super-Fibonacci Spirals: Fast, Low-Discrepancy Sampling of SO(3)", CVPR 2022: phi is
# sqrt(2) and psi the real root of psi**4 = psi + 4.
_SPIRAL_PHI = math.sqrt(2.0)
_SPIRAL_PSI = 1.533751168755204288118041

# Configurations sampled to find the workspace box, and the margin added to each side of the
# sampled extent (sampling finds a little less than the true reach).
_BOX_SAMPLES = 20000
_BOX_MARGIN = 0.05

DEFAULT_CHAIN = "lm"
DEFAULT_MAX_RESTARTS = 10
DEFAULT_RANDOM_SEED = 1
DEFAULT_CHUNK_VOXELS = 32


def orientation_set(count):
    """(count, 4) unit quaternions w, x, y, z: the super-Fibonacci spiral of Alexa (2022), a
    deterministic low-discrepancy sample of SO(3) under its uniform (Haar) measure. Each is
    turned to w >= 0 (q and -q are the same rotation)."""
    if count < 1:
        raise ValueError(f"the orientation count must be at least 1, got {count}")
    s = np.arange(count) + 0.5
    r = np.sqrt(s / count)
    R = np.sqrt(1.0 - s / count)
    alpha = 2.0 * np.pi * s / _SPIRAL_PHI
    beta = 2.0 * np.pi * s / _SPIRAL_PSI
    q = np.stack([r * np.sin(alpha), r * np.cos(alpha), R * np.sin(beta), R * np.cos(beta)], 1)
    q[q[:, 0] < 0] *= -1.0
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def workspace_box(robot):
    """(lower corner (3,), edge length): a cube around the tool positions of _BOX_SAMPLES
    configurations drawn uniformly within the limits (a fixed generator, so always the same), its
    edge the largest extent plus _BOX_MARGIN of it on each side. A revolute joint without limits
    is sampled over [-pi, pi]; a prismatic one without limits has no bounded workspace."""
    model = json.loads(robot.model_json())
    limits = robot.limits.copy()
    for i, joint in enumerate(model["joints"]):
        if not np.all(np.isfinite(limits[i])):
            if joint["type"] != "revolute":
                raise ValueError(f"robot '{robot.name}': joint '{joint['name']}' is prismatic "
                                 "without limits, so its workspace has no bounding box")
            limits[i] = (-np.pi, np.pi)
    rng = np.random.default_rng(0)
    qs = rng.uniform(limits[:, 0], limits[:, 1], size=(_BOX_SAMPLES, robot.dof))
    positions = np.array([robot.fk(q)[:3, 3] for q in qs])
    low, high = positions.min(0), positions.max(0)
    edge = (high - low).max() * (1.0 + 2.0 * _BOX_MARGIN)
    if edge <= 0.0:
        raise ValueError(f"robot '{robot.name}': the tool does not move, no workspace to map")
    return (low + high) / 2.0 - edge / 2.0, float(edge)


def voxel_centers(lower, edge, voxels):
    """(voxels**3, 3) centres of the cube [lower, lower + edge] cut in `voxels` per axis, x
    slowest and z fastest."""
    size = edge / voxels
    index = np.indices((voxels,) * 3).reshape(3, -1).T
    return np.asarray(lower) + (index + 0.5) * size


# The solver each worker process builds once per (model, chain, options).
_SOLVERS = {}


def _solver(model_text, chain, options):
    key = (hashlib.sha256(model_text.encode()).hexdigest(), chain,
           json.dumps(options, sort_keys=True))
    if key not in _SOLVERS:
        robot = screwik.robot_from_model_text(model_text)
        _SOLVERS[key] = screwik.Solver(robot, chain, **options)
    return _SOLVERS[key]


def solve_chunk(model_text, chain, options, centers, quaternions):
    """The map's entries for some voxels: every centre with every orientation, solved from the
    nominal configuration on one thread. Returns a dict of reachable (c, M), manipulability (c,),
    best_q (c, n) and best_orientation (c,), as in the .npz."""
    solver = _solver(model_text, chain, options)
    robot = solver.robot
    c, m = len(centers), len(quaternions)
    targets = np.concatenate([np.repeat(centers, m, 0), np.tile(quaternions, (c, 1))], 1)
    batch = solver.solve_batch(targets, threads=1)
    reachable = batch.converged.reshape(c, m)
    measure = np.full(c * m, -np.inf)
    for i in np.flatnonzero(batch.converged):
        measure[i] = robot.jacobian_measures(batch.q[i])[0]
    measure = measure.reshape(c, m)
    best = np.argmax(measure, 1)  # the first of equal ones
    found = reachable.any(1)
    q = batch.q.reshape(c, m, robot.dof)[np.arange(c), best]
    return {
        "reachable": reachable,
        "manipulability": np.where(found, measure[np.arange(c), best], np.nan),
        "best_q": np.where(found[:, None], q, np.nan),
        "best_orientation": np.where(found, best, -1),
    }


class _Progress:
    """A progress line on stderr: redrawn in place on a terminal, else one line per 10 %."""

    def __init__(self, total, done, enabled):
        self.total, self.done, self.enabled = total, done, enabled
        self.start = time.monotonic()
        self.tty = sys.stderr.isatty()
        self.first = done
        self.shown_decile = -1
        self.show()

    def advance(self):
        self.done += 1
        self.show()

    def show(self):
        if not self.enabled:
            return
        fraction = self.done / self.total if self.total else 1.0
        decile = int(10 * fraction)
        if not self.tty and decile == self.shown_decile and self.done < self.total:
            return
        self.shown_decile = decile
        elapsed = time.monotonic() - self.start
        left = ""
        if self.done > self.first and self.done < self.total:
            rate = elapsed / (self.done - self.first)
            left = f", about {rate * (self.total - self.done):.0f} s left"
        width = 30
        bar = "#" * int(width * fraction) + "." * (width - int(width * fraction))
        line = (f"reachability [{bar}] {self.done}/{self.total} chunks, {elapsed:.1f} s"
                f"{left}")
        end = "\n" if not self.tty or self.done == self.total else ""
        sys.stderr.write(("\r" if self.tty else "") + line + end)
        sys.stderr.flush()


def _write_npz(path, arrays):
    """Writes arrays to path through a temporary file, so that a reader never sees half a file."""
    path = pathlib.Path(path)
    temporary = path.with_name(path.name + ".partial.npz")
    np.savez(temporary, **arrays)
    os.replace(temporary, path)


def _content_sha256(arrays):
    """SHA-256 of the arrays: each one's name, dtype, shape and bytes, in the order of the names."""
    digest = hashlib.sha256()
    for key in sorted(arrays):
        array = np.ascontiguousarray(arrays[key])
        digest.update(f"{key}:{array.dtype.str}:{array.shape};".encode())
        digest.update(array.tobytes())
    return digest.hexdigest()


class _ChunkStore:
    """<out>.chunks/: chunk-NNNNNN.npz, one per chunk, each with the SHA-256 of the run's state
    (run_sha256) and of its own content (sha256), and state.json (what the run computes), written
    with the first chunk, so that a run that fails before it leaves nothing that refuses the
    next one."""

    def __init__(self, out, state):
        self.folder = pathlib.Path(str(out) + ".chunks")
        self.state = state
        self.state_file = self.folder / "state.json"
        self.run_sha256 = hashlib.sha256(json.dumps(state, sort_keys=True).encode()).hexdigest()
        if self.state_file.exists():
            try:
                stored = json.loads(self.state_file.read_text())
            except (OSError, ValueError) as error:
                raise ValueError(f"{self.state_file}: unreadable ({error}); delete {self.folder} "
                                 "to start again") from error
            if stored != state:
                raise ValueError(f"{self.folder} holds the chunks of a run with other settings "
                                 f"({self.state_file}); delete it, or use another --out")

    def path(self, index):
        return self.folder / f"chunk-{index:06d}.npz"

    def done(self, count):
        return [i for i in range(count) if self.path(i).exists()]

    def write(self, index, arrays):
        self.folder.mkdir(parents=True, exist_ok=True)
        stored = dict(arrays, run_sha256=np.array(self.run_sha256))
        _write_npz(self.path(index), dict(stored, sha256=np.array(_content_sha256(stored))))
        if not self.state_file.exists():
            self.state_file.write_text(json.dumps(self.state, sort_keys=True, indent=1))

    def read(self, index, voxels, orientations, dof):
        """The chunk's arrays, checked: readable, every field of its shape, of this run's settings
        and unchanged since it was written (its SHA-256); else ValueError naming the file."""
        path = self.path(index)
        again = "delete it to solve it again"
        try:
            with np.load(path) as data:
                arrays = {key: data[key] for key in data.files}
        except (OSError, ValueError, EOFError, zipfile.BadZipFile) as error:
            raise ValueError(f"{path}: unreadable chunk ({type(error).__name__}: {error}); "
                             f"{again}") from error
        expected = {"reachable": (voxels, orientations), "manipulability": (voxels,),
                    "best_q": (voxels, dof), "best_orientation": (voxels,), "run_sha256": (),
                    "sha256": ()}
        for key, shape in expected.items():
            if key not in arrays or arrays[key].shape != shape:
                raise ValueError(f"{path}: field '{key}' missing or not of shape {shape}; {again}")
        stored = str(arrays.pop("sha256"))
        if _content_sha256(arrays) != stored:
            raise ValueError(f"{path}: its content does not match its SHA-256 (the file was "
                             f"changed after it was written); {again}")
        if str(arrays.pop("run_sha256")) != self.run_sha256:
            raise ValueError(f"{path}: a chunk of a run with other settings; {again}, or use "
                             "another --out")
        return arrays

    def remove(self):
        """Removes the folder: the chunks, any chunk a killed run left half-written, the state."""
        for path in self.folder.glob("chunk-*"):
            path.unlink()
        self.state_file.unlink(missing_ok=True)
        self.folder.rmdir()


def _run_serial(jobs, on_done):
    for index, args in jobs:
        on_done(index, solve_chunk(*args))


def _run_dask(jobs, on_done, workers, scheduler, key_prefix):
    """Each job is submitted under key_prefix + its index: a prefix of its own keeps a run's tasks
    apart from those of any other run on the same scheduler (the scheduler takes a key it already
    holds for the same task)."""
    from dask.distributed import Client, LocalCluster, as_completed

    cluster = None
    if scheduler is None:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               host="127.0.0.1", dashboard_address=None)
        client = Client(cluster)
    else:
        client = Client(scheduler, timeout="30s")
    try:
        futures = {}
        for index, args in jobs:
            future = client.submit(solve_chunk, *args, key=f"{key_prefix}{index}", pure=False)
            futures[future] = index
        try:
            for future in as_completed(futures):
                on_done(futures.pop(future), future.result())  # popped: its result is freed
        except BaseException:  # KeyboardInterrupt too: the scheduler drops the tasks not done
            client.cancel(list(futures))
            raise
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def build_map(robot, voxels, orientations, out, workers=0, scheduler=None, chain=DEFAULT_CHAIN,
              max_restarts=DEFAULT_MAX_RESTARTS, random_seed=DEFAULT_RANDOM_SEED,
              chunk_voxels=DEFAULT_CHUNK_VOXELS, progress=True):
    """Computes the map of robot (a screwik.Robot) and writes it to out (see the module's
    docstring); returns its arrays. workers=0 solves in this process, without Dask; workers=W
    on a LocalCluster of W one-thread worker processes on 127.0.0.1; scheduler='tcp://h:p' on
    an existing cluster (workers then ignored). Chunks already in <out>.chunks/ from an
    interrupted run with the same settings are not solved again."""
    if voxels < 1:
        raise ValueError(f"--voxels must be at least 1, got {voxels}")
    if chunk_voxels < 1:
        raise ValueError(f"--chunk-voxels must be at least 1, got {chunk_voxels}")
    if scheduler is None and workers < 0:
        raise ValueError(f"--workers must be at least 0, got {workers}")
    model_text = robot.model_json()
    quaternions = orientation_set(orientations)
    lower, edge = workspace_box(robot)
    centers = voxel_centers(lower, edge, voxels)
    # Restarts bound every solve and there is no time budget: the result of a query is a
    # function of its target alone, whichever worker solves it, in whatever order.
    solver = screwik.Solver(robot, chain, max_restarts=max_restarts, random_seed=random_seed)
    options = solver.options
    settings = {
        "robot": robot.name,
        "length_unit": robot.length_unit,
        "model_sha256": robot.model_sha256(),
        "chain": solver.name,
        "options": options,
        "seed": "nominal_configuration",
        "voxels_per_axis": voxels,
        "box_lower": lower.tolist(),
        "box_edge": edge,
        "orientations": orientations,
        "orientation_set": "super-Fibonacci spiral (Alexa 2022), w >= 0",
        "reachable": "SolveResult.converged",
        "manipulability": "Robot.jacobian_measures (scaled body Jacobian)",
    }
    count = math.ceil(len(centers) / chunk_voxels)
    store = _ChunkStore(out, {"settings": settings, "chunk_voxels": chunk_voxels,
                              "chunks": count})
    bounds = [(i * chunk_voxels, min(len(centers), (i + 1) * chunk_voxels)) for i in range(count)]
    done = set(store.done(count))
    # Every chunk already on disk is checked before any solving, so a bad one fails at once.
    for i in sorted(done):
        store.read(i, bounds[i][1] - bounds[i][0], orientations, robot.dof)
    jobs = [(i, (model_text, solver.name, options, centers[a:b], quaternions))
            for i, (a, b) in enumerate(bounds) if i not in done]
    if done and progress:
        sys.stderr.write(f"reachability: resuming, {len(done)} of {count} chunks already in "
                         f"{store.folder}\n")
    bar = _Progress(count, len(done), progress)

    def on_done(index, arrays):
        store.write(index, arrays)
        bar.advance()

    if jobs:
        if scheduler is None and workers == 0:
            _run_serial(jobs, on_done)
        else:
            # The run's settings (their hash) and a token of its own name its tasks.
            _run_dask(jobs, on_done, workers, scheduler,
                      f"screwik-reachability-{store.run_sha256[:16]}-{uuid.uuid4().hex}-")
    chunks = [store.read(i, b - a, orientations, robot.dof) for i, (a, b) in enumerate(bounds)]
    arrays = {key: np.concatenate([chunk[key] for chunk in chunks]) for key in chunks[0]}
    reachable = arrays["reachable"]
    result = {
        "centers": centers,
        "reachable_fraction": reachable.mean(1),
        "manipulability": arrays["manipulability"],
        "reachable": reachable,
        "best_q": arrays["best_q"],
        "best_orientation": arrays["best_orientation"],
        "voxel_size": np.float64(edge / voxels),
        "orientations": quaternions,
        "settings": np.array(json.dumps(settings, sort_keys=True)),
    }
    _write_npz(out, result)
    store.remove()
    return result


def plot_map(result, path, slices=3):
    """Draws slices of the map, the reachable fraction above and the best manipulability below:
    `slices` horizontal (z) slices evenly spaced through the box, then the vertical x-z slice
    through the middle. Saved to path (any matplotlib format; the Agg backend, no display)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    centers = result["centers"]
    voxels = round(len(centers) ** (1.0 / 3.0))
    settings = json.loads(str(result["settings"]))
    unit = settings["length_unit"]
    size = float(result["voxel_size"])
    axis_values = [centers[:, d].reshape((voxels,) * 3) for d in range(3)]
    spans = [[centers[:, d].min() - size / 2, centers[:, d].max() + size / 2] for d in range(3)]
    cubes = [result["reachable_fraction"].reshape((voxels,) * 3),
             result["manipulability"].reshape((voxels,) * 3)]
    layers = np.unique(np.linspace(0, voxels - 1, slices + 2).round().astype(int)[1:-1])
    middle = voxels // 2
    # (title, the slice of a cube as an image with rows along the vertical axis, that axis)
    views = [(f"z = {axis_values[2][0, 0, k]:.0f} {unit}", lambda c, k=k: c[:, :, k].T, 1)
             for k in layers]
    views.append((f"y = {axis_values[1][0, middle, 0]:.0f} {unit}",
                  lambda c: c[:, middle, :].T, 2))
    top = np.nanmax(cubes[1]) if np.isfinite(cubes[1]).any() else 1.0
    figure, axes = plt.subplots(2, len(views), figsize=(2.6 * len(views) + 1.2, 5.4),
                                squeeze=False, constrained_layout=True)
    for row, (cube, label, vmax) in enumerate(
            zip(cubes, ["reachable fraction", "best manipulability"], [1.0, top])):
        for column, (title, view, vertical) in enumerate(views):
            axis = axes[row, column]
            image = axis.imshow(view(cube), origin="lower", extent=spans[0] + spans[vertical],
                                vmin=0.0, vmax=vmax, cmap="viridis", interpolation="nearest")
            axis.set_title(title, fontsize=9)
            axis.set_xlabel(f"x ({unit})", fontsize=8)
            axis.set_ylabel(f"{'xyz'[vertical]} ({unit})", fontsize=8)
            axis.tick_params(labelsize=7)
        figure.colorbar(image, ax=axes[row, :].tolist(), label=label, shrink=0.9)
    figure.suptitle(f"{settings['robot']}: {voxels}\u00b3 voxels \u00d7 "
                    f"{settings['orientations']} orientations", fontsize=10)
    figure.savefig(path, dpi=80)
    plt.close(figure)


def pose_argument(text, option):
    """The 7 numbers "x y z qw qx qy qz" of --tool or --base-pose, or ValueError naming it."""
    try:
        values = [float(v) for v in text.replace(",", " ").split()]
    except ValueError:
        raise ValueError(f"{option} takes 7 numbers \"x y z qw qx qy qz\", got {text!r}") from None
    if len(values) != 7:
        raise ValueError(f"{option} takes 7 numbers \"x y z qw qx qy qz\", got {len(values)}")
    return values


def load_robot(args):
    """The robot of --robot, --base and --tip, with the offsets of --tool and --base-pose."""
    robot = screwik.load_robot(args.robot, base=args.base, tip=args.tip)
    if args.tool:
        robot = robot.with_tool(pose_argument(args.tool, "--tool"))
    if args.base_pose:
        robot = robot.with_base(pose_argument(args.base_pose, "--base-pose"))
    return robot


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="python3 -m screwik.reachability",
        description="A reachability (capability) map of a robot's workspace, on Dask: per voxel, "
                    "the fraction of M orientations solved and the best manipulability.")
    parser.add_argument("--robot", required=True,
                        help="built-in robot name, JSON model file or URDF file")
    parser.add_argument("--base", help="URDF: the link the chain starts from (default: the root)")
    parser.add_argument("--tip", help="URDF: the link the chain ends at (default: the one leaf "
                                      "below the base; `screwik info` lists the leaves)")
    parser.add_argument("--tool", help='the tool offset from the tip link, "x y z qw qx qy qz"')
    parser.add_argument("--base-pose", help='the base link\'s pose in the world frame, '
                                           '"x y z qw qx qy qz"')
    parser.add_argument("--voxels", type=int, required=True, help="K: voxels per axis (K**3)")
    parser.add_argument("--orientations", type=int, required=True,
                        help="M: tool orientations per voxel")
    parser.add_argument("--out", required=True, type=pathlib.Path, help="the .npz to write")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                       help="W: LocalCluster workers on 127.0.0.1, one thread each (default: "
                            "the cores); 0 solves in this process, without Dask")
    where.add_argument("--scheduler", help="tcp://host:port of an existing Dask cluster")
    parser.add_argument("--chain", default=DEFAULT_CHAIN, help="the solver chain (default lm)")
    parser.add_argument("--max-restarts", type=int, default=DEFAULT_MAX_RESTARTS,
                        help=f"restarts per query (default {DEFAULT_MAX_RESTARTS})")
    parser.add_argument("--random-seed", type=int, default=DEFAULT_RANDOM_SEED,
                        help=f"seeds every query's restarts (default {DEFAULT_RANDOM_SEED})")
    parser.add_argument("--chunk-voxels", type=int, default=DEFAULT_CHUNK_VOXELS,
                        help=f"voxels per chunk of work (default {DEFAULT_CHUNK_VOXELS})")
    parser.add_argument("--plot", type=pathlib.Path, help="also draw slices of the map here")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)
    try:
        robot = load_robot(args)
        start = time.monotonic()
        cpu = time.process_time()
        result = build_map(robot, args.voxels, args.orientations, args.out, workers=args.workers,
                           scheduler=args.scheduler, chain=args.chain,
                           max_restarts=args.max_restarts, random_seed=args.random_seed,
                           chunk_voxels=args.chunk_voxels, progress=not args.quiet)
        if args.plot:
            plot_map(result, args.plot)
    except (ValueError, OSError) as error:
        parser.exit(2, f"{parser.prog}: error: {error}\n")
    except KeyboardInterrupt:
        parser.exit(130, f"\n{parser.prog}: interrupted; the chunks solved are kept in "
                         f"{args.out}.chunks, and the same command resumes from them\n")
    if not args.quiet:
        queries = result["reachable"].size
        sys.stderr.write(
            f"reachability: {queries} queries, {result['reachable'].mean():.1%} solved, "
            f"{time.monotonic() - start:.1f} s wall, {time.process_time() - cpu:.1f} s CPU in "
            f"this process; wrote {args.out}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
