#include "support/random_robots.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

#include "screwik/product_of_exponentials.hpp"

namespace screwik::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Vector3d x;
  do {
    x = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
  } while (x.norm() < 1e-3);
  return x.normalized();
}

}  // namespace

Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  return q.normalized().toRotationMatrix();
}

Robot random_chain(std::mt19937_64& rng, const RandomChainOptions& o) {
  std::uniform_int_distribution<int> dof_dist(o.min_dof, o.max_dof);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = dof_dist(rng);
  std::vector<Joint> joints;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // walks outward along the chain
  for (int i = 0; i < n; ++i) {
    const bool prismatic = unit(rng) < o.prismatic_probability;
    const bool repeat =
        i > 0 && unit(rng) < o.repeat_probability && joints.back().is_prismatic() == prismatic;
    point += o.length * 0.4 * random_unit(rng);
    const std::string name = (prismatic ? "d" : "theta") + std::to_string(i + 1);
    if (prismatic) {
      Eigen::Vector3d dir = random_unit(rng);
      if (repeat) {
        // Close to the previous direction but not parallel, never perpendicular.
        dir = (joints.back().v + 0.7 * random_unit(rng)).normalized();
        if (std::abs(dir.dot(joints.back().v)) < 0.2) dir = (dir + joints.back().v).normalized();
      }
      joints.push_back(Joint::prismatic(name, dir).with_limits(-o.length, o.length));
    } else {
      Eigen::Vector3d w = random_unit(rng);
      if (repeat) w = unit(rng) < 0.5 ? joints.back().omega : Eigen::Vector3d(-joints.back().omega);
      Joint j = Joint::revolute_through(name, w, point);
      if (o.limits && unit(rng) < 0.3) {
        const double a = -kPi + 2.0 * kPi * unit(rng) * 0.5;
        j.with_limits(a, a + kPi * (0.5 + unit(rng)));
      }
      joints.push_back(j);
    }
  }
  Eigen::Matrix4d home = Eigen::Matrix4d::Identity();
  home.topLeftCorner<3, 3>() = random_rotation(rng);
  home.topRightCorner<3, 1>() = point + o.length * 0.3 * random_unit(rng);
  return Robot("random" + std::to_string(n), std::move(joints), home, "mm");
}

Eigen::VectorXd random_configuration(const Robot& robot, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& j = robot.joint(i);
    const double lo = j.has_limits ? j.lower : -kPi;
    const double hi = j.has_limits ? j.upper : kPi;
    q[i] = lo + (hi - lo) * unit(rng);
  }
  return q;
}

Eigen::Matrix4d random_target(const Robot& robot, std::mt19937_64& rng, int sample) {
  if (sample % 2 == 0) return forward_kinematics(robot, random_configuration(robot, rng));
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  Eigen::Matrix4d target = Eigen::Matrix4d::Identity();
  target.topLeftCorner<3, 3>() = random_rotation(rng);
  target.topRightCorner<3, 1>() =
      robot.length_scale() * Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng));
  return target;
}

Eigen::Vector3d random_unit_vector(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::Vector3d v;
  do {
    v = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
  } while (v.norm() < 1e-6);
  return v.normalized();
}

Goal random_goal(GoalKind kind, const Robot& robot, std::mt19937_64& rng, int sample) {
  const Eigen::Matrix4d target = random_target(robot, rng, sample);
  if (kind == GoalKind::kBounded || kind == GoalKind::kWeighted) {
    const ErrorFrame frame = sample % 4 < 2 ? ErrorFrame::kTool : ErrorFrame::kBase;
    std::uniform_int_distribution<int> pick(0, 2);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Vector6d values;
    do {
      for (int k = 0; k < 6; ++k) {
        const double scale = k < 3 ? 0.2 * robot.length_scale() : 0.5;
        const int choice = pick(rng);
        values[k] = kind == GoalKind::kWeighted
                        ? (choice == 0 ? 0.0 : 0.1 + 2.9 * unit(rng))
                        : (choice == 0   ? 0.0
                           : choice == 1 ? std::numeric_limits<double>::infinity()
                                         : scale * unit(rng));
      }
    } while (kind == GoalKind::kWeighted ? values.isZero() : values.array().isInf().all());
    return kind == GoalKind::kWeighted ? Goal::weighted(target, values, frame)
                                       : Goal::bounded(target, values, frame);
  }
  if (kind != GoalKind::kAxis) return Goal::met_by(kind, target);
  const Eigen::Vector3d axis = random_unit_vector(rng);
  const Eigen::Vector3d direction = sample % 2 == 0
                                        ? Eigen::Vector3d(target.topLeftCorner<3, 3>() * axis)
                                        : random_unit_vector(rng);
  return Goal::axis(target.topRightCorner<3, 1>(), axis, direction.normalized());
}

}  // namespace screwik::test
