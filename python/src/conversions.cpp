#include "conversions.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "screwik/target_file.hpp"

namespace screwik::python {

DoubleArray as_double_array(const py::handle& value, const std::string& what) {
  if (value.is_none()) throw py::value_error(what + " is None; expected an array of numbers");
  DoubleArray array;
  try {
    array = DoubleArray::ensure(value);
  } catch (const py::error_already_set&) {
    array = DoubleArray();
  }
  if (!array) {
    PyErr_Clear();
    throw py::value_error(what + " is not an array of numbers (got " +
                          std::string(py::str(py::type::handle_of(value).attr("__name__"))) + ")");
  }
  return array;
}

std::string shape_text(const py::array& array) {
  std::ostringstream out;
  out << '(';
  for (py::ssize_t d = 0; d < array.ndim(); ++d) {
    if (d > 0) out << ", ";
    out << array.shape(d);
  }
  if (array.ndim() == 1) out << ',';
  out << ')';
  return out.str();
}

void check_finite(const double* values, py::ssize_t count, const std::string& what,
                  bool allow_positive_infinity) {
  for (py::ssize_t i = 0; i < count; ++i) {
    const bool free =
        allow_positive_infinity && values[i] == std::numeric_limits<double>::infinity();
    if (!std::isfinite(values[i]) && !free) {
      throw py::value_error(what + ": value " + std::to_string(i) + " is " +
                            (std::isnan(values[i]) ? "NaN" : "infinite"));
    }
  }
}

Eigen::VectorXd joint_vector(const Robot& robot, const py::handle& value, const std::string& what) {
  const DoubleArray array = as_double_array(value, what);
  if (array.ndim() != 1 || array.shape(0) != robot.dof()) {
    throw py::value_error(what + " needs " + std::to_string(robot.dof()) +
                          " joint values (robot '" + robot.name() + "'), got shape " +
                          shape_text(array));
  }
  check_finite(array.data(), array.size(), what);
  return Eigen::Map<const Eigen::VectorXd>(array.data(), robot.dof());
}

Eigen::Matrix4d pose_from_position_quaternion(const double* values, const std::string& what) {
  check_finite(values, 7, what);
  const Eigen::Quaterniond quaternion(values[3], values[4], values[5], values[6]);
  const double norm = quaternion.norm();
  if (std::abs(norm - 1.0) > kRotationTolerance) {
    char message[160];
    std::snprintf(message, sizeof message,
                  ": the quaternion (w, x, y, z) has norm %.9g, not 1 (to %g)", norm,
                  kRotationTolerance);
    throw py::value_error(what + message);
  }
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose.topLeftCorner<3, 3>() = quaternion.normalized().toRotationMatrix();
  pose.topRightCorner<3, 1>() << values[0], values[1], values[2];
  return pose;
}

Eigen::Matrix4d target_pose(const py::handle& value, const std::string& what) {
  if (py::isinstance<py::tuple>(value) || py::isinstance<py::list>(value)) {
    const py::sequence pair = py::reinterpret_borrow<py::sequence>(value);
    if (pair.size() == 2) {
      const DoubleArray position = as_double_array(pair[0], what + " position");
      const DoubleArray quaternion = as_double_array(pair[1], what + " quaternion");
      if (position.ndim() != 1 || position.size() != 3 || quaternion.ndim() != 1 ||
          quaternion.size() != 4) {
        throw py::value_error(what + ": a (position, quaternion) pair needs 3 and 4 values, got " +
                              shape_text(position) + " and " + shape_text(quaternion));
      }
      double values[7];
      std::copy(position.data(), position.data() + 3, values);
      std::copy(quaternion.data(), quaternion.data() + 4, values + 3);
      return pose_from_position_quaternion(values, what);
    }
  }
  const DoubleArray array = as_double_array(value, what);
  if (array.ndim() == 1 && array.shape(0) == 7) {
    return pose_from_position_quaternion(array.data(), what);
  }
  if (array.ndim() != 2 || array.shape(0) != 4 || array.shape(1) != 4) {
    throw py::value_error(what +
                          " must be a 4x4 pose, 7 values (x, y, z, qw, qx, qy, qz) or a "
                          "(position, quaternion) pair; got shape " +
                          shape_text(array));
  }
  check_finite(array.data(), 16, what);
  return Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(array.data());
}

py::array_t<double> to_numpy(const Eigen::MatrixXd& matrix) {
  py::array_t<double> out({matrix.rows(), matrix.cols()});
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      out.mutable_data(), matrix.rows(), matrix.cols()) = matrix;
  return out;
}

py::array_t<double> to_numpy(const Eigen::VectorXd& vector) {
  py::array_t<double> out(vector.size());
  Eigen::Map<Eigen::VectorXd>(out.mutable_data(), vector.size()) = vector;
  return out;
}

}  // namespace screwik::python
