#pragma once
// CPU-time split of the LIO's work (the calling thread's CPU clock, thread_cpu_clock.h), accumulated over all processed scans.
#include <cstdint>

namespace winta::est {

struct LioTimings {
  std::uint64_t scans = 0;          // scans that produced an output
  std::uint64_t raw_points = 0;     // raw points seen (after range filter and stride)
  std::uint64_t used_points = 0;    // downsampled points offered to the registration
  std::uint64_t iterations = 0;     // iterated-update iterations run
  std::uint64_t searches = 0;       // kNN correspondence searches run (<= iterations)
  std::uint64_t queries = 0;        // correspondence queries (points x searches)
  std::uint64_t voxel_plane_hits = 0;  // ... answered by a cached voxel plane (the rest ran kNN + fit)
  double propagate_s = 0.0;         // IMU propagation (mean + covariance)
  double deskew_s = 0.0;            // per-point motion compensation to the scan end
  double downsample_s = 0.0;        // voxel downsampling
  double correspondences_s = 0.0;   // kNN + plane fits
  double solve_s = 0.0;             // residuals, normal equations, state update
  double map_update_s = 0.0;        // map insertion and pruning

  double total_s() const {
    return propagate_s + deskew_s + downsample_s + correspondences_s + solve_s + map_update_s;
  }
  double ms_per_scan() const { return scans ? 1e3 * total_s() / static_cast<double>(scans) : 0.0; }
};

}  // namespace winta::est
