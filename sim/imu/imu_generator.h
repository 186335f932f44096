#pragma once
// IMU generator: physics-rate truth -> measured increments (or interval-mean rates) on the
// fixed output grid k / rate_hz. Ideal increments come from imu_kinematics.h, errors from
// imu_error_model.h (randomness: Rng(run_seed, RandomStream::Imu)), vibration (if enabled) from
// vibration.h (Rng(run_seed, RandomStream::ImuVibration)).
#include <cstdint>
#include <vector>

#include "core/geodesy.h"
#include "core/imu_sample.h"
#include "core/truth.h"
#include "sim/imu/imu_error_model.h"
#include "sim/imu/imu_kinematics.h"
#include "sim/imu/imu_options.h"

namespace winta::sim {

// Default convention matches the MuJoCo drive's truth: sample k holds the mean rates over
// [t_k, t_k+1]. Throws std::runtime_error on invalid options or a truth with < 2 samples.
std::vector<ImuSample> generate_imu(const TruthTrajectory& truth, const LocalNedFrame& frame,
                                    const ImuOptions& options, std::uint64_t run_seed,
                                    TruthRateConvention convention = TruthRateConvention::IntervalMean);

}  // namespace winta::sim
