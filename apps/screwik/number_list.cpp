#include "number_list.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "screwik/error.hpp"
#include "screwik/goal.hpp"

namespace screwik::cli {

std::vector<double> parse_number_list(const std::string& text, const std::string& option,
                                      Infinities infinities) {
  const bool accept_infinity = infinities == Infinities::kAccepted;
  std::vector<double> values;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t start = text.find_first_not_of(" \t\n,", pos);
    if (start == std::string::npos) break;
    const std::size_t end = std::min(text.find_first_of(" \t\n,", start), text.size());
    const std::string item = text.substr(start, end - start);
    char* parsed_end = nullptr;
    errno = 0;
    const double value = std::strtod(item.c_str(), &parsed_end);
    const bool number = std::isfinite(value) || (accept_infinity && std::isinf(value));
    if (parsed_end != item.c_str() + item.size() || errno == ERANGE || !number) {
      throw InputError(option + ": value " + std::to_string(values.size() + 1) + " ('" + item +
                       "') is not a finite number" + (accept_infinity ? " or inf" : ""));
    }
    values.push_back(value);
    pos = end;
  }
  return values;
}

Eigen::VectorXd parse_joint_values(const std::string& text, const Robot& robot,
                                   const std::string& option) {
  const std::vector<double> values = parse_number_list(text, option);
  if (static_cast<int>(values.size()) != robot.dof()) {
    std::string names;
    for (const Joint& joint : robot.joints()) names += (names.empty() ? "" : " ") + joint.name;
    throw InputError(option + " has " + std::to_string(values.size()) + " values, but robot '" +
                     robot.name() + "' has " + std::to_string(robot.dof()) + " joints (" + names +
                     ")");
  }
  return Eigen::Map<const Eigen::VectorXd>(values.data(), robot.dof());
}

Eigen::Vector3d parse_vector3(const std::string& text, const std::string& option) {
  const std::vector<double> values = parse_number_list(text, option);
  if (values.size() != 3) {
    throw InputError(option + " takes 3 numbers \"x y z\", got " + std::to_string(values.size()));
  }
  return Eigen::Vector3d(values[0], values[1], values[2]);
}

Eigen::Vector3d parse_unit_vector(const std::string& text, const std::string& option) {
  const Eigen::Vector3d v = parse_vector3(text, option);
  if (const std::string problem = unit_vector_problem(v); !problem.empty()) {
    throw InputError(option + problem);
  }
  return v;
}

}  // namespace screwik::cli
