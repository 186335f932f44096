#pragma once
// Least-squares plane through a few map points, as used by point-to-plane registration.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace winta::est {

struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit normal
  double d = 0.0;                                     // plane: normal . x + d = 0
  bool valid = false;
};

// PCA fit (normal = eigenvector of the smallest eigenvalue of the scatter matrix). Valid only if
// there are >= 3 points, every point lies within threshold_m of the plane (FAST-LIO2's test) and
// the points span the plane: the std along the second principal axis is >= min_extent_m. The
// last test matters for ring-structured scans: 5 neighbours taken from one scan ring are nearly
// collinear, their "normal" is arbitrary (often horizontal on the ground), and such rings move
// with the sensor, so they would pull the pose back towards the previous scan.
Plane fit_plane(const std::vector<Eigen::Vector3f>& points, double threshold_m, double min_extent_m = 0.0);
// The same for n points starting at points (a map voxel's block).
Plane fit_plane(const Eigen::Vector3f* points, std::size_t n, double threshold_m, double min_extent_m = 0.0);

}  // namespace winta::est
