#include <pybind11/stl.h>

#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "conversions.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/selection.hpp"
#include "screwik/urdf.hpp"
#include "screwik/workspace.hpp"

namespace screwik::python {

namespace {

using RobotPtr = std::shared_ptr<Robot>;  // pybind11 holders are not const; Robot is immutable

py::array_t<double> limits(const Robot& robot) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd out(robot.dof(), 2);
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& joint = robot.joint(i);
    out(i, 0) = joint.has_limits ? joint.lower : -inf;
    out(i, 1) = joint.has_limits ? joint.upper : inf;
  }
  return to_numpy(out);
}

py::array_t<double> space_jacobian_at(const Robot& robot, const py::handle& q) {
  const Eigen::VectorXd theta = joint_vector(robot, q, "q");
  Workspace ws(robot);
  forward_kinematics(robot, theta, ws);
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(6, robot.dof());
  space_jacobian(ws, jacobian);
  return to_numpy(Eigen::MatrixXd(jacobian));
}

py::tuple jacobian_measures_at(const Robot& robot, const py::handle& q) {
  const Eigen::VectorXd theta = joint_vector(robot, q, "q");
  Workspace ws(robot);
  const JacobianMeasures measures = jacobian_measures(robot, theta, ws);
  return py::make_tuple(measures.manipulability, measures.inverse_condition);
}

}  // namespace

void bind_robot(py::module_& m) {
  py::class_<Robot, RobotPtr>(
      m, "Robot",
      R"(A serial robot as a product-of-exponentials model (const; safe to share between threads).

Made by load_robot, robot_from_urdf_text or robot_from_model_text. Lengths are in the robot's
length_unit (mm for the built-in robots, m for URDF); joint values in radians (revolute) or that
unit (prismatic).)")
      .def_property_readonly("name", &Robot::name, "The robot's name.")
      .def_property_readonly("length_unit", &Robot::length_unit,
                             "The unit of lengths: positions, prismatic joints, err_pos.")
      .def_property_readonly("dof", &Robot::dof, "The number of joints.")
      .def_property_readonly(
          "joint_names",
          [](const Robot& robot) {
            py::list names;
            for (const Joint& joint : robot.joints()) names.append(joint.name);
            return names;
          },
          "The joints' names, base to tip.")
      .def_property_readonly("limits", &limits,
                             "An (dof, 2) array of (lower, upper) per joint; -inf, inf for a "
                             "joint without limits (a continuous revolute joint).")
      .def_property_readonly(
          "home", [](const Robot& robot) { return to_numpy(Eigen::MatrixXd(robot.home())); },
          "The 4x4 tool pose M at the zero configuration.")
      .def_property_readonly("length_scale", &Robot::length_scale,
                             "The robot's length scale L (the default position tolerance is "
                             "1e-9 L).")
      .def(
          "fk",
          [](const Robot& robot, const py::handle& q) {
            return to_numpy(
                Eigen::MatrixXd(forward_kinematics(robot, joint_vector(robot, q, "q"))));
          },
          py::arg("q"), "fk(q) -> 4x4 array: the tool pose at joint values q (dof numbers).")
      .def("space_jacobian", &space_jacobian_at, py::arg("q"),
           "space_jacobian(q) -> (6, dof) array: the space Jacobian J_s(q), angular rows first "
           "(column i is joint i's screw at q, in the base frame).")
      .def("jacobian_measures", &jacobian_measures_at, py::arg("q"),
           "jacobian_measures(q) -> (manipulability, inverse_condition): over the r = min(6, dof) "
           "largest singular values s_1 >= ... >= s_r of the body Jacobian with its linear rows "
           "divided by length_scale (so neither the length unit nor the base frame changes "
           "them), manipulability = s_1 * ... * s_r and inverse_condition = s_r / s_1 (0 at a "
           "singularity, 1 when isotropic); what Solver's selection ranks by.")
      .def(
          "nominal_configuration",
          [](const Robot& robot) { return to_numpy(robot.nominal_configuration()); },
          "nominal_configuration() -> array: the middle of the limits (0 for a joint without "
          "limits), "
          "the default seed.")
      .def(
          "model_json", [](const Robot& robot) { return robot_to_json_text(robot); },
          "model_json() -> str: the robot as a JSON model file (any robot, URDF-loaded ones "
          "included); "
          "robot_from_model_text reads it back.")
      .def("__repr__", [](const Robot& robot) {
        return "<screwik.Robot '" + robot.name() + "', " + std::to_string(robot.dof()) +
               " joints, lengths in " + robot.length_unit() + ">";
      });

  m.def(
      "load_robot",
      [](const std::string& name_or_path, const std::optional<std::string>& base,
         const std::optional<std::string>& tip) -> RobotPtr {
        return std::make_shared<Robot>(
            load_robot(name_or_path, base.value_or(""), tip.value_or("")));
      },
      py::arg("name_or_path"), py::arg("base") = py::none(), py::arg("tip") = py::none(),
      R"(load_robot(name_or_path, base=None, tip=None) -> Robot

A built-in robot by name (see builtin_robots(): the paper's robots, lengths in mm), a JSON model
file, or a URDF file (recognised by its content; lengths in m). For a URDF, base and tip name the
links of the chain; by default the root link and the one leaf below it. Errors (a missing file, a
malformed model, an unknown link) are ValueError naming the file and the field.)");
  m.def(
      "robot_from_urdf_text",
      [](const std::string& text, const std::optional<std::string>& base,
         const std::optional<std::string>& tip) -> RobotPtr {
        return std::make_shared<Robot>(
            robot_from_urdf_text(text, base.value_or(""), tip.value_or("")));
      },
      py::arg("text"), py::arg("base") = py::none(), py::arg("tip") = py::none(),
      "robot_from_urdf_text(text, base=None, tip=None) -> Robot: a robot from URDF text "
      "(lengths in m), the chain from link `base` to link `tip` as in load_robot.");
  m.def(
      "robot_from_model_text",
      [](const std::string& json_text) -> RobotPtr {
        return std::make_shared<Robot>(robot_from_json_text(json_text));
      },
      py::arg("json_text"),
      "robot_from_model_text(json_text) -> Robot: a robot from the text of a JSON model file "
      "(the format of Robot.model_json()).");
  m.def("builtin_robots", &builtin_robot_names,
        "builtin_robots() -> list of str: the built-in robots, the paper's Tables 1-2, lengths in "
        "mm.");
  m.def("urdf_support", &urdf_support_built,
        "urdf_support() -> bool: True when this build of screwik reads URDF (built with urdfdom).");
}

}  // namespace screwik::python
