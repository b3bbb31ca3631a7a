#include <pybind11/stl.h>

#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "conversions.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/robot_info.hpp"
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

// A link given by name or index; None is the tool (returns -1).
int link_argument(const Robot& robot, const py::handle& link) {
  if (link.is_none()) return -1;
  if (py::isinstance<py::str>(link)) return robot.link_index(link.cast<std::string>());
  if (py::isinstance<py::int_>(link)) {
    const long index = link.cast<long>();
    if (index < 0 || index >= robot.link_count()) {
      throw py::index_error("link index " + std::to_string(index) + " is out of range: robot '" +
                            robot.name() + "' has " + std::to_string(robot.link_count()) +
                            " links");
    }
    return static_cast<int>(index);
  }
  throw py::type_error("link must be a link name (str) or an index (int), got " +
                       py::str(py::type::of(link)).cast<std::string>());
}

// The space or body Jacobian of a link, or of the tool (link None).
py::array_t<double> link_jacobian(const Robot& robot, const py::handle& q, const py::handle& link,
                                  bool body) {
  const Eigen::VectorXd theta = joint_vector(robot, q, "q");
  Workspace ws(robot);
  const int index = link_argument(robot, link);
  if (index >= 0) {
    return to_numpy(Eigen::MatrixXd(body ? body_jacobian(robot, index, theta, ws)
                                         : space_jacobian(robot, index, theta, ws)));
  }
  const Eigen::Matrix4d& T = forward_kinematics(robot, theta, ws);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, robot.dof());
  space_jacobian(ws, J);
  if (body) J = adjoint(inverse_se3(T)) * J;
  return to_numpy(Eigen::MatrixXd(J));
}

Eigen::MatrixXd pose_matrix(const PoseVector& p, const std::string& what) {
  return pose_from_vector(p, what).matrix();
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
          "The 4x4 tool pose at the zero configuration, in the world frame: base . M . tool.")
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
      .def(
          "space_jacobian",
          [](const Robot& robot, const py::handle& q, const py::handle& link) {
            return link_jacobian(robot, q, link, false);
          },
          py::arg("q"), py::arg("link") = py::none(),
          "space_jacobian(q, link=None) -> (6, dof) array: the space Jacobian J_s(q) of the tool "
          "(link None) or of a link (a name or an index), angular rows first (column i is joint "
          "i's screw at q, in the world frame; zero for a joint that does not move the link).")
      .def(
          "body_jacobian",
          [](const Robot& robot, const py::handle& q, const py::handle& link) {
            return link_jacobian(robot, q, link, true);
          },
          py::arg("q"), py::arg("link") = py::none(),
          "body_jacobian(q, link=None) -> (6, dof) array: Ad(T^-1) J_s(q), the Jacobian in the "
          "frame T of the tool (link None) or of a link (a name or an index).")
      .def_property_readonly("link_names", &Robot::link_names,
                             "Every link's name, the root first: the order of link_poses.")
      .def(
          "frame_pose",
          [](const Robot& robot, const py::handle& link, const py::handle& q) {
            const int index = link_argument(robot, link);
            if (index < 0) throw py::type_error("frame_pose needs a link name or index");
            Workspace ws(robot);
            return to_numpy(Eigen::MatrixXd(
                frame_pose(robot, index, joint_vector(robot, q, "q"), ws).matrix()));
          },
          py::arg("link"), py::arg("q"),
          "frame_pose(link, q) -> 4x4 array: the frame of a link (a name or an index) at joint "
          "values q, in the world frame. Links fixed to a chain link move with it; links below "
          "joints on no chain are placed with those joints at their rest values.")
      .def(
          "link_poses",
          [](const Robot& robot, const py::handle& q) {
            Workspace ws(robot);
            const auto poses = link_poses(robot, joint_vector(robot, q, "q"), ws);
            py::array_t<double> out(
                {static_cast<py::ssize_t>(poses.size()), py::ssize_t{4}, py::ssize_t{4}});
            auto view = out.mutable_unchecked<3>();
            for (std::size_t l = 0; l < poses.size(); ++l) {
              for (int r = 0; r < 4; ++r) {
                for (int c = 0; c < 4; ++c) {
                  view(static_cast<py::ssize_t>(l), r, c) = poses[l].matrix()(r, c);
                }
              }
            }
            return out;
          },
          py::arg("q"),
          "link_poses(q) -> (n_links, 4, 4) array: every link's frame at q, indexed like "
          "link_names.")
      .def(
          "info",
          [](const Robot& robot) {
            return py::module_::import("json").attr("loads")(robot_info_json(robot));
          },
          "info() -> dict: the tree (links, joints with types, axes, limits, rest values), the "
          "chain (base, tip, dof, joints, L, lambda, offsets) and the leaves, as `screwik info "
          "--format json` prints them.")
      .def(
          "with_tool",
          [](const Robot& robot, const py::handle& T) -> RobotPtr {
            return std::make_shared<Robot>(robot.with_tool(target_pose(T, "with_tool: T")));
          },
          py::arg("T"),
          "with_tool(T) -> Robot: a copy whose tool is T (a 4x4 array or x, y, z, qw, qx, qy, "
          "qz) in the tip link's frame; fk and solves then act on that tool.")
      .def(
          "with_base",
          [](const Robot& robot, const py::handle& T) -> RobotPtr {
            return std::make_shared<Robot>(robot.with_base(target_pose(T, "with_base: T")));
          },
          py::arg("T"),
          "with_base(T) -> Robot: a copy whose base link stands at T (a 4x4 array or x, y, z, "
          "qw, qx, qy, qz) in the world frame; poses and goals are then in the world frame.")
      .def(
          "with_rest",
          [](const Robot& robot, const std::string& joint, double value) -> RobotPtr {
            return std::make_shared<Robot>(robot.with_rest(joint, value));
          },
          py::arg("joint"), py::arg("value"),
          "with_rest(joint, value) -> Robot: a copy with a joint on no chain held at value.")
      .def_property_readonly(
          "tool", [](const Robot& robot) { return to_numpy(pose_matrix(robot.tool(), "tool")); },
          "The 4x4 tool offset, the tool's frame in the tip link's (identity by default).")
      .def_property_readonly(
          "base", [](const Robot& robot) { return to_numpy(pose_matrix(robot.base(), "base")); },
          "The 4x4 base offset, the base link's frame in the world frame (identity by default).")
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
      .def(
          "model_sha256", [](const Robot& robot) { return model_sha256(robot); },
          "model_sha256() -> str: the SHA-256 of model_json(), in hex; names the robot in files "
          "made for it.")
      .def(py::pickle([](const Robot& robot) { return robot_to_json_text(robot); },
                      [](const std::string& text) {
                        return std::make_shared<Robot>(robot_from_json_text(text));
                      }))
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
