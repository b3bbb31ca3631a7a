// A serial robot in the product-of-exponentials form (paper eqs. 1–9): a list of joints, each a
// screw axis expressed in the base frame at the home pose, and the home pose M of the tool.
//
// The chain is part of a kinematic tree (kinematic_tree.hpp) that holds every link of the model:
// links fixed to a chain link move with it, joints on no chain are held at their rest values.
// Goals act on the tool: the tip link's frame times the tool offset, in the world frame, which
// is the base link's frame times the base offset. joints() and home() are in the world frame and
// include both offsets; chain_home() is M without them.
//
// A Robot is immutable once built and safe to share between threads (Pinocchio's Model); every
// temporary a computation needs lives in a Workspace (workspace.hpp).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "screwik/kinematic_tree.hpp"
#include "screwik/lie_group.hpp"

namespace screwik {

enum class JointType { kRevolute, kPrismatic };

const char* to_string(JointType type);

struct Joint {
  std::string name;
  JointType type = JointType::kRevolute;
  // Revolute: unit ω and v = −ω × q (zero pitch, ω·v = 0). Prismatic: ω = 0 and unit v.
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  bool has_limits = false;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();

  Vector6d screw() const;
  bool is_revolute() const { return type == JointType::kRevolute; }
  bool is_prismatic() const { return type == JointType::kPrismatic; }
  // A revolute joint without limits turns freely; its angle is reported wrapped to (−π, π].
  bool is_continuous() const { return is_revolute() && !has_limits; }

  static Joint revolute(std::string name, const Eigen::Vector3d& omega, const Eigen::Vector3d& v);
  static Joint revolute_through(std::string name, const Eigen::Vector3d& omega,
                                const Eigen::Vector3d& point_on_axis);
  static Joint prismatic(std::string name, const Eigen::Vector3d& direction);
  Joint& with_limits(double lower_limit, double upper_limit);
};

class Robot {
 public:
  // Validates the chain; throws ModelError naming the joint and field that is wrong (a joint's
  // name, when given, must differ from every other joint's: names select joints).
  // Its tree is the chain itself: links "link0" (the base) to "link<n>", link i at the point of
  // joint i's axis nearest the base origin (at the base origin for a prismatic joint's), and the
  // link "tool" at M.
  Robot(std::string name, std::vector<Joint> joints, const Eigen::Matrix4d& home,
        std::string length_unit = "");
  // The chain of `tree` from link `base_link` down to link `tip_link`; an empty base means the
  // root, an empty tip the one leaf link below the base. Throws ModelError naming the link or
  // joint: an unknown link, several leaves, a base that is not above the tip, a floating or
  // planar joint on the chain, a rest value outside its joint's limits, a malformed tree.
  Robot(std::string name, KinematicTree tree, const std::string& base_link,
        const std::string& tip_link, std::string length_unit);

  const std::string& name() const { return name_; }
  const std::string& length_unit() const { return length_unit_; }
  int dof() const { return static_cast<int>(joints_.size()); }
  const std::vector<Joint>& joints() const { return joints_; }
  const Joint& joint(int i) const { return joints_[static_cast<std::size_t>(i)]; }
  // T_base · M · T_tool: the tool pose at the zero configuration, in the world frame.
  const Eigen::Matrix4d& home() const { return home_; }
  // M: the tip link's frame at the zero configuration, in the base link's frame.
  const Eigen::Matrix4d& chain_home() const { return chain_home_; }
  // joints() in the base link's frame, without the base offset.
  const std::vector<Joint>& chain_joints() const { return chain_joints_; }

  // The tree; false from has_tree() when it was made from the joint list (first constructor).
  const KinematicTree& tree() const { return tree_; }
  bool has_tree() const { return has_tree_; }
  // Every link's name, root first (the order of link_poses); link_index throws InputError naming
  // the link when there is none of that name.
  const std::vector<std::string>& link_names() const { return link_names_; }
  int link_count() const { return static_cast<int>(link_names_.size()); }
  int link_index(std::string_view link) const;
  int base_link() const { return base_link_; }
  int tip_link() const { return tip_link_; }
  // True when no tip link was named and the one leaf below the base was taken.
  bool tip_is_the_one_leaf() const { return tip_is_the_one_leaf_; }
  // The tree joint of chain joint i, and the chain index of a tree joint (-1: on no chain).
  int tree_joint_of(int chain_joint) const;
  int chain_index_of(int tree_joint) const;
  // The value a tree joint is held at: its rest value off the chain, 0 on it.
  double rest_value(int tree_joint) const;
  // How many chain joints lie between the base and the link: link_poses composes the first
  // that many joint transforms with link_home(link).
  int link_depth(int link) const { return link_depth_[static_cast<std::size_t>(link)]; }
  // The link's frame at the zero configuration, in the world frame.
  const Eigen::Isometry3d& link_home(int link) const {
    return link_home_[static_cast<std::size_t>(link)];
  }
  // The origin of the link's parent joint in the world frame at the zero configuration: the
  // link frame's origin (a joint places its child's frame there); the root's own origin.
  Eigen::Vector3d joint_origin(int link) const { return link_home(link).translation(); }

  // The offsets, as given (identity by default): x y z qw qx qy qz in the model's unit.
  const PoseVector& tool() const { return tool_; }
  const PoseVector& base() const { return base_; }
  // Copies with the tool offset T_tool (tip link → tool) or the base offset T_base (world → base
  // link) replaced; throw InputError when T is not rigid.
  Robot with_tool(const Eigen::Matrix4d& T) const;
  Robot with_tool(const PoseVector& T) const;
  Robot with_base(const Eigen::Matrix4d& T) const;
  Robot with_base(const PoseVector& T) const;
  // A copy with the off-chain joint held at `value`; throws InputError for an unknown joint, a
  // joint on the chain, or a value outside its limits.
  Robot with_rest(std::string_view joint, double value) const;

  // The length scale L: ‖p_M‖ + the largest distance of a revolute axis from the base origin
  // + Σ over prismatic joints of max(|lower|, |upper|) (a prismatic joint without limits counts
  // as the revolute part of L). Scaling the model's lengths by k scales L by k. L = 1 for a model
  // whose every length is zero.
  double length_scale() const { return length_scale_; }

  // λ of paper eq. 75 for this robot, estimate_lambda(*this) (objective.hpp), computed once.
  double default_lambda() const { return default_lambda_; }

  // A hash of what the robot is — joint types, screws, limits and M, not its name — so that a
  // workspace can tell the robot it was made for from another with the same joint count.
  std::uint64_t fingerprint() const { return fingerprint_; }

  // The middle of the limits, 0 for a joint without limits: the nominal seed (TRAC-IK's choice).
  Eigen::VectorXd nominal_configuration() const;
  // True when q has dof() finite entries within the limits (to `slack`).
  bool within_limits(const Eigen::VectorXd& q, double slack = 0.0) const;
  // Throws InputError unless q has dof() finite values.
  void check_configuration(const Eigen::VectorXd& q, const char* what = "joint vector") const;

  // A copy with every length multiplied by k (screw v, home position, prismatic limits, the
  // tree's origins, the offsets' positions).
  Robot scaled(double k, std::string length_unit) const;

 private:
  void check_chain() const;
  void synthesize_tree();
  void check_tree() const;
  void select_chain(const std::string& base_link, const std::string& tip_link);
  void place_links();
  void finish();

  std::string name_;
  std::vector<Joint> joints_;
  Eigen::Matrix4d home_ = Eigen::Matrix4d::Identity();
  std::string length_unit_;
  std::vector<Joint> chain_joints_;  // joints_ before the base offset
  Eigen::Matrix4d chain_home_ = Eigen::Matrix4d::Identity();
  KinematicTree tree_;
  bool has_tree_ = false;
  std::vector<std::string> link_names_;
  int base_link_ = 0;
  int tip_link_ = 0;
  bool tip_is_the_one_leaf_ = false;
  std::vector<int> tree_joint_of_;   // per chain joint
  std::vector<int> chain_index_of_;  // per tree joint
  std::vector<double> rest_values_;  // per tree joint
  std::vector<int> link_depth_;
  std::vector<Eigen::Isometry3d> chain_link_home_;  // in the base link's frame
  std::vector<Eigen::Isometry3d> link_home_;        // in the world frame
  PoseVector tool_ = identity_pose_vector();
  PoseVector base_ = identity_pose_vector();
  double length_scale_ = 1.0;
  double default_lambda_ = 1.0;
  std::uint64_t fingerprint_ = 0;
};

}  // namespace screwik
