"""What Python adds to a batch: solve_batch on 1,000 random reachable UR5 targets from the nominal
seed (the Solver's defaults), timed from Python, against the sum of the C++ solve times it
reports (BatchResult.time_us, the wall-clock time of each Solver::solve) in the same run. On one
thread the difference is the per-target cost of the binding: checking and converting the
targets, the results' arrays. Also the throughput on 1 and 2 threads.

    PYTHONPATH=<build>/python /usr/bin/python3 python/benchmarks/batch_overhead.py
"""

import time

import numpy as np

import screwik


def main(count=1000, repeats=5):
    robot = screwik.load_robot("ur5")
    rng = np.random.default_rng(1)
    targets = np.stack([robot.fk(rng.uniform(-np.pi, np.pi, robot.dof)) for _ in range(count)])
    solver = screwik.Solver(robot)
    solver.solve_batch(targets, threads=1)  # warm-up
    for threads in (1, 2):
        walls, solves = [], []
        for _ in range(repeats):
            start = time.perf_counter()
            batch = solver.solve_batch(targets, threads=threads)
            walls.append(time.perf_counter() - start)
            solves.append(batch.time_us.sum() * 1e-6)
        wall = min(walls)
        solve = solves[int(np.argmin(walls))]
        print(f"threads={threads}: {count / wall:10.0f} solves/s from Python, "
              f"{1e6 * wall / count:6.2f} us per target; success {batch.converged.mean():.3f}")
        if threads == 1:
            print(f"           C++ solve time {1e6 * solve / count:6.2f} us per target, "
                  f"Python adds {1e6 * (wall - solve) / count:5.2f} us per target "
                  f"({100 * (wall - solve) / wall:.1f} %)")


if __name__ == "__main__":
    main()
