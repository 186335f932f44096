#include "estimator/lio/plane_fit.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace winta::est {

Plane fit_plane(const std::vector<Eigen::Vector3f>& points, double threshold_m, double min_extent_m) {
  return fit_plane(points.data(), points.size(), threshold_m, min_extent_m);
}

Plane fit_plane(const Eigen::Vector3f* points, std::size_t n, double threshold_m, double min_extent_m) {
  Plane plane;
  if (n < 3) return plane;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) mean += points[i].cast<double>();
  mean /= static_cast<double>(n);
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d d = points[i].cast<double>() - mean;
    scatter.noalias() += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(scatter);
  // A line (two small eigenvalues) has no defined normal.
  const Eigen::Vector3d ev = eig.eigenvalues();
  if (!(ev(1) > 1e-9) || !std::isfinite(ev(0))) return plane;
  if (ev(1) < min_extent_m * min_extent_m * static_cast<double>(n)) return plane;
  plane.normal = eig.eigenvectors().col(0).normalized();
  plane.d = -plane.normal.dot(mean);
  for (std::size_t i = 0; i < n; ++i) {
    if (std::abs(plane.normal.dot(points[i].cast<double>()) + plane.d) > threshold_m) return plane;
  }
  plane.valid = plane.normal.allFinite() && std::isfinite(plane.d);
  return plane;
}

}  // namespace winta::est
