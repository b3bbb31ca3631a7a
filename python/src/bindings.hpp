// The parts of the _screwik module, each added by its own function.
#pragma once

#include <pybind11/pybind11.h>

namespace screwik::python {

// Robot, load_robot, robot_from_urdf_text, robot_from_model_text, builtin_robots.
void bind_robot(pybind11::module_& module);
// Goal, which bind_solver's Solver takes.
void bind_goal(pybind11::module_& module);
// Solver, SolveResult, BatchResult, backends.
void bind_solver(pybind11::module_& module);

}  // namespace screwik::python
