// Python values to Eigen and back, checked: a wrong shape, a value that is not a number, or a NaN
// is a ValueError that says which argument and what was expected, never a crash.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <string>

#include "screwik/robot.hpp"

namespace screwik::python {

namespace py = pybind11;

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// `value` as a C-contiguous float64 array, or ValueError naming `what`.
DoubleArray as_double_array(const py::handle& value, const std::string& what);
// "(4, 4)": the shape of an array, for messages.
std::string shape_text(const py::array& array);

// ValueError naming `what` and the index of the first value that is NaN or infinite (+inf is
// allowed with `allow_positive_infinity`).
void check_finite(const double* values, py::ssize_t count, const std::string& what,
                  bool allow_positive_infinity = false);

// A joint vector of robot.dof() finite values (any 1-D sequence of numbers).
Eigen::VectorXd joint_vector(const Robot& robot, const py::handle& value, const std::string& what);
// A target pose: a 4×4 array, 7 values (x, y, z, qw, qx, qy, qz; the order of `screwik solve
// --pose`), or a pair (position, quaternion). Positions are in the robot's length unit; the
// quaternion must have norm 1 (to 1e-6). The rotation is checked by the solve (Objective).
Eigen::Matrix4d target_pose(const py::handle& value, const std::string& what);
// The pose of x, y, z, qw, qx, qy, qz.
Eigen::Matrix4d pose_from_position_quaternion(const double* values, const std::string& what);

// Copies into a new numpy array.
py::array_t<double> to_numpy(const Eigen::MatrixXd& matrix);
py::array_t<double> to_numpy(const Eigen::VectorXd& vector);

}  // namespace screwik::python
