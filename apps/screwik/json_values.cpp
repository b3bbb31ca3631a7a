#include "json_values.hpp"

namespace screwik::cli {

nlohmann::ordered_json pose_to_json(const Eigen::Matrix4d& pose) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({pose(r, 0), pose(r, 1), pose(r, 2), pose(r, 3)});
  return rows;
}

nlohmann::ordered_json vector_to_json(const Eigen::VectorXd& values) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (double v : values) list.push_back(v);
  return list;
}

}  // namespace screwik::cli
