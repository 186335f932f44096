#include "estimator/methods/lio_velocity_covariance.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace winta::est {

Eigen::Matrix3d lio_body_velocity_covariance(const OdometrySample& sample, double sigma_floor_mps, double inflation) {
  const double floor2 = sigma_floor_mps * sigma_floor_mps;
  const Eigen::Matrix3d& P_l = sample.cov_vel_l;
  if (!P_l.allFinite() || P_l.isZero(0.0)) return Eigen::Matrix3d::Identity() * floor2;
  const Eigen::Matrix3d R_l_b = sample.q_l_b.normalized().toRotationMatrix();
  Eigen::Matrix3d C_b = inflation * (R_l_b.transpose() * P_l * R_l_b);
  C_b = 0.5 * (C_b + C_b.transpose());
  // eigenvalue floor: C = V max(Lambda, floor^2) V^T
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(C_b);
  const Eigen::Vector3d lam = eig.eigenvalues().cwiseMax(floor2);
  return eig.eigenvectors() * lam.asDiagonal() * eig.eigenvectors().transpose();
}

double correlated_noise_inflation(double dt_s, double tau_s) {
  if (!(tau_s > 0.0) || !(dt_s > 0.0)) return 1.0;
  const double rho = std::exp(-dt_s / tau_s);
  return (1.0 + rho) / (1.0 - rho);
}

}  // namespace winta::est
