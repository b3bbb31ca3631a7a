// The path of the paper's Simulation IV, which the paper shows (Figure 5) but does not give in
// numbers; this is our definition.
//
// The letter F, 200 mm tall and 120 mm wide, drawn in the plane x = 400 mm of the UR5 base frame
// (the built-in model, Table 2), facing +x: the vertical bar runs along z at y = −60 mm from
// z = 100 mm (bottom) to z = 300 mm (top), the top bar along y at z = 300 mm from y = −60 to
// y = +60 mm, the middle bar at z = 200 mm from y = −60 to y = +30 mm (90 mm, 3/4 of the top).
// The tool cannot leave the path, so the pen-up move from the top bar's end (y = 60, z = 300)
// to the middle bar's start (y = −60, z = 200) is a straight segment drawn like the strokes.
// Four segments: up the vertical bar, the top bar, the move, the middle bar.
//
// Timing: each segment gets a share of the duration proportional to its length and is traversed
// with quintic (minimum-jerk) timing s(τ) = 10τ³ − 15τ⁴ + 6τ⁵, so the tool starts and stops each
// segment at rest with zero acceleration. The orientation is constant, as in the paper: the tool's
// y axis along the base's y, its x and z axes opposite to the base's, R = diag(−1, 1, −1).
//
// Lengths are in the model's unit: mm as given, scaled by `millimetres_to_model` (0.001 for a
// model in metres).
#pragma once

#include <vector>

#include "pose_path.hpp"

namespace screwik::cli {

// Corners of the letter in the base frame (mm), in drawing order: the segment ends.
std::vector<Eigen::Vector3d> letter_f_corners_mm();

// s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ on τ ∈ [0, 1]: s(0) = 0, s(1) = 1, zero velocity and acceleration at
// both ends.
double quintic_timing(double tau);

// The most poses letter_f_path makes: 100 times the paper's path (1 kHz for 200 s), whose
// trajectory stays under 100 MB.
inline constexpr int kMaxLetterFPoses = 200'001;

// Samples t = 0, 1/rate, …, duration (duration·rate + 1 poses: 2001 for 20 s at 100 Hz).
// Throws InputError for a non-positive rate or duration, or for more than kMaxLetterFPoses poses.
std::vector<TimedPose> letter_f_path(double rate_hz, double duration_s,
                                     double millimetres_to_model);

}  // namespace screwik::cli
