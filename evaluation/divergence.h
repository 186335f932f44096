#pragma once
// Divergence as a result: a method whose error, after it first came within the bound, stays
// beyond the bound AND beyond its own confidence (sigma_factor sigmas, when it reports a
// covariance) for at least min_duration_s has lost track without knowing it. A method that never
// came within the bound (an uncorrected 60 deg prior) has not converged, which is a different
// finding (the convergence metrics); a method whose covariance admits the error is honest.
#include <vector>

#include "evaluation/error_series.h"

namespace winta::eval {

struct DivergenceOptions {
  double heading_bound_deg = 10.0;   // [deg] heading error beyond which a span can count (default 10)
  double position_bound_m = 10.0;    // [m] 3-D position error beyond which a span can count (default 10)
  double sigma_factor = 5.0;         // [-] ... and beyond this many of the method's own sigmas (default 5)
  double min_duration_s = 10.0;      // [s] the span must last this long (default 10)
};

struct Divergence {
  bool diverged = false;
  double t_begin_s = 0.0;  // start of the first span that qualified [s]
  double max_error = 0.0;  // largest error inside it [deg or m]
};

// Heading (1 dof: |e| > bound and nees_heading > k^2) and position (3 dof: |e| > bound and
// nees_position > k^2), both from onset_s on. Samples without a finite NEES use the bound alone.
Divergence heading_divergence(const std::vector<ErrorSample>& errors, double onset_s, const DivergenceOptions& o);
Divergence position_divergence(const std::vector<ErrorSample>& errors, double onset_s, const DivergenceOptions& o);

}  // namespace winta::eval
