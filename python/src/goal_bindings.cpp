// screwik.Goal: the goals of screwik/goal.hpp, built from numpy values and checked (a bad value is
// a ValueError naming the argument), for Solver.solve and Solver.solve_batch.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "bindings.hpp"
#include "conversions.hpp"
#include "screwik/error.hpp"
#include "screwik/goal.hpp"

namespace screwik::python {
namespace {

// `count` values of a 1-D array, each finite, or with `allow_inf` also +inf.
Eigen::VectorXd values(const py::handle& value, int count, const std::string& what,
                       bool allow_inf = false) {
  const DoubleArray array = as_double_array(value, what);
  if (array.ndim() != 1 || array.shape(0) != count) {
    throw py::value_error(what + " needs " + std::to_string(count) + " values, got shape " +
                          shape_text(array));
  }
  check_finite(array.data(), count, what, allow_inf);
  return Eigen::Map<const Eigen::VectorXd>(array.data(), count);
}

Eigen::Vector3d vector3(const py::handle& value, const std::string& what) {
  return values(value, 3, what);
}

Eigen::Matrix3d rotation(const py::handle& value) {
  const DoubleArray array = as_double_array(value, "rotation");
  if (array.ndim() != 2 || array.shape(0) != 3 || array.shape(1) != 3) {
    throw py::value_error("rotation must be a 3x3 array, got shape " + shape_text(array));
  }
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(array.data());
}

ErrorFrame frame(const std::string& name) {
  const std::optional<ErrorFrame> parsed = parse_error_frame(name);
  if (!parsed) throw py::value_error("frame must be 'tool' or 'base', got '" + name + "'");
  return *parsed;
}

std::string describe(const Goal& goal) {
  const Eigen::Vector3d p = goal.position();
  return "screwik.Goal." + std::string(to_string(goal.kind())) + "(position=[" +
         std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) + "]" +
         (goal.uses_log_error() ? std::string(", frame='") + to_string(goal.error_frame()) + "'"
                                : std::string()) +
         ")";
}

}  // namespace

void bind_goal(py::module_& m) {
  py::class_<Goal>(m, "Goal", R"(What a solve asks of the tool (screwik/goal.hpp); give one to
Solver.solve, or a list of them to Solver.solve_batch. Build one with its static methods:

  Goal.pose(pose)                          the full pose (what a bare pose means)
  Goal.position(p)                         a position, any orientation
  Goal.orientation(R)                      an orientation, any position
  Goal.axis(p, tool_axis, direction)       a position with a unit tool-frame axis along a unit
                                           base-frame direction, free to spin about it
  Goal.bounded(pose, bounds, frame='tool') |e_k| <= bounds_k on the log-map error (x, y, z, rx, ry,
                                           rz; inf: free), in the tool (TRAC-IK's) or base frame
  Goal.weighted(pose, weights, frame='tool')  weights >= 0 on the same components (0: free)

A pose is a 4x4 array or 7 values x, y, z, qw, qx, qy, qz. Lengths are in the robot's unit. A bad
value is ValueError.)")
      .def_static(
          "pose", [](const py::handle& pose) { return Goal::pose(target_pose(pose, "pose")); },
          "pose(pose) -> Goal: the full pose (4x4, or x, y, z, qw, qx, qy, qz).")
      .def_static(
          "position", [](const py::handle& p) { return Goal::position(vector3(p, "position")); },
          "position(p) -> Goal: the tool point at p, any orientation.")
      .def_static(
          "orientation", [](const py::handle& R) { return Goal::orientation(rotation(R)); },
          "orientation(R) -> Goal: the tool's rotation R (3x3, in SO(3)), any position.")
      .def_static(
          "axis",
          [](const py::handle& p, const py::handle& tool_axis, const py::handle& direction) {
            return Goal::axis(vector3(p, "position"), vector3(tool_axis, "tool_axis"),
                              vector3(direction, "direction"));
          },
          py::arg("position"), py::arg("tool_axis"), py::arg("direction"),
          "axis(position, tool_axis, direction) -> Goal: the tool point at position, the unit "
          "tool-frame axis along the unit base-frame direction, the spin about it free.")
      .def_static(
          "bounded",
          [](const py::handle& pose, const py::handle& bounds, const std::string& error_frame) {
            return Goal::bounded(target_pose(pose, "pose"), values(bounds, 6, "bounds", true),
                                 frame(error_frame));
          },
          py::arg("pose"), py::arg("bounds"), py::arg("frame") = "tool",
          "bounded(pose, bounds, frame='tool') -> Goal: |e_k| <= bounds_k for the log-map error e "
          "= (x, y, z, rx, ry, rz) of the tool from pose, in the goal's tool frame (TRAC-IK's "
          "convention) or the base frame; a bound of inf leaves its component free.")
      .def_static(
          "weighted",
          [](const py::handle& pose, const py::handle& weights, const std::string& error_frame) {
            return Goal::weighted(target_pose(pose, "pose"), values(weights, 6, "weights"),
                                  frame(error_frame));
          },
          py::arg("pose"), py::arg("weights"), py::arg("frame") = "tool",
          "weighted(pose, weights, frame='tool') -> Goal: weights w_k >= 0 on the components of "
          "the same error (unitless: ones weigh position against rotation as the pose objective "
          "does); a weight of 0 leaves its component free.")
      .def_property_readonly(
          "kind", [](const Goal& goal) { return std::string(to_string(goal.kind())); },
          "'pose', 'position', 'orientation', 'axis', 'bounded' or 'weighted'.")
      .def_property_readonly(
          "transform", [](const Goal& goal) { return to_numpy(Eigen::MatrixXd(goal.pose())); },
          "The 4x4 pose of the goal's fields (identity rotation or zero position where it has "
          "none); a property beside the factory Goal.pose.")
      .def_property_readonly(
          "bounds", [](const Goal& goal) { return to_numpy(Eigen::VectorXd(goal.bounds())); },
          "A bounded goal's bounds (a weighted goal's: 0 where weighted, inf where free).")
      .def_property_readonly(
          "weights", [](const Goal& goal) { return to_numpy(Eigen::VectorXd(goal.weights())); },
          "A weighted goal's weights (a bounded goal's: 1 where bounded, 0 where free).")
      .def_property_readonly(
          "frame", [](const Goal& goal) { return std::string(to_string(goal.error_frame())); },
          "The frame of a bounded or weighted goal's error: 'tool' or 'base'.")
      .def(
          "error",
          [](const Goal& goal, const py::handle& pose) {
            const PoseError e = goal.error(target_pose(pose, "pose"));
            return py::make_tuple(e.rotation, e.position);
          },
          "error(pose) -> (err_rot, err_pos): the goal's own measures of a tool at pose, the ones "
          "a result reports and the tolerances test.")
      .def("__repr__", &describe);
}

}  // namespace screwik::python
