// The targets file of `screwik solve` and `screwik compare`:
//   {"targets": [{"pose": [[r00,r01,r02,px],[r10,r11,r12,py],[r20,r21,r22,pz],[0,0,0,1]],
//                 "seed": [0.1, 0.2, ...]}]}
// Each target is one goal (goal.hpp): {"pose": 4x4}, {"position": [x, y, z]}, {"rotation": 3x3}
// or {"position": [x, y, z], "axis": [ax, ay, az], "direction": [dx, dy, dz]} (a unit tool-frame
// axis along a unit base-frame direction), a bounded goal {"pose": 4x4, "bounds": [bx, by, bz,
// brx, bry, brz], "bounds_frame": "tool" | "base"} (a bound null or "inf": free; the frame
// defaults to "tool") or a weighted goal {"pose": 4x4, "weights": [wx, wy, wz, wrx, wry, wrz],
// "weights_frame": "tool" | "base"}, optionally with "goal": "pose" | "position" | "orientation" |
// "axis" | "bounded" | "weighted", which must agree with the fields. `seed` (the initial guess Θ₀)
// is optional. Malformed input is an InputError that names the file, the target (1-based) and the
// field.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "screwik/robot.hpp"
#include "screwik/target.hpp"

namespace screwik {

// A pose is a rigid transform when its rotation is in SO(3) to this bound on ‖RᵀR − I‖_F.
inline constexpr double kRotationTolerance = 1e-6;

struct AcceptedPose {
  Eigen::Matrix4d pose;
  double projection_distance = 0.0;  // ‖R_projected − R_given‖_F; 0 without orthonormalize
};

// A pose as the user gave it, checked to be a rigid transform; the check the reader applies to
// every target, for poses from elsewhere too. Throws InputError, prefixed by `where`, for a
// non-finite entry, a last row other than [0 0 0 1], or (without `orthonormalize`) a rotation
// with ‖RᵀR − I‖_F > kRotationTolerance or det R ≤ 0; the message names the command line's
// --orthonormalize, the way users meet this check. With `orthonormalize` the rotation is
// projected onto SO(3) (SVD, the closest rotation in the Frobenius norm).
AcceptedPose accept_target_pose(const Eigen::Matrix4d& pose, bool orthonormalize,
                                const std::string& where);

struct TargetFile {
  std::vector<Target> targets;
  // With orthonormalize: the largest ‖R_projected − R_given‖_F and the (0-based) target index.
  double largest_projection = 0.0;
  int largest_projection_target = -1;
};

// Throws InputError naming the file, the target and the field for an unreadable file, malformed
// JSON, a missing or unknown key, an empty target list, a non-finite or non-numeric value, a pose
// or rotation that is not a rigid transform (accept_target_pose), fields of two goals in one
// target (a position-only target with a rotation), an axis or direction that is not a unit vector,
// a "goal" that disagrees with the fields, or a seed whose length is not the robot's joint count.
// A target other than a pose gets Target::goal.
TargetFile read_target_file(const std::string& path, const Robot& robot, bool orthonormalize);

// Writes `targets` (each by its goal) in the format above, every number to full precision, so
// read_target_file returns them exactly. Throws InputError when the file cannot be written.
void write_target_file(const std::string& path, const std::vector<Target>& targets);

}  // namespace screwik
