"""screwik: inverse kinematics for serial robots (product of exponentials).

Load a robot, make a Solver, solve one target or a batch on several threads::

    import numpy as np
    import screwik

    robot = screwik.load_robot("ur5")            # built-in name, JSON model or URDF file
    pose = robot.fk(np.zeros(robot.dof))          # 4x4 tool pose
    solver = screwik.Solver(robot)                # chain "lm", the C++ defaults
    result = solver.solve(pose)                   # or (x, y, z, qw, qx, qy, qz)
    print(result.status, result.q, result.err_pos)
    batch = solver.solve_batch(np.stack([pose] * 100), threads=2)
    print(batch.converged.all())

Lengths are in the robot's unit (robot.length_unit: mm for the built-in robots, m for URDF),
joint values in radians or that unit. The library's errors (a bad model, target, seed or
option) are ValueError with the library's message.

Robots: load_robot, robot_from_urdf_text, robot_from_model_text, builtin_robots, Robot.
Solving: Solver, SolveResult, BatchResult, backends, default_chain.
Tracking a timed path with warm starts: Solver.solve_trajectory, Trajectory.
Goals beside the full pose (a position, an orientation, an axis, a tolerance box, weights): Goal,
given to Solver.solve or, as a list, to Solver.solve_batch.
Reachability maps on Dask: python3 -m screwik.reachability (the screwik.reachability module).
"""

from ._screwik import (
    BatchResult,
    Goal,
    Robot,
    SolveResult,
    Solver,
    Trajectory,
    backends,
    builtin_robots,
    default_chain,
    load_robot,
    robot_from_model_text,
    robot_from_urdf_text,
    urdf_support,
)

__all__ = [
    "BatchResult",
    "Goal",
    "Robot",
    "SolveResult",
    "Solver",
    "Trajectory",
    "backends",
    "builtin_robots",
    "default_chain",
    "load_robot",
    "robot_from_model_text",
    "robot_from_urdf_text",
    "urdf_support",
]
