#pragma once
// Voxel-grid downsampling: one point per occupied voxel (as PCL's VoxelGrid, which FAST-LIO2
// uses with a 0.5 m leaf). Output order is the order in which voxels are first hit.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "estimator/lio/voxel_key.h"

namespace winta::est {

enum class DownsampleMode {
  Centroid,           // the mean of the voxel's points (PCL VoxelGrid)
  NearestToCentroid,  // the measured point closest to that mean: never a phantom point off the
                      // surfaces where a voxel straddles an edge or corner (iVox keeps real points too)
};

// Reusable downsampler: keeps its hash table and buffers between calls, so a scan costs no
// allocation and the table stays in cache (the LIO calls it 10 times a second).
class VoxelDownsampler {
 public:
  // One point per occupied voxel of edge voxel_m (> 0), into *out (replaced).
  void run(const std::vector<Eigen::Vector3f>& points, float voxel_m, DownsampleMode mode,
           std::vector<Eigen::Vector3f>* out);

 private:
  FlatKeyIndex index_;
  std::vector<std::uint64_t> keys_;
  std::vector<Eigen::Vector3f> sums_;
  std::vector<int> counts_;
  std::vector<float> best_d2_;
  std::vector<std::int32_t> slot_of_point_;
};

// One point per occupied voxel of edge voxel_m (> 0); a one-off VoxelDownsampler.
std::vector<Eigen::Vector3f> voxel_downsample(const std::vector<Eigen::Vector3f>& points, float voxel_m,
                                              DownsampleMode mode = DownsampleMode::Centroid);

}  // namespace winta::est
