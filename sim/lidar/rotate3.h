#pragma once
// 3x3 matrix times 3-vector in scalar code, bit-identical to Eigen's Matrix3d * Vector3d.
//
// Why: the LiDAR simulator rotates every ray (12 M per default run). Through Eigen the compiler
// kept the per-ray matrix on the stack, written as pairs of doubles in storage order and read
// back as column pairs that straddle two of those writes; every such load missed the
// store-to-load forward and stalled the ray loop. Scalar code keeps the terms in registers.
//
// The sums are grouped exactly as Eigen groups them in this build (SSE2, no FMA): rows 0 and 1
// are one packet accumulated column by column, ((m0 x + m1 y) + m2 z); row 2 is the scalar
// reduction, which Eigen splits as m0 x + (m1 y + m2 z). So outputs stay bit for bit the same;
// tests/sim/lidar/rotate3_test.cpp checks that against Eigen.
#include <Eigen/Core>

namespace winta::sim {

// R * v.
inline Eigen::Vector3d rotate3(const Eigen::Matrix3d& R, const Eigen::Vector3d& v) {
  const double x = v.x(), y = v.y(), z = v.z();
  return {(R(0, 0) * x + R(0, 1) * y) + R(0, 2) * z, (R(1, 0) * x + R(1, 1) * y) + R(1, 2) * z,
          R(2, 0) * x + (R(2, 1) * y + R(2, 2) * z)};
}

// (R0 + f * dR) * v, the matrix formed element by element as Eigen's R0 + f * dR does.
inline Eigen::Vector3d rotate3_lerped(const Eigen::Matrix3d& R0, const Eigen::Matrix3d& dR, double f,
                                      const Eigen::Vector3d& v) {
  const auto m = [&](int i, int j) { return R0(i, j) + f * dR(i, j); };
  const double x = v.x(), y = v.y(), z = v.z();
  return {(m(0, 0) * x + m(0, 1) * y) + m(0, 2) * z, (m(1, 0) * x + m(1, 1) * y) + m(1, 2) * z,
          m(2, 0) * x + (m(2, 1) * y + m(2, 2) * z)};
}

}  // namespace winta::sim
