// Poses and joint vectors in the JSON outputs of `screwik fk` and `screwik solve`, whose keys keep
// the order they are written in.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace screwik::cli {

// 4 rows of 4 numbers.
nlohmann::ordered_json pose_to_json(const Eigen::Matrix4d& pose);
nlohmann::ordered_json vector_to_json(const Eigen::VectorXd& values);

}  // namespace screwik::cli
