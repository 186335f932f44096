#include "estimator/lio/voxel_downsample.h"

#include <limits>

namespace winta::est {

void VoxelDownsampler::run(const std::vector<Eigen::Vector3f>& points, float voxel_m, DownsampleMode mode,
                           std::vector<Eigen::Vector3f>* out) {
  const float inv = 1.0f / voxel_m;
  // The table grows itself; start it near the last scan's voxel count, not at one slot per point
  // (a scan has 3-10 points per 0.5 m voxel, and a table sized per point would not stay in cache).
  if (index_.capacity() == 0) index_.reset(points.size() / 4 + 16);
  index_.clear();
  // Three tight passes (keys; voxel ids; sums) rather than one loop with a branch per new voxel:
  // the key pass vectorizes and the id pass has no data-dependent branch besides the probe.
  const std::size_t n = points.size();
  keys_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3i v = voxel_index(points[i], inv);
    keys_[i] = pack_voxel_key(v.x(), v.y(), v.z());
  }
  slot_of_point_.resize(n);
  std::int32_t voxels = 0;
  for (std::size_t i = 0; i < n; ++i) {
    bool inserted = false;
    slot_of_point_[i] = index_.find_or_insert(keys_[i], voxels, &inserted);
    voxels += inserted ? 1 : 0;
  }
  sums_.assign(static_cast<std::size_t>(voxels), Eigen::Vector3f::Zero());
  counts_.assign(static_cast<std::size_t>(voxels), 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto s = static_cast<std::size_t>(slot_of_point_[i]);
    sums_[s] += points[i];
    ++counts_[s];
  }
  for (std::size_t i = 0; i < sums_.size(); ++i) sums_[i] /= static_cast<float>(counts_[i]);
  if (mode == DownsampleMode::Centroid) {
    out->assign(sums_.begin(), sums_.end());
    return;
  }
  out->resize(sums_.size());
  best_d2_.assign(sums_.size(), std::numeric_limits<float>::max());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto s = static_cast<std::size_t>(slot_of_point_[i]);
    const float d2 = (points[i] - sums_[s]).squaredNorm();
    if (d2 < best_d2_[s]) {
      best_d2_[s] = d2;
      (*out)[s] = points[i];
    }
  }
}

std::vector<Eigen::Vector3f> voxel_downsample(const std::vector<Eigen::Vector3f>& points, float voxel_m,
                                              DownsampleMode mode) {
  VoxelDownsampler d;
  std::vector<Eigen::Vector3f> out;
  d.run(points, voxel_m, mode, &out);
  return out;
}

}  // namespace winta::est
