"""The posture objective on redundant arms (docs/tracking.md, "Posture"): for random reachable pose
goals FK(q), q uniform within the limits, each solved plainly and with posture='preferred'
(Liegeois' joint-limit measure, lower is better) or 'manipulability' (higher is better), from the
nominal configuration or a random seed within the limits. lm with 100 restarts and no time
budget, so the counts are reproducible; times are per solve, on this machine, in this run.
Reports the mean cost plain and with posture, the share of posture results that meet the default
tolerances by FK within the limits, the steps kept and the mean solve times.

    PYTHONPATH=<build>/python /usr/bin/python3 python/benchmarks/posture_costs.py [--targets N]
"""

import argparse
import pathlib
import sys

import numpy as np

import screwik

URDFS = pathlib.Path(__file__).resolve().parents[2] / "models" / "urdf"


def liegeois(robot, q):
    lower, upper = robot.limits[:, 0], robot.limits[:, 1]
    return float(np.mean(((q - (lower + upper) / 2) / (upper - lower)) ** 2))


def manipulability(robot, q):
    return robot.jacobian_measures(q)[0]  # (manipulability, inverse condition)


def meets_tolerance(robot, q, target):
    T = robot.fk(q)
    err_rot = np.linalg.norm(T[:3, :3] - target[:3, :3])
    err_pos = np.linalg.norm(T[:3, 3] - target[:3, 3])
    inside = np.all(q >= robot.limits[:, 0] - 1e-12) and np.all(q <= robot.limits[:, 1] + 1e-12)
    return err_rot <= 1e-9 and err_pos <= 1e-9 * robot.length_scale and inside


def run(robot_name, seeds_kind, posture, measure, count):
    robot = screwik.load_robot(str(URDFS / f"{robot_name}.urdf"))
    rng = np.random.default_rng(3)
    lower, upper = robot.limits[:, 0], robot.limits[:, 1]
    options = dict(max_restarts=100, time_budget_ms=float("inf"))
    plain = screwik.Solver(robot, **options)
    improved = screwik.Solver(robot, posture=posture, **options)
    costs_plain, costs_posture, meets, steps, us_plain, us_posture = [], [], [], [], [], []
    for k in range(count):
        target = robot.fk(rng.uniform(lower, upper))
        seed = None if seeds_kind == "nominal" else rng.uniform(lower, upper)
        a, b = plain.solve(target, seed), improved.solve(target, seed)
        us_plain.append(a.time_us)
        us_posture.append(b.time_us)
        if not a.converged:
            continue
        costs_plain.append(measure(robot, a.q))
        costs_posture.append(measure(robot, b.q))
        meets.append(b.converged and meets_tolerance(robot, b.q, target))
        steps.append(b.posture_steps)
        if (k + 1) % max(1, count // 10) == 0:
            print(f"  {robot_name} {seeds_kind} {posture}: {k + 1}/{count}", file=sys.stderr)
    mean_plain, mean_posture = np.mean(costs_plain), np.mean(costs_posture)
    change = 100 * (mean_posture - mean_plain) / mean_plain
    print(f"| {robot_name} | {seeds_kind} | {posture} | {len(costs_plain)} | {mean_plain:.3g} | "
          f"{mean_posture:.3g} ({change:+.0f} %) | {100 * np.mean(meets):.0f} % | "
          f"{np.mean(steps):.1f} | {np.mean(us_plain):.0f} | {np.mean(us_posture):.0f} |",
          flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--targets", type=int, default=1000)
    args = parser.parse_args()
    if not screwik.urdf_support():
        sys.exit("this build reads no URDF (built without urdfdom)")
    print("| robot | seeds | objective | plain converged | mean plain | mean with posture | "
          "goal meets tolerance | steps kept (mean) | us plain | us with posture |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for robot_name in ("panda", "iiwa14"):
        for seeds_kind in ("nominal", "random"):
            run(robot_name, seeds_kind, "preferred", liegeois, args.targets)
            run(robot_name, seeds_kind, "manipulability", manipulability, args.targets)


if __name__ == "__main__":
    main()
