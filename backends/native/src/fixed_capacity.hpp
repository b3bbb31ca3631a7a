// Joint-sized vectors and matrices of the native backends. They have a fixed maximum capacity
// (kMaxNativeDof), so they live on the stack or inside the workspace, and Eigen's decompositions
// run on them without touching the heap (Eigen guarantees that only for bounded sizes).
#pragma once

#include <Eigen/Core>

namespace screwik::native {

inline constexpr int kMaxNativeDof = 64;
using DofVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxNativeDof, 1>;
using DofMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxNativeDof, kMaxNativeDof>;
using SpaceJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxNativeDof>;

}  // namespace screwik::native
