#pragma once
// Scan patterns: the direction (sensor frame: x forward, y left, z up), time offset and ring of
// every ray a sensor fires during one sweep.
//
// Spinning (vlp16, hdl32, os1-64, custom): the head rotates clockwise seen from above
// (Velodyne/Ouster convention), starting at the rear: azimuth(c) = pi - 2 pi c / columns. All
// beams of a column fire at the column time c * period / columns (Ouster fires a column at
// once; Velodyne's 2.3 us intra-column stagger is neglected). Ring = beam index, beams sorted by
// elevation from the lowest (the ROS-driver convention). Rays are listed column by column.
//
// Livox patterns depend on ABSOLUTE time, so successive sweeps continue the pattern instead of
// repeating it (non-repetitive scanning). Point i of the sensor's life fires at t_i = i / rate.
//
// mid70 — first-order (paraxial) model of a two-prism Risley scanner: each thin prism deflects
// the beam by a fixed angle d_k towards the direction of its rotor angle theta_k = 2 pi f_k t,
// and the deflections add as 2-D vectors in the image plane:
//   D(t) = (D_y, D_z) = d_1 [cos th_1, sin th_1] + d_2 [cos th_2, sin th_2]  (along sensor y, z),
// off-axis angle a = |D|, roll b = atan2(D_z, D_y), ray = (cos a, sin a cos b, sin a sin b).
// The rotor rates are incommensurate with the sweep rate, so sweeps do not repeat (the exact
// pulse sequence recurs only after 1000 s).
// With d_1 = d_2 = 17.6 deg the rosette fills the 70.4 deg circle (alpha <= 35.2 deg) and
// passes through the centre; f_1 = -77.733 Hz, f_2 = 121.567 Hz (HELIOS++ Mid-70 rotor rates).
// HELIOS++'s 29.7 deg are prism WEDGE angles: a wedge alpha_w of index n = 1.51 deviates a beam
// by asin(n sin alpha_w) - alpha_w = 18.7 deg, two of them 37.4 deg, close to the datasheet's
// 35.2 deg half FOV; we set the deviations to match the datasheet FOV exactly. Exact vector
// refraction would bend the petals slightly; the first-order model keeps FOV, rates and the
// petal topology.
//
// mid360 — Livox's pattern is not public. Documented approximation: 4 laser heads fired in
// turn (ring = head 0..3) on one rotor at 10 rev/s, heads 90 deg apart in azimuth; each head's
// elevation follows a triangle wave in sin(elevation) between sin(-7 deg) and sin(52 deg)
// (uniform density per solid angle), at 40.618034 zig-zags per revolution (golden-ratio
// fraction: the zig-zags shift every revolution, so coverage keeps growing over successive
// sweeps; the exact sequence recurs only after 5e4 s), head k phase-shifted by k * 0.618034 zig-zags.
// 200 k pts/s -> 20 k points per 10 Hz sweep.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/lidar/lidar_options.h"

namespace winta::sim {

struct ScanRay {
  double t_offset_s = 0.0;                            // time after the sweep start [s]
  Eigen::Vector3d dir_s = Eigen::Vector3d::UnitX();  // unit direction in the sensor frame
  std::uint16_t ring = 0;                             // beam / head index
};

class ScanPattern {
 public:
  // Throws std::invalid_argument when options.validate() is not empty.
  explicit ScanPattern(const LidarOptions& options);

  double period_s() const { return 1.0 / options_.scan_rate_hz; }
  bool spinning() const { return spinning_; }
  int num_rings() const { return num_rings_; }
  int columns() const { return columns_; }  // spinning only
  // Nominal number of rays per sweep (Livox: +-1 depending on the start time).
  std::size_t nominal_rays_per_scan() const;
  // Rays of one packet are this far apart in the ray list: the ring count, so that a packet
  // holds 16 neighbouring azimuths of one beam (spinning), 16 consecutive pulses (mid70) or 16
  // consecutive pulses of one head (mid360, heads fire in turn) — coherent rays in every case.
  int packet_stride() const { return num_rings_; }
  // mid70: largest off-axis angle from +x, the sum of the two prism deflections [rad].
  double mid70_half_fov_rad() const;
  // mid360 elevation span [deg].
  static constexpr double kMid360MinElevationDeg = -7.0;
  static constexpr double kMid360MaxElevationDeg = 52.0;

  // Rays of the sweep that starts at absolute sensor time t_start_s, in firing (time) order.
  void generate(double t_start_s, std::vector<ScanRay>& rays) const;

  // The same rays streamed a block at a time, bit for bit as generate() gives them (which is
  // one block of everything): the simulator's pipeline then keeps its working set in cache.
  class Sweep {
   public:
    std::size_t size() const { return n_; }
    std::size_t remaining() const { return n_ - k_; }
    // The next min(max_rays, remaining()) rays into `rays` (cleared first).
    void next(std::size_t max_rays, std::vector<ScanRay>& rays);

    // cos/sin of an angle advancing by a fixed step per pulse, by complex multiplication: exact
    // start values per sweep, so the drift stays ~1e-12 over a sweep and never accumulates.
    struct Rotor {
      double c = 1.0, s = 0.0, dc = 1.0, ds = 0.0;
      void advance() {
        const double c1 = c * dc - s * ds;
        s = s * dc + c * ds;
        c = c1;
      }
    };

   private:
    friend class ScanPattern;
    void next_spinning(std::size_t m, std::vector<ScanRay>& rays);
    void next_mid70(std::size_t m, std::vector<ScanRay>& rays);
    void next_mid360(std::size_t m, std::vector<ScanRay>& rays);

    const ScanPattern* pattern_ = nullptr;
    double t_start_ = 0.0;
    std::size_t n_ = 0, k_ = 0;  // rays in the sweep, rays handed out
    int column_ = 0, beam_ = 0;  // spinning: of the next ray
    std::int64_t i0_ = 0;        // Livox: life index of the sweep's first pulse
    Rotor rot1_, rot2_;          // mid70: the two prisms; mid360: rot1_ carries the heads
    int head_ = 0;               // mid360: head of the next pulse
    double zig0_ = 0.0, zig_step_ = 0.0;  // mid360: zig-zag phase at the first pulse, per pulse
  };
  // The sweep starting at t_start_s (refers to this pattern: valid while the pattern lives).
  Sweep sweep(double t_start_s) const;

 private:
  LidarOptions options_;
  bool spinning_ = true;
  int num_rings_ = 1;
  int columns_ = 0;
  std::vector<double> elevations_rad_;      // spinning, sorted ascending
  std::vector<std::uint16_t> beam_rings_;   // ring of each sorted beam
  std::vector<double> cos_el_, sin_el_, cos_az_, sin_az_;  // spinning lookup tables
};

}  // namespace winta::sim
