#pragma once
// Non-holonomic constraint (NHC) of a land vehicle: the body's lateral and vertical velocity are
// zero (it neither slides sideways nor leaves the road), as a pseudo-measurement on the EKF.
#include "estimator/ins/error_state_ekf.h"

namespace winta::est {

// z = 0 for rows 1-2 (y right, z down) of v_b = C_b_n v_n, each with sigma_mps. The linearisation
// is that of ErrorStateEkf::update_body_velocity without the forward row:
// H = rows 1-2 of [C^T (at V_ID), C^T [v_n x] (at PHI_ID)].
UpdateResult update_nhc(ErrorStateEkf& ekf, double sigma_mps);

}  // namespace winta::est
