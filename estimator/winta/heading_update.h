#pragma once
// Heading pseudo-observation (paper Section III-E, Eq. 12).
#include <Eigen/Geometry>

#include "estimator/winta/winta_options.h"

namespace winta::est {

struct HeadingSigma {
  double eq12_rad = 0.0;       // sigma_0 * Delta P (Eq. 12)
  double sigma_psi_rad = 0.0;  // Eq. 12 floored at sigma_psi_min and (optionally) the geometric LS sigma
  double injected_rad = 0.0;   // sigma_psi / sqrt(injection_weight): information scaled by the weight
};

// Eq. (12): sigma_psi = sigma_0 Delta P, floored so that Delta P ~ 0 (noise-free data, or a lucky
// window) never gives a zero variance: sigma_psi >= sigma_psi_min, and with geometric_sigma_floor
// also >= the weighted-LS yaw sigma of the window (the physical limit; REFERENCE: sigma/(v
// sqrt(N(N^2-1)/12)) on a straight line). Injection weight w: R = sigma_psi^2 / w.
HeadingSigma heading_sigma(double delta_p_m, double geometric_sigma_rad, const WintaOptions& options);

// Re-used GNSS information (math.md): given the sigma about to be injected and the filter's current
// yaw sigma, decide whether to inject and with which sigma. With discount_reused_gnss the window's
// information is assumed to contain all of the filter's yaw information it could share (the GNSS
// epochs of the window were fused already), so only the surplus is injected:
// 1/sigma'^2 = 1/sigma^2 - 1/P_yaw, and the posterior yaw variance equals sigma^2 (never below the
// window's own). A filter sigma that is not finite and positive means "unknown": inject as is.
struct InjectionDecision {
  bool inject = true;           // false: the window is not informative relative to the filter
  double sigma_rad = 0.0;       // sigma to use in the EKF update [rad] (valid when inject)
  double sigma_ratio = 0.0;     // window sigma / filter yaw sigma [-] (NaN when the filter sigma is unknown)
};
InjectionDecision decide_injection(double sigma_injected_rad, double filter_yaw_sigma_rad, const WintaOptions& options);

// Absolute body yaw at t_i: yaw of R_n_l(psi) R_l_b(t_i), R_n_l a rotation about down by psi.
double body_yaw_rad(double psi_l_n_rad, const Eigen::Quaterniond& q_l_b);

}  // namespace winta::est
