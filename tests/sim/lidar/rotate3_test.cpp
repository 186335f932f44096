// rotate3 / rotate3_lerped: bit-identical to Eigen's Matrix3d * Vector3d (the LiDAR simulator's
// outputs depend on it bit for bit).
#include "sim/lidar/rotate3.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstring>
#include <random>

namespace winta::sim {
namespace {

bool same_bits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

TEST(Rotate3, BitIdenticalToEigenProduct) {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int mismatches = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    Eigen::Matrix3d R;
    Eigen::Vector3d v;
    for (int k = 0; k < 9; ++k) R.data()[k] = u(gen) * (trial % 3 == 0 ? 1e3 : 1.0);
    for (int k = 0; k < 3; ++k) v[k] = u(gen);
    const Eigen::Vector3d eigen = R * v;
    mismatches += !same_bits(rotate3(R, v), eigen);
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(Rotate3, LerpedBitIdenticalToEigenLerpThenProduct) {
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int mismatches = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    Eigen::Matrix3d R0, R1;
    Eigen::Vector3d v;
    for (int k = 0; k < 9; ++k) {
      R0.data()[k] = u(gen);
      R1.data()[k] = R0.data()[k] + 1e-3 * u(gen);
    }
    for (int k = 0; k < 3; ++k) v[k] = u(gen);
    const double f = 0.5 * (u(gen) + 1.0);
    const Eigen::Matrix3d dR = R1 - R0;
    const Eigen::Matrix3d R = R0 + f * (R1 - R0);  // the simulator's former per-ray lerp
    const Eigen::Vector3d eigen = R * v;
    mismatches += !same_bits(rotate3_lerped(R0, dR, f, v), eigen);
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(Rotate3, RotatesUnitAxes) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(rotate3(R, Eigen::Vector3d::Unit(k)).isApprox(R.col(k), 1e-15));
    EXPECT_TRUE(rotate3_lerped(R, Eigen::Matrix3d::Zero(), 0.7, Eigen::Vector3d::Unit(k)).isApprox(R.col(k), 1e-15));
  }
}

}  // namespace
}  // namespace winta::sim
