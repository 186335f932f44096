#include "sim/imu/imu_generator.h"

#include "sim/imu/vibration.h"

namespace winta::sim {

std::vector<ImuSample> generate_imu(const TruthTrajectory& truth, const LocalNedFrame& frame,
                                    const ImuOptions& options, std::uint64_t run_seed,
                                    TruthRateConvention convention) {
  ImuErrorModel errors(options, run_seed);  // validates options before any work
  std::vector<ImuSample> imu = ideal_imu_increments(truth, frame, options.rate_hz, convention);
  // sensed like any motion, so before the error model; the truth stays untouched
  add_vibration(imu, truth, options.vibration, options.rate_hz, run_seed);
  for (auto& s : imu) s = errors.apply(s);
  return imu;
}

}  // namespace winta::sim
