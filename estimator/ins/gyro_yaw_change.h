#pragma once
// Yaw change of the body against north over an interval, from the gyro increments alone. Used to
// carry a heading (the external prior, a yaw at one epoch) to another epoch: lio_only's alignment
// after the LIO settled, and the yaw of a standstill that ended before the first fix (whose
// Earth-rate removal needs the heading the vehicle had while standing, not the one at the fix).
#include <vector>

#include <Eigen/Geometry>

#include "core/imu_sample.h"

namespace winta::est {

// Which end of the interval the reference attitude belongs to. Its roll and pitch decide how body
// rates become a yaw rate, so it must be the end whose attitude is known well.
enum class YawAnchor { AtStart, AtEnd };

// yaw(t_b) - yaw(t_a) [rad], wrapped to (-pi, pi]: the increments (a sample partly inside [t_a, t_b]
// counted pro rata) integrated from q_ref at t_a forwards (AtStart) or at t_b backwards (AtEnd), q_ref
// in a level frame of any yaw. The Earth rate's vertical component (-w_ie sin(lat) in NED, the part
// that turns yaw) is removed; its horizontal part and the transport rate move yaw only at second
// order, and the gyro bias (deg/h over seconds) is left in.
double gyro_yaw_change(const std::vector<ImuSample>& imu, const Eigen::Quaterniond& q_ref, double t_a, double t_b,
                       double lat_rad, YawAnchor anchor);

}  // namespace winta::est
