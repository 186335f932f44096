#include "app/sensor_streams.h"

namespace winta::app {

est::EstimatorInput estimator_input(const SensorStreams& s) {
  est::EstimatorInput input;
  input.origin = s.origin;
  input.imu = s.imu;
  input.gnss = s.gnss;
  input.lio = s.lio;
  input.mounting = s.mounting;
  input.heading_prior = s.heading_prior;
  return input;
}

}  // namespace winta::app
