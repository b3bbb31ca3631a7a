#include "screwik/robot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>
#include <string_view>

#include "screwik/error.hpp"
#include "screwik/objective.hpp"

namespace screwik {
namespace {

constexpr double kUnitTolerance = 1e-9;
// Lengths are squared (PErr, λ of eq. 75) and summed over the chain: below 1e150 they cannot
// overflow a double there.
constexpr double kLengthHeadroom = 1e8;

bool all_finite(const Eigen::Vector3d& x) { return x.allFinite(); }

std::string joint_label(const Joint& joint, std::size_t index) {
  std::ostringstream out;
  out << "joint " << index + 1;
  if (!joint.name.empty()) out << " ('" << joint.name << "')";
  return out.str();
}

std::string format_vector(const Eigen::Vector3d& x) {
  std::ostringstream out;
  out.precision(12);
  out << "[" << x.x() << ", " << x.y() << ", " << x.z() << "]";
  return out.str();
}

// FNV-1a over the bytes of the values that define the chain (−0 read as 0).
class Fingerprint {
 public:
  void add(double x) {
    if (x == 0.0) x = 0.0;
    add_bytes(&x, sizeof x);
  }
  void add(int x) { add_bytes(&x, sizeof x); }
  std::uint64_t value() const { return hash_; }

 private:
  void add_bytes(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < size; ++k) hash_ = (hash_ ^ bytes[k]) * 0x100000001B3ull;
  }
  std::uint64_t hash_ = 0xCBF29CE484222325ull;
};

// L of robot.hpp for a chain in the base link's frame with tool pose M at the zero configuration.
double chain_length_scale(const std::vector<Joint>& joints, const Eigen::Matrix4d& home) {
  double max_axis_distance = 0.0;
  for (const Joint& j : joints) {
    if (j.is_revolute()) max_axis_distance = std::max(max_axis_distance, j.v.norm());
  }
  const double revolute_part = home.block<3, 1>(0, 3).norm() + max_axis_distance;
  double prismatic_part = 0.0;
  for (const Joint& j : joints) {
    if (!j.is_prismatic()) continue;
    prismatic_part += j.has_limits ? std::max(std::abs(j.lower), std::abs(j.upper)) : revolute_part;
  }
  const double L = revolute_part + prismatic_part;
  return L > 0.0 ? L : 1.0;
}

}  // namespace

const char* to_string(JointType type) {
  return type == JointType::kRevolute ? "revolute" : "prismatic";
}

Vector6d Joint::screw() const {
  Vector6d s;
  s << omega, v;
  return s;
}

Joint Joint::revolute(std::string name, const Eigen::Vector3d& omega, const Eigen::Vector3d& v) {
  Joint j;
  j.name = std::move(name);
  j.type = JointType::kRevolute;
  j.omega = omega;
  j.v = v;
  return j;
}

Joint Joint::revolute_through(std::string name, const Eigen::Vector3d& omega,
                              const Eigen::Vector3d& point_on_axis) {
  return revolute(std::move(name), omega, -omega.cross(point_on_axis));  // eq. 4
}

Joint Joint::prismatic(std::string name, const Eigen::Vector3d& direction) {
  Joint j;
  j.name = std::move(name);
  j.type = JointType::kPrismatic;
  j.v = direction;
  return j;
}

Joint& Joint::with_limits(double lower_limit, double upper_limit) {
  has_limits = true;
  lower = lower_limit;
  upper = upper_limit;
  return *this;
}

Robot::Robot(std::string name, std::vector<Joint> joints, const Eigen::Matrix4d& home,
             std::string length_unit)
    : name_(std::move(name)),
      length_unit_(std::move(length_unit)),
      chain_joints_(std::move(joints)),
      chain_home_(home) {
  check_chain();
  synthesize_tree();
  finish();
}

Robot::Robot(std::string name, KinematicTree tree, const std::string& base_link,
             const std::string& tip_link, std::string length_unit)
    : name_(std::move(name)), length_unit_(std::move(length_unit)), tree_(std::move(tree)) {
  has_tree_ = true;
  check_tree();
  select_chain(base_link, tip_link);
  check_chain();
  place_links();
  finish();
}

void Robot::check_chain() const {
  const std::string model = "robot '" + name_ + "': ";
  const Eigen::Matrix4d& home = chain_home_;
  if (!home.allFinite()) throw ModelError(model + "home pose M contains NaN or infinity");
  if (!std::isfinite(home.topRightCorner<3, 1>().squaredNorm() * kLengthHeadroom)) {
    throw ModelError(model +
                     "home pose M: the position is too far out (|p| must stay below 1e150)");
  }
  const Eigen::Matrix3d Rm = home.block<3, 3>(0, 0);
  const double ortho = orthonormality_error(Rm);
  if (ortho > 1e-9 || Rm.determinant() <= 0.0) {
    std::ostringstream out;
    out << model << "home pose M is not in SE(3): ||R^T R - I|| = " << ortho
        << ", det R = " << Rm.determinant() << " (allowed: ||R^T R - I|| <= 1e-9, det R > 0)";
    throw ModelError(out.str());
  }
  if (home.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    throw ModelError(model + "home pose M must have last row [0, 0, 0, 1]");
  }

  const std::vector<Joint>& joints = chain_joints_;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const Joint& j = joints[i];
    const std::string where = model + joint_label(j, i) + ": ";
    for (std::size_t k = 0; k < i && !j.name.empty(); ++k) {
      if (joints[k].name == j.name) {
        throw ModelError(where + "joint " + std::to_string(k + 1) +
                         " has the same name: joint names must be unique");
      }
    }
    if (!all_finite(j.omega)) throw ModelError(where + "omega contains NaN or infinity");
    if (!all_finite(j.v)) throw ModelError(where + "v contains NaN or infinity");
    if (!std::isfinite(j.v.squaredNorm() * kLengthHeadroom) ||
        (j.has_limits &&
         !std::isfinite((j.lower * j.lower + j.upper * j.upper) * kLengthHeadroom))) {
      throw ModelError(where + "v or limits too large (lengths must stay below 1e150)");
    }
    if (std::isnan(j.lower) || std::isnan(j.upper)) throw ModelError(where + "limits are NaN");
    if (j.has_limits && (std::isinf(j.lower) || std::isinf(j.upper))) {
      std::ostringstream out;
      out << where << "limits [" << j.lower << ", " << j.upper
          << "] must be finite (a joint without limits gives none)";
      throw ModelError(out.str());
    }
    if (j.has_limits && j.lower > j.upper) {
      std::ostringstream out;
      out << where << "limits: lower " << j.lower << " > upper " << j.upper;
      throw ModelError(out.str());
    }
    if (j.is_revolute()) {
      if (std::abs(j.omega.norm() - 1.0) > kUnitTolerance) {
        throw ModelError(where + "omega " + format_vector(j.omega) +
                         " is not a unit vector (|omega| must be 1 within 1e-9)");
      }
    } else {
      if (j.omega.norm() != 0.0) {
        throw ModelError(where + "a prismatic joint has omega = 0, got " + format_vector(j.omega));
      }
      if (std::abs(j.v.norm() - 1.0) > kUnitTolerance) {
        throw ModelError(where + "v " + format_vector(j.v) +
                         " of a prismatic joint is not a unit vector (|v| must be 1 within 1e-9)");
      }
    }
  }

  // Only with L is the pitch test meaningful: ω·v = 0 beyond 1e-9·L means a helical joint.
  const double L = chain_length_scale(joints, home);
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const Joint& j = joints[i];
    if (j.is_revolute() && std::abs(j.omega.dot(j.v)) > 1e-9 * L) {
      std::ostringstream out;
      out << model << joint_label(j, i) << ": omega . v = " << j.omega.dot(j.v)
          << " is not 0: helical (pitched) joints are not supported; give v = -omega x q";
      throw ModelError(out.str());
    }
  }
}

void Robot::synthesize_tree() {
  const int n = static_cast<int>(chain_joints_.size());
  tree_ = KinematicTree{};
  chain_link_home_.clear();
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  tree_.links.push_back({"link0", -1});
  chain_link_home_.push_back(Eigen::Isometry3d::Identity());
  for (int i = 0; i < n; ++i) {
    const Joint& j = chain_joints_[static_cast<std::size_t>(i)];
    // ω × v is the point of the axis nearest the base origin (v = −ω × q, eq. 4).
    const Eigen::Vector3d p = j.is_revolute() ? Eigen::Vector3d(j.omega.cross(j.v)) : previous;
    TreeJoint t;
    t.name = j.name;
    t.type = j.is_revolute() ? TreeJointType::kRevolute : TreeJointType::kPrismatic;
    t.parent_link = i;
    t.child_link = i + 1;
    t.origin.head<3>() = p - previous;
    t.axis = j.is_revolute() ? j.omega : j.v;
    t.has_limits = j.has_limits;
    t.lower = j.lower;
    t.upper = j.upper;
    tree_.joints.push_back(t);
    tree_.links.push_back({"link" + std::to_string(i + 1), i});
    chain_link_home_.push_back(Eigen::Isometry3d(Eigen::Translation3d(p)));
    previous = p;
  }
  TreeJoint tool;
  tool.name = "tool_mount";
  tool.parent_link = n;
  tool.child_link = n + 1;
  Eigen::Matrix4d mount = chain_home_;
  mount.topRightCorner<3, 1>() -= previous;
  tool.origin = pose_to_vector(mount, "robot '" + name_ + "': home pose M");
  tree_.joints.push_back(tool);
  tree_.links.push_back({"tool", n});
  chain_link_home_.push_back(Eigen::Isometry3d(chain_home_));
  base_link_ = 0;
  tip_link_ = n + 1;
  tree_joint_of_.resize(static_cast<std::size_t>(n));
  chain_index_of_.assign(static_cast<std::size_t>(n) + 1, -1);
  link_depth_.resize(static_cast<std::size_t>(n) + 2);
  for (int i = 0; i < n; ++i) {
    tree_joint_of_[static_cast<std::size_t>(i)] = i;
    chain_index_of_[static_cast<std::size_t>(i)] = i;
  }
  for (int l = 0; l <= n + 1; ++l) link_depth_[static_cast<std::size_t>(l)] = std::min(l, n);
  rest_values_.assign(static_cast<std::size_t>(n) + 1, 0.0);
}

void Robot::check_tree() const {
  const std::string model = "robot '" + name_ + "': ";
  const std::vector<Link>& links = tree_.links;
  const std::vector<TreeJoint>& joints = tree_.joints;
  if (links.empty()) throw ModelError(model + "the tree has no link");
  if (links.size() != joints.size() + 1) {
    throw ModelError(model + "the tree has " + std::to_string(links.size()) + " links and " +
                     std::to_string(joints.size()) + " joints: a tree has one joint fewer");
  }
  std::map<std::string_view, int> link_names, joint_names;
  for (std::size_t l = 0; l < links.size(); ++l) {
    const Link& link = links[l];
    if (!link_names.emplace(link.name, 0).second) {
      throw ModelError(model + "two links are named '" + link.name + "'");
    }
    const bool root = l == 0;
    if (root != (link.parent_joint < 0)) {
      throw ModelError(model + "link '" + link.name + "': " +
                       (root ? "the first link is the root and has no parent joint"
                             : "only the first link, the root, has no parent joint"));
    }
    if (root) continue;
    if (link.parent_joint >= static_cast<int>(joints.size()) ||
        joints[static_cast<std::size_t>(link.parent_joint)].child_link != static_cast<int>(l)) {
      throw ModelError(model + "link '" + link.name +
                       "': its parent joint does not name it as "
                       "its child");
    }
  }
  for (const TreeJoint& j : joints) {
    const std::string where = model + "joint '" + j.name + "': ";
    if (!joint_names.emplace(j.name, 0).second) {
      throw ModelError(model + "two joints are named '" + j.name + "'");
    }
    if (j.parent_link < 0 || j.parent_link >= j.child_link ||
        j.child_link >= static_cast<int>(links.size())) {
      throw ModelError(where +
                       "its parent link must come before its child link in the list of "
                       "links");
    }
    try {
      pose_from_vector(j.origin, where + "origin");
    } catch (const InputError& e) {
      throw ModelError(e.what());
    }
    if (j.is_movable() && (!j.axis.allFinite() || std::abs(j.axis.norm() - 1.0) > kUnitTolerance)) {
      throw ModelError(where + "axis " + format_vector(j.axis) +
                       " is not a unit vector (|axis| must be 1 within 1e-9)");
    }
    if (std::isnan(j.lower) || std::isnan(j.upper) ||
        (j.has_limits && (!std::isfinite(j.lower) || !std::isfinite(j.upper)))) {
      std::ostringstream out;
      out << where << "limits [" << j.lower << ", " << j.upper << "] must be finite";
      throw ModelError(out.str());
    }
    if (j.has_limits && j.lower > j.upper) {
      std::ostringstream out;
      out << where << "limits: lower " << j.lower << " > upper " << j.upper;
      throw ModelError(out.str());
    }
    if (j.rest) {
      const double r = *j.rest;
      if (!std::isfinite(r) || (j.has_limits && (r < j.lower || r > j.upper))) {
        std::ostringstream out;
        out << where << "rest value " << r << " is outside its limits [" << j.lower << ", "
            << j.upper << "]";
        throw ModelError(out.str());
      }
    }
  }
}

int Robot::link_index(std::string_view link) const {
  for (std::size_t l = 0; l < link_names_.size(); ++l) {
    if (link_names_[l] == link) return static_cast<int>(l);
  }
  std::string names;
  for (const std::string& n : link_names_) names += (names.empty() ? "" : ", ") + n;
  throw InputError("robot '" + name_ + "' has no link named '" + std::string(link) +
                   "' (links: " + names + "; `screwik info` lists them)");
}

void Robot::select_chain(const std::string& base_link, const std::string& tip_link) {
  link_names_.clear();
  for (const Link& l : tree_.links) link_names_.push_back(l.name);
  const auto find = [&](const std::string& name, const char* role) {
    for (std::size_t l = 0; l < link_names_.size(); ++l) {
      if (link_names_[l] == name) return static_cast<int>(l);
    }
    std::string names;
    for (const std::string& n : link_names_) names += (names.empty() ? "" : ", ") + n;
    throw ModelError("no link named '" + name + "' (the " + role + " link); links: " + names);
  };
  base_link_ = base_link.empty() ? 0 : find(base_link, "base");
  const std::string& base = link_names_[static_cast<std::size_t>(base_link_)];
  if (tip_link.empty()) {
    std::vector<std::string> leaves;
    for (int leaf : leaves_below(tree_, base_link_)) {
      leaves.push_back(link_names_[static_cast<std::size_t>(leaf)]);
    }
    if (leaves.size() != 1) {
      std::sort(leaves.begin(), leaves.end());
      std::string names;
      for (const std::string& leaf : leaves) names += (names.empty() ? "" : ", ") + leaf;
      throw ModelError("no tip link given and link '" + base + "' has " +
                       std::to_string(leaves.size()) + " leaf links below it (" + names +
                       "): name the tip link (`screwik info` lists the tree)");
    }
    tip_link_ = find(leaves.front(), "tip");
    tip_is_the_one_leaf_ = true;
  } else {
    tip_link_ = find(tip_link, "tip");
    tip_is_the_one_leaf_ = false;
  }
  const std::string& tip = link_names_[static_cast<std::size_t>(tip_link_)];
  if (base_link_ == tip_link_) throw ModelError("base and tip are the same link '" + base + "'");

  std::vector<int> path;  // tree joints from the tip up, reversed below
  for (int l = tip_link_; l != base_link_;) {
    const int j = tree_.links[static_cast<std::size_t>(l)].parent_joint;
    if (j < 0) {
      throw ModelError("tip link '" + tip + "' is not below base link '" + base +
                       "': going up from '" + tip + "' reaches the root link '" +
                       link_names_[static_cast<std::size_t>(l)] + "' without passing '" + base +
                       "'");
    }
    path.push_back(j);
    l = tree_.joints[static_cast<std::size_t>(j)].parent_link;
  }
  std::reverse(path.begin(), path.end());

  // T is the frame of the current link in the base link's frame at the zero configuration.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  chain_joints_.clear();
  tree_joint_of_.clear();
  chain_index_of_.assign(tree_.joints.size(), -1);
  for (int index : path) {
    const TreeJoint& j = tree_.joints[static_cast<std::size_t>(index)];
    T = T * pose_from_vector(j.origin, "joint '" + j.name + "'");
    if (j.type == TreeJointType::kFixed) continue;
    if (!j.is_movable()) {
      throw ModelError("joint '" + j.name + "' is " +
                       (j.type == TreeJointType::kFloating ? "a floating" : "a planar") +
                       " joint: only revolute, continuous, prismatic and fixed joints can be on "
                       "the chain from '" +
                       base + "' to '" + tip + "'");
    }
    // A revolute joint turns about ω = R·axis through the joint frame's origin p: v = −ω × p.
    chain_joints_.push_back(
        j.type == TreeJointType::kRevolute
            ? Joint::revolute_through(j.name, T.linear() * j.axis, T.translation())
            : Joint::prismatic(j.name, T.linear() * j.axis));
    if (j.has_limits) chain_joints_.back().with_limits(j.lower, j.upper);
    chain_index_of_[static_cast<std::size_t>(index)] = static_cast<int>(tree_joint_of_.size());
    tree_joint_of_.push_back(index);
  }
  if (chain_joints_.empty()) {
    throw ModelError("the chain from '" + base + "' to '" + tip + "' has no movable joint");
  }
  chain_home_ = T.matrix();
}

void Robot::place_links() {
  const std::size_t links = tree_.links.size();
  rest_values_.assign(tree_.joints.size(), 0.0);
  for (std::size_t j = 0; j < tree_.joints.size(); ++j) {
    const TreeJoint& joint = tree_.joints[j];
    if (chain_index_of_[j] < 0) rest_values_[j] = held_value(joint);
  }
  // From the base outward: down a joint, child = parent · origin · motion; up one, the inverse.
  std::vector<std::vector<int>> children(links);
  for (std::size_t j = 0; j < tree_.joints.size(); ++j) {
    children[static_cast<std::size_t>(tree_.joints[j].parent_link)].push_back(static_cast<int>(j));
  }
  chain_link_home_.assign(links, Eigen::Isometry3d::Identity());
  link_depth_.assign(links, 0);
  std::vector<bool> placed(links, false);
  std::vector<int> pending{base_link_};
  placed[static_cast<std::size_t>(base_link_)] = true;
  while (!pending.empty()) {
    const auto l = static_cast<std::size_t>(pending.back());
    pending.pop_back();
    for (int j : children[l]) {
      const TreeJoint& joint = tree_.joints[static_cast<std::size_t>(j)];
      const auto child = static_cast<std::size_t>(joint.child_link);
      if (placed[child]) continue;
      chain_link_home_[child] =
          chain_link_home_[l] * joint.transform(rest_values_[static_cast<std::size_t>(j)]);
      link_depth_[child] = link_depth_[l] + (chain_index_of_[static_cast<std::size_t>(j)] >= 0);
      placed[child] = true;
      pending.push_back(joint.child_link);
    }
    const int up = tree_.links[l].parent_joint;
    if (up < 0) continue;
    const TreeJoint& joint = tree_.joints[static_cast<std::size_t>(up)];
    const auto parent = static_cast<std::size_t>(joint.parent_link);
    if (placed[parent]) continue;
    chain_link_home_[parent] =
        chain_link_home_[l] * joint.transform(rest_values_[static_cast<std::size_t>(up)]).inverse();
    placed[parent] = true;
    pending.push_back(joint.parent_link);
  }
}

void Robot::finish() {
  if (link_names_.empty()) {
    for (const Link& l : tree_.links) link_names_.push_back(l.name);
  }
  const std::string model = "robot '" + name_ + "': ";
  const Eigen::Isometry3d base = pose_from_vector(base_, model + "base offset");
  const Eigen::Isometry3d tool = pose_from_vector(tool_, model + "tool offset");
  const bool moved = !base.isApprox(Eigen::Isometry3d::Identity(), 0.0);
  joints_ = chain_joints_;
  if (moved) {
    for (Joint& j : joints_) {
      const Eigen::Vector3d w = base.linear() * j.omega;
      j.v = base.linear() * j.v + base.translation().cross(w);
      j.omega = w;
    }
  }
  const Eigen::Matrix4d tool_home =
      tool.isApprox(Eigen::Isometry3d::Identity(), 0.0) ? chain_home_ : chain_home_ * tool.matrix();
  home_ = moved ? Eigen::Matrix4d(base.matrix() * tool_home) : tool_home;
  link_home_.resize(chain_link_home_.size());
  for (std::size_t l = 0; l < link_home_.size(); ++l) {
    link_home_[l] = moved ? base * chain_link_home_[l] : chain_link_home_[l];
  }
  // L does not depend on where the base stands: it is measured in the base link's frame.
  length_scale_ = chain_length_scale(chain_joints_, tool_home);
  default_lambda_ = estimate_lambda(*this);

  Fingerprint fingerprint;
  fingerprint.add(dof());
  fingerprint.add(link_count());
  for (const Joint& j : joints_) {
    fingerprint.add(static_cast<int>(j.type));
    fingerprint.add(j.has_limits ? 1 : 0);
    for (int k = 0; k < 3; ++k) fingerprint.add(j.omega[k]);
    for (int k = 0; k < 3; ++k) fingerprint.add(j.v[k]);
    if (j.has_limits) {
      fingerprint.add(j.lower);
      fingerprint.add(j.upper);
    }
  }
  for (int k = 0; k < 16; ++k) fingerprint.add(home_(k));
  fingerprint_ = fingerprint.value();
}

int Robot::tree_joint_of(int chain_joint) const {
  return tree_joint_of_[static_cast<std::size_t>(chain_joint)];
}

int Robot::chain_index_of(int tree_joint) const {
  return chain_index_of_[static_cast<std::size_t>(tree_joint)];
}

double Robot::rest_value(int tree_joint) const {
  return rest_values_[static_cast<std::size_t>(tree_joint)];
}

Robot Robot::with_tool(const Eigen::Matrix4d& T) const {
  return with_tool(pose_to_vector(T, "robot '" + name_ + "': tool offset"));
}

// finish() checks the offsets.
Robot Robot::with_tool(const PoseVector& T) const {
  Robot robot = *this;
  robot.tool_ = T;
  robot.finish();
  return robot;
}

Robot Robot::with_base(const Eigen::Matrix4d& T) const {
  return with_base(pose_to_vector(T, "robot '" + name_ + "': base offset"));
}

Robot Robot::with_base(const PoseVector& T) const {
  Robot robot = *this;
  robot.base_ = T;
  robot.finish();
  return robot;
}

Robot Robot::with_rest(std::string_view joint, double value) const {
  const std::string where = "robot '" + name_ + "': joint '" + std::string(joint) + "': ";
  for (std::size_t j = 0; j < tree_.joints.size(); ++j) {
    const TreeJoint& t = tree_.joints[j];
    if (t.name != joint) continue;
    if (chain_index_of_[j] >= 0) {
      throw InputError(where +
                       "it is on the chain, so q gives its value: a rest value is for "
                       "joints on no chain");
    }
    if (!t.is_movable()) {
      throw InputError(where + "it is " + to_string(t.type) +
                       ": only revolute and prismatic "
                       "joints take a rest value");
    }
    if (!std::isfinite(value) || (t.has_limits && (value < t.lower || value > t.upper))) {
      std::ostringstream out;
      out << where << "rest value " << value << " is outside its limits [" << t.lower << ", "
          << t.upper << "]";
      throw InputError(out.str());
    }
    Robot robot = *this;
    robot.tree_.joints[j].rest = value;
    robot.place_links();
    robot.finish();
    return robot;
  }
  std::string names;
  for (const TreeJoint& t : tree_.joints) names += (names.empty() ? "" : ", ") + t.name;
  throw InputError("robot '" + name_ + "' has no joint named '" + std::string(joint) +
                   "' (joints: " + names + "; `screwik info` lists them)");
}

Eigen::VectorXd Robot::nominal_configuration() const {
  Eigen::VectorXd q(dof());
  for (int i = 0; i < dof(); ++i) {
    const Joint& j = joint(i);
    q[i] = j.has_limits ? 0.5 * (j.lower + j.upper) : 0.0;
  }
  return q;
}

bool Robot::within_limits(const Eigen::VectorXd& q, double slack) const {
  if (q.size() != dof() || !q.allFinite()) return false;
  for (int i = 0; i < dof(); ++i) {
    const Joint& j = joint(i);
    if (j.has_limits && (q[i] < j.lower - slack || q[i] > j.upper + slack)) return false;
  }
  return true;
}

void Robot::check_configuration(const Eigen::VectorXd& q, const char* what) const {
  if (q.size() != dof()) {
    std::ostringstream out;
    out << what << " has " << q.size() << " values, but robot '" << name_ << "' has " << dof()
        << " joints";
    throw InputError(out.str());
  }
  for (int i = 0; i < dof(); ++i) {
    if (!std::isfinite(q[i])) {
      std::ostringstream out;
      out << what << ": value " << i + 1 << " (joint '" << joint(i).name << "') is " << q[i];
      throw InputError(out.str());
    }
  }
}

Robot Robot::scaled(double k, std::string length_unit) const {
  Robot robot = *this;
  robot.length_unit_ = std::move(length_unit);
  robot.tool_.head<3>() *= k;
  robot.base_.head<3>() *= k;
  if (has_tree_) {
    for (TreeJoint& j : robot.tree_.joints) {
      j.origin.head<3>() *= k;
      if (j.type != TreeJointType::kPrismatic) continue;
      j.lower *= k;
      j.upper *= k;
      if (j.rest) *j.rest *= k;
    }
    robot.select_chain(link_names_[static_cast<std::size_t>(base_link_)],
                       link_names_[static_cast<std::size_t>(tip_link_)]);
    robot.check_chain();
    robot.place_links();
  } else {
    for (Joint& j : robot.chain_joints_) {
      if (j.is_revolute()) {
        j.v *= k;
      } else if (j.has_limits) {
        j.lower *= k;
        j.upper *= k;
      }
    }
    robot.chain_home_.block<3, 1>(0, 3) *= k;
    robot.check_chain();
    robot.synthesize_tree();
  }
  robot.finish();
  return robot;
}

}  // namespace screwik
