#include "estimator/winta/heading_update.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/rotation.h"

namespace winta::est {

HeadingSigma heading_sigma(double delta_p_m, double geometric_sigma_rad, const WintaOptions& options) {
  HeadingSigma h;
  h.eq12_rad = options.sigma0_rad_per_m * delta_p_m;  // Eq. (12)
  h.sigma_psi_rad = std::max(h.eq12_rad, options.sigma_psi_min_rad);
  if (options.geometric_sigma_floor && std::isfinite(geometric_sigma_rad)) {
    h.sigma_psi_rad = std::max(h.sigma_psi_rad, geometric_sigma_rad);
  }
  h.injected_rad = h.sigma_psi_rad / std::sqrt(options.injection_weight);
  return h;
}

InjectionDecision decide_injection(double sigma_injected_rad, double filter_yaw_sigma_rad,
                                   const WintaOptions& options) {
  InjectionDecision d;
  d.sigma_rad = sigma_injected_rad;
  if (!(std::isfinite(filter_yaw_sigma_rad) && filter_yaw_sigma_rad > 0.0)) {
    d.sigma_ratio = std::numeric_limits<double>::quiet_NaN();
    return d;
  }
  const double r = sigma_injected_rad / filter_yaw_sigma_rad;
  d.sigma_ratio = r;
  // the paper's reliability idea applied to the filter: a window no better than what the filter
  // already knows can only pull it by its own noise
  if (options.informative_sigma_ratio > 0.0 && r > options.informative_sigma_ratio) d.inject = false;
  if (options.discount_reused_gnss) {
    if (r >= 1.0) {
      d.inject = false;
    } else if (d.inject) {
      d.sigma_rad = sigma_injected_rad / std::sqrt(1.0 - r * r);  // 1/s'^2 = 1/s^2 - 1/P
    }
  }
  return d;
}

double body_yaw_rad(double psi_l_n_rad, const Eigen::Quaterniond& q_l_b) {
  const Eigen::Quaterniond q_n_l(Eigen::AngleAxisd(psi_l_n_rad, Eigen::Vector3d::UnitZ()));
  return yaw_from_quat((q_n_l * q_l_b).normalized());
}

}  // namespace winta::est
