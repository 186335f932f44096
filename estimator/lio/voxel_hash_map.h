#pragma once
// The LIO's local map: a hash of voxels (iVox / KISS-ICP style), each holding at most a fixed
// number of points spaced at least a minimum distance apart; voxels beyond a radius around the
// current pose are removed. kNN is approximate: only the voxels of a fixed neighbour set are searched.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "estimator/lio/lio_options.h"
#include "estimator/lio/plane_fit.h"
#include "estimator/lio/voxel_key.h"

namespace winta::est {

struct VoxelMapOptions {
  double voxel_m = 1.0;            // [m] voxel edge; default 1.0
  int max_points_per_voxel = 20;   // [-] capacity of one voxel; default 20
  double min_point_spacing_m = 0.2;  // [m] minimum spacing of points in one voxel; default 0.2
  NeighbourVoxels neighbours = NeighbourVoxels::Octant8;  // voxels searched by knn(); default Octant8
  // voxel_plane(): a voxel's plane needs this many points and passes fit_plane's tests with these
  int plane_min_points = 8;          // [-] default 8
  double plane_threshold_m = 0.05;   // [m] default 0.05 (LioOptions::voxel_plane_threshold_m)
  double plane_min_extent_m = 0.2;   // [m] default 0.2
};

class VoxelHashMap {
 public:
  explicit VoxelHashMap(const VoxelMapOptions& options);

  // Adds points (map frame); points into full voxels or too close to a stored point are skipped.
  void insert(const std::vector<Eigen::Vector3f>& points);
  // Removes every voxel whose centre is farther than radius_m from centre (rebuilds the hash).
  void remove_far(const Eigen::Vector3f& centre, float radius_m);

  // Up to k nearest stored points among the neighbour voxels of q, sorted by distance.
  // out / out_d2 are resized to the number found (<= k <= 16).
  void knn(const Eigen::Vector3f& q, int k, std::vector<Eigen::Vector3f>* out, std::vector<float>* out_d2) const;

  // The plane of the voxel that contains q, fitted to that voxel's own points (a VoxelMap-style
  // plane cache, Yuan et al. 2022). A voxel is refitted only when it gained points since its last
  // fit, and voxels stop growing once full, so on a settled map a query costs one hash lookup
  // instead of a kNN search and a fit. nullptr when the voxel is absent, holds fewer than
  // plane_min_points, or is not planar (a corner, a pole, a tree): callers then fall back to knn().
  // The cache makes this const method non-reentrant: one odometry owns and queries its map.
  const Plane* voxel_plane(const Eigen::Vector3f& q) const;

  std::size_t num_voxels() const { return counts_.size(); }
  std::size_t num_points() const;
  bool empty() const { return counts_.empty(); }

 private:
  void rebuild_index();

  VoxelMapOptions opt_;
  float inv_voxel_;
  float min_spacing2_;
  int cap_;
  FlatKeyIndex index_;
  std::vector<std::uint64_t> keys_;          // per voxel slot
  std::vector<Eigen::Vector3i> coords_;      // per voxel slot, integer voxel coordinates
  std::vector<std::uint8_t> counts_;         // per voxel slot, points stored (<= cap_)
  std::vector<Eigen::Vector3f> points_;      // cap_ points per voxel slot
  mutable std::vector<Plane> planes_;        // per voxel slot, the cached fit (voxel_plane)
  mutable std::vector<std::uint8_t> fitted_count_;  // per voxel slot, counts_ when planes_ was fitted
};

}  // namespace winta::est
