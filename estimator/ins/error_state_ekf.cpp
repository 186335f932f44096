#include "estimator/ins/error_state_ekf.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/rotation.h"
#include "estimator/ins/covariance_utils.h"

namespace winta::est {
namespace {

constexpr double kG0 = 9.80665;  // [m/s^2] per g (for mg units)

double arw_to_si(double deg_sqrt_h) { return deg_sqrt_h * kDegToRad / 60.0; }   // -> rad/sqrt(s)
double vrw_to_si(double mps_sqrt_h) { return mps_sqrt_h / 60.0; }                 // -> m/s/sqrt(s)
double deg_h_to_si(double deg_h) { return deg_h * kDegToRad / 3600.0; }           // -> rad/s
double mg_to_si(double mg) { return mg * 1e-3 * kG0; }                            // -> m/s^2

// Driving PSD of a first-order Gauss-Markov process with steady-state sigma and time tau
// (random walk with PSD sigma^2 when tau <= 0), and its decay rate.
double gm_psd(double sigma, double tau) { return tau > 0 ? 2.0 * sigma * sigma / tau : sigma * sigma; }
double gm_rate(double tau) { return tau > 0 ? 1.0 / tau : 0.0; }

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& e : v) s += (s.empty() ? "" : "; ") + e;
  return s;
}

}  // namespace

std::vector<std::string> EkfOptions::validate() const {
  std::vector<std::string> bad;
  auto positive = [&](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) bad.push_back(std::string(name) + " must be > 0");
  };
  auto nonneg = [&](double v, const char* name) {
    if (!(v >= 0.0) || !std::isfinite(v)) bad.push_back(std::string(name) + " must be >= 0");
  };
  positive(gyro_arw_deg_sqrt_h, "gyro_arw_deg_sqrt_h");
  positive(accel_vrw_mps_sqrt_h, "accel_vrw_mps_sqrt_h");
  positive(gyro_bias_sigma_deg_h, "gyro_bias_sigma_deg_h");
  positive(accel_bias_sigma_mg, "accel_bias_sigma_mg");
  positive(gyro_scale_sigma_ppm, "gyro_scale_sigma_ppm");
  positive(accel_misalignment_sigma_mrad, "accel_misalignment_sigma_mrad");
  if (estimate_accel_misalignment && !estimate_scale_factors)
    bad.push_back("estimate_accel_misalignment needs estimate_scale_factors");
  positive(accel_scale_sigma_ppm, "accel_scale_sigma_ppm");
  nonneg(init_position_sigma_m, "init_position_sigma_m");
  positive(init_velocity_sigma_mps, "init_velocity_sigma_mps");
  positive(init_roll_pitch_sigma_deg, "init_roll_pitch_sigma_deg");
  positive(init_gyro_bias_sigma_deg_h, "init_gyro_bias_sigma_deg_h");
  positive(init_accel_bias_sigma_mg, "init_accel_bias_sigma_mg");
  positive(min_eigenvalue_rel, "min_eigenvalue_rel");
  positive(divergence_position_sigma_m, "divergence_position_sigma_m");
  positive(gnss_error_tau_s, "gnss_error_tau_s");
  // 1 would leave no white noise: R = 0 and the GNSS-error state perfectly correlated with dp
  if (!(gnss_error_fraction > 0.0 && gnss_error_fraction < 1.0))
    bad.push_back("gnss_error_fraction must be in (0, 1)");
  return bad;
}

EkfMatrix initial_covariance(const EkfOptions& o, const Eigen::Vector3d& position_sigma_m,
                             double yaw_sigma_rad) {
  const int n = o.state_dim();
  EkfMatrix P = EkfMatrix::Zero(n, n);
  const double rp = o.init_roll_pitch_sigma_deg * kDegToRad;
  const double yaw = std::max(yaw_sigma_rad, 1e-6);  // exact prior: keep P positive definite
  for (int i = 0; i < 3; ++i) {
    P(P_ID + i, P_ID + i) = std::pow(std::max(position_sigma_m[i], 1e-4), 2);
    P(V_ID + i, V_ID + i) = std::pow(o.init_velocity_sigma_mps, 2);
    P(BG_ID + i, BG_ID + i) = std::pow(deg_h_to_si(o.init_gyro_bias_sigma_deg_h), 2);
    P(BA_ID + i, BA_ID + i) = std::pow(mg_to_si(o.init_accel_bias_sigma_mg), 2);
    if (o.estimate_scale_factors) {
      P(SG_ID + i, SG_ID + i) = std::pow(o.gyro_scale_sigma_ppm * 1e-6, 2);
      P(SA_ID + i, SA_ID + i) = std::pow(o.accel_scale_sigma_ppm * 1e-6, 2);
    }
  }
  if (o.estimate_scale_factors && o.estimate_accel_misalignment)
    for (int i = 0; i < kAccelMisalignmentDim; ++i) P(MA_ID + i, MA_ID + i) = std::pow(o.accel_misalignment_sigma_mrad * 1e-3, 2);
  P(PHI_ID, PHI_ID) = P(PHI_ID + 1, PHI_ID + 1) = rp * rp;
  P(PHI_ID + 2, PHI_ID + 2) = yaw * yaw;
  if (o.estimate_gnss_error) {
    // the position comes from one GNSS epoch: dp0 = -(e_GM + e_white), e_G = e_GM. PD for f < 1.
    const int ge = o.gnss_error_index();
    for (int i = 0; i < 3; ++i) {
      const double var_gm = o.gnss_error_fraction * P(P_ID + i, P_ID + i);
      P(ge + i, ge + i) = var_gm;
      P(P_ID + i, ge + i) = P(ge + i, P_ID + i) = -var_gm;
    }
  }
  return P;
}

Eigen::Matrix3d accel_misalignment_matrix(const Eigen::Matrix<double, 6, 1>& m) {
  Eigen::Matrix3d M;
  M << 0.0, m[0], m[1], m[2], 0.0, m[3], m[4], m[5], 0.0;
  return M;
}

Eigen::Matrix<double, 3, 6> accel_misalignment_jacobian(const Eigen::Vector3d& f) {
  Eigen::Matrix<double, 3, 6> G = Eigen::Matrix<double, 3, 6>::Zero();
  G(0, 0) = f.y(); G(0, 1) = f.z();
  G(1, 2) = f.x(); G(1, 3) = f.z();
  G(2, 4) = f.x(); G(2, 5) = f.y();
  return G;
}

void couple_lever_arm_to_position(EkfMatrix& P, const Eigen::Vector3d& lever_n_m) {
  const int n = static_cast<int>(P.rows());
  EkfMatrix T = EkfMatrix::Identity(n, n);
  T.block<3, 3>(P_ID, PHI_ID) = skew(lever_n_m);
  P = T * P * T.transpose();
  P = 0.5 * (P + P.transpose());
}

ErrorStateEkf::ErrorStateEkf(const LocalNedFrame& frame, const EkfOptions& options, const NavState& x0,
                             const ImuErrors& errors0, const EkfMatrix& P0, GnssStatus gnss_status0)
    : options_(options), ins_(frame, x0), errors_(errors0), P_(P0), gnss_error_status_(gnss_status0) {
  const auto bad = options.validate();
  if (!bad.empty()) throw std::runtime_error("EkfOptions: " + join(bad));
  if (P0.rows() != options.state_dim() || P0.cols() != options.state_dim())
    throw std::runtime_error("ErrorStateEkf: P0 has the wrong size");
  // until the first GNSS update the process sigma is that of the initial position sigma (the first
  // fix's reported sigma, see initial_covariance), independent of what P0 holds for e_G
  if (options_.estimate_gnss_error)
    gnss_error_sigma_n_m_ = std::sqrt(options_.gnss_error_fraction) * P0.diagonal().segment<3>(P_ID).cwiseSqrt();
}

void ErrorStateEkf::propagate(const ImuSample& raw) {
  const double dt = raw.dt_s;
  if (!(dt > 0.0)) return;  // nothing to integrate
  // compensate the increments: dtheta = (dtheta~ - b_g dt) / (1 + s_g), same for dvel
  ImuSample s = raw;
  s.dtheta_b_rad = (raw.dtheta_b_rad - errors_.gyro_bias_b_rad_s * dt).cwiseQuotient(
      Eigen::Vector3d::Ones() + errors_.gyro_scale);
  if (has_misalignment()) {
    // f~ = (I + diag(s_a) + M_a) f + b_a  =>  f = (I + diag(s_a) + M_a)^-1 (f~ - b_a)
    const Eigen::Matrix3d T = Eigen::Matrix3d(Eigen::Vector3d(Eigen::Vector3d::Ones() + errors_.accel_scale).asDiagonal()) +
                              accel_misalignment_matrix(errors_.accel_misalignment);
    s.dvel_b_mps = T.lu().solve(raw.dvel_b_mps - errors_.accel_bias_b_mps2 * dt);
  } else {
    s.dvel_b_mps = (raw.dvel_b_mps - errors_.accel_bias_b_mps2 * dt).cwiseQuotient(
        Eigen::Vector3d::Ones() + errors_.accel_scale);
  }

  const NavState x0 = ins_.state();
  const Eigen::Matrix3d C = x0.q_n_b.toRotationMatrix();
  const NavFrameRates r = nav_frame_rates(ins_.frame(), x0.p_n_m, x0.v_n_mps);
  const Geodetic geo = ins_.frame().to_geodetic(x0.p_n_m);
  const double radius = std::sqrt(meridian_radius_m(geo.lat_rad) * prime_vertical_radius_m(geo.lat_rad)) + geo.h_m;
  last_omega_b_rad_s_ = s.dtheta_b_rad / dt;
  last_f_b_mps2_ = s.dvel_b_mps / dt;
  const Eigen::Vector3d f_n = C * last_f_b_mps2_;
  const Eigen::Vector3d omega_in = r.omega_ie_n_rad_s + r.omega_en_n_rad_s;

  ins_.propagate(s);

  // continuous error model F (math.md, "Error-state model")
  const int n = dim();
  EkfMatrix F = EkfMatrix::Zero(n, n);
  F.block<3, 3>(P_ID, V_ID) = Eigen::Matrix3d::Identity();
  F.block<3, 3>(V_ID, V_ID) = -skew(2.0 * r.omega_ie_n_rad_s + r.omega_en_n_rad_s);
  F(V_ID + 2, P_ID + 2) = 2.0 * r.g_n_mps2.z() / radius;  // gravity grows with depth (down = +)
  F.block<3, 3>(V_ID, PHI_ID) = -skew(f_n);
  F.block<3, 3>(V_ID, BA_ID) = -C;
  F.block<3, 3>(PHI_ID, PHI_ID) = -skew(omega_in);
  F.block<3, 3>(PHI_ID, BG_ID) = -C;
  const double bg_sigma = deg_h_to_si(options_.gyro_bias_sigma_deg_h);
  const double ba_sigma = mg_to_si(options_.accel_bias_sigma_mg);
  F.block<3, 3>(BG_ID, BG_ID) = -gm_rate(options_.gyro_bias_tau_s) * Eigen::Matrix3d::Identity();
  F.block<3, 3>(BA_ID, BA_ID) = -gm_rate(options_.accel_bias_tau_s) * Eigen::Matrix3d::Identity();
  // white-noise PSDs mapped into the error state; C q C^T = q I for isotropic q
  EkfVector qc = EkfVector::Zero(n);
  qc.segment<3>(V_ID).setConstant(std::pow(vrw_to_si(options_.accel_vrw_mps_sqrt_h), 2));
  qc.segment<3>(PHI_ID).setConstant(std::pow(arw_to_si(options_.gyro_arw_deg_sqrt_h), 2));
  qc.segment<3>(BG_ID).setConstant(gm_psd(bg_sigma, options_.gyro_bias_tau_s));
  qc.segment<3>(BA_ID).setConstant(gm_psd(ba_sigma, options_.accel_bias_tau_s));
  if (options_.estimate_scale_factors) {
    F.block<3, 3>(V_ID, SA_ID) = -C * last_f_b_mps2_.asDiagonal();
    F.block<3, 3>(PHI_ID, SG_ID) = -C * last_omega_b_rad_s_.asDiagonal();
    F.block<3, 3>(SG_ID, SG_ID) = -gm_rate(options_.scale_tau_s) * Eigen::Matrix3d::Identity();
    F.block<3, 3>(SA_ID, SA_ID) = -gm_rate(options_.scale_tau_s) * Eigen::Matrix3d::Identity();
    qc.segment<3>(SG_ID).setConstant(gm_psd(options_.gyro_scale_sigma_ppm * 1e-6, options_.scale_tau_s));
    qc.segment<3>(SA_ID).setConstant(gm_psd(options_.accel_scale_sigma_ppm * 1e-6, options_.scale_tau_s));
  }
  if (has_misalignment()) {
    // d(dv)/dt = -C G(f) dm: the cross-axis terms act on the compensated specific force
    F.block<3, kAccelMisalignmentDim>(V_ID, MA_ID) = -C * accel_misalignment_jacobian(last_f_b_mps2_);
    F.block<kAccelMisalignmentDim, kAccelMisalignmentDim>(MA_ID, MA_ID) =
        -gm_rate(options_.scale_tau_s) * Eigen::Matrix<double, kAccelMisalignmentDim, kAccelMisalignmentDim>::Identity();
    qc.segment<kAccelMisalignmentDim>(MA_ID).setConstant(gm_psd(options_.accel_misalignment_sigma_mrad * 1e-3, options_.scale_tau_s));
  }
  // GNSS-error block: decoupled from the rest of F, so it is discretised exactly (the closed form
  // of a first-order GM process): Phi = e^{-dt/tau} (written as dt F = Phi - 1 so the sparse product
  // below forms it) and Qd = sigma^2 (1 - Phi^2), added after the trapezoid (its qc is left 0).
  const int ge = options_.gnss_error_index();
  const double phi_ge = options_.estimate_gnss_error ? std::exp(-dt / options_.gnss_error_tau_s) : 1.0;
  if (options_.estimate_gnss_error) {
    F.block<3, 3>(ge, ge) = ((phi_ge - 1.0) / dt) * Eigen::Matrix3d::Identity();
    gnss_error_n_m_ *= phi_ge;  // the nominal (expected) error decays the same way
  }

  // discretisation: Phi = I + F dt, Qd = (Phi Qc Phi^T + Qc) dt / 2, P+ = Phi P Phi^T + Qd.
  // F has at most 19 non-zeros per row (7 without misalignment), so Phi M = M + dt (F M) is formed
  // row by row from F's non-zeros (n^2 per non-zero instead of n^3 per dense product: the EKF propagation was a
  // quarter of the estimators' time at 100 Hz x 6 filters per run).
  std::vector<std::pair<int, double>> nz_begin;  // (column, dt * F(i, column)) of all rows, flat
  std::vector<int> row_end(static_cast<std::size_t>(n));
  nz_begin.reserve(static_cast<std::size_t>(20 * n));
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < n; ++k)
      if (F(i, k) != 0.0) nz_begin.emplace_back(k, dt * F(i, k));
    row_end[static_cast<std::size_t>(i)] = static_cast<int>(nz_begin.size());
  }
  // M <- Phi M
  auto phi_times = [&](const EkfMatrix& M) {
    EkfMatrix out = M;
    int j = 0;
    for (int i = 0; i < n; ++i)
      for (; j < row_end[static_cast<std::size_t>(i)]; ++j)
        out.row(i) += nz_begin[static_cast<std::size_t>(j)].second * M.row(nz_begin[static_cast<std::size_t>(j)].first);
    return out;
  };
  const EkfMatrix phi_P = phi_times(P_);
  const EkfMatrix phi_P_phiT = phi_times(phi_P.transpose());  // (Phi (Phi P)^T) = Phi P^T Phi^T
  EkfMatrix phi_Qc = EkfMatrix::Zero(n, n);
  for (int i = 0; i < n; ++i) phi_Qc(i, i) = qc(i);
  phi_Qc = phi_times(phi_Qc);  // Phi Qc
  const EkfMatrix phi_Qc_phiT = phi_times(phi_Qc.transpose());
  EkfMatrix Qd = phi_Qc_phiT;
  Qd.diagonal() += qc;
  Qd *= 0.5 * dt;
  if (options_.estimate_gnss_error)
    Qd.diagonal().segment<3>(ge) += (1.0 - phi_ge * phi_ge) * gnss_error_sigma_n_m_.cwiseAbs2();
  P_ = phi_P_phiT + Qd;
  P_ = 0.5 * (P_ + P_.transpose());
}

UpdateResult ErrorStateEkf::update(const Eigen::VectorXd& y, const Eigen::MatrixXd& H,
                                   const Eigen::MatrixXd& R, double nis_gate) {
  UpdateResult res;
  const int n = dim();
  if (H.cols() != n || H.rows() != y.size() || R.rows() != y.size() || R.cols() != y.size()) return res;
  if (!y.allFinite() || !H.allFinite() || !R.allFinite()) return res;
  const Eigen::MatrixXd PHt = P_ * H.transpose();
  const Eigen::MatrixXd S = H * PHt + R;
  const Eigen::LLT<Eigen::MatrixXd> llt(0.5 * (S + S.transpose()));
  if (llt.info() != Eigen::Success) return res;
  const Eigen::MatrixXd K = llt.solve(PHt.transpose()).transpose();
  res.nis = y.dot(llt.solve(y));
  if (nis_gate > 0.0 && res.nis > nis_gate) return res;
  const EkfVector dx = K * y;
  // Joseph form: P = (I - K H) P (I - K H)^T + K R K^T
  const EkfMatrix IKH = EkfMatrix::Identity(n, n) - K * H;
  P_ = IKH * P_ * IKH.transpose() + K * R * K.transpose();
  condition_covariance();
  feedback(dx);
  res.applied = true;
  return res;
}

UpdateResult ErrorStateEkf::update_gnss_position(const GnssSample& gnss, const Eigen::Vector3d& l_b,
                                                 double sigma_scale, double nis_gate) {
  const NavState& x = ins_.state();
  const Eigen::Vector3d l_n = x.q_n_b * l_b;
  const Eigen::Vector3d sig = (gnss.sigma_ned_m * sigma_scale).cwiseMax(1e-4);
  // p_ant,true = p + dp + Exp(phi) C l  =>  d/dphi = -[C l x]
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(3, dim());
  H.block<3, 3>(0, P_ID) = Eigen::Matrix3d::Identity();
  H.block<3, 3>(0, PHI_ID) = -skew(l_n);
  double white_share = 1.0;  // of the reported variance, the part that goes into R
  if (options_.estimate_gnss_error) {
    // z = p_ant + e_G + w: the reported variance splits into f sigma^2 (Gauss-Markov e_G, from now on
    // the process's steady-state variance) and (1 - f) sigma^2 (white w, R). Another solution status
    // is another error process (FLOAT/SINGLE errors are decimetres to metres and unrelated to the FIX
    // error): the block restarts uncorrelated at its stationary variance.
    const double f = options_.gnss_error_fraction;
    const Eigen::Vector3d sigma_gm = std::sqrt(f) * sig;
    if (gnss.status != gnss_error_status_ && gnss_error_status_ != GnssStatus::None) reset_gnss_error(sigma_gm);
    gnss_error_status_ = gnss.status;
    gnss_error_sigma_n_m_ = sigma_gm;
    H.block<3, 3>(0, options_.gnss_error_index()) = Eigen::Matrix3d::Identity();
    white_share = 1.0 - f;
  }
  // gnss_error_n_m_ stays zero when the states are off
  const Eigen::Vector3d y = gnss.p_n_m - (x.p_n_m + l_n + gnss_error_n_m_);
  const Eigen::MatrixXd R = (white_share * sig.cwiseAbs2()).asDiagonal();
  return update(y, H, R, nis_gate);
}

UpdateResult ErrorStateEkf::update_heading(double yaw_meas_rad, double sigma_rad) {
  const Eigen::Matrix3d C = ins_.state().q_n_b.toRotationMatrix();
  const double yaw = std::atan2(C(1, 0), C(0, 0));
  const Eigen::VectorXd y = Eigen::VectorXd::Constant(1, wrap_pi(yaw_meas_rad - yaw));
  // yaw of Exp(phi) C: d yaw / d phi = [-C00 C20, -C10 C20, C00^2 + C10^2] / (C00^2 + C10^2)
  const double d = C(0, 0) * C(0, 0) + C(1, 0) * C(1, 0);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(1, dim());
  if (d < 1e-12) return {};  // yaw undefined at +-90 deg pitch
  H(0, PHI_ID) = -C(0, 0) * C(2, 0) / d;
  H(0, PHI_ID + 1) = -C(1, 0) * C(2, 0) / d;
  H(0, PHI_ID + 2) = 1.0;
  const Eigen::MatrixXd R = Eigen::MatrixXd::Constant(1, 1, sigma_rad * sigma_rad);
  return update(y, H, R);
}

UpdateResult ErrorStateEkf::update_zero_velocity(double sigma_mps) {
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(3, dim());
  H.block<3, 3>(0, V_ID) = Eigen::Matrix3d::Identity();
  const Eigen::VectorXd y = -ins_.state().v_n_mps;
  const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(3, 3) * sigma_mps * sigma_mps;
  return update(y, H, R);
}

UpdateResult ErrorStateEkf::update_body_velocity(const Eigen::Vector3d& v_b_mps, const Eigen::Matrix3d& cov_b,
                                                double nis_gate) {
  const NavState& x = ins_.state();
  const Eigen::Matrix3d Ct = x.q_n_b.toRotationMatrix().transpose();
  const Eigen::Vector3d y = v_b_mps - Ct * x.v_n_mps;
  // v_b,true = C^T Exp(-phi) (v + dv) ~ C^T v + C^T dv + C^T [v x] phi
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(3, dim());
  H.block<3, 3>(0, V_ID) = Ct;
  H.block<3, 3>(0, PHI_ID) = Ct * skew(x.v_n_mps);
  return update(y, H, cov_b, nis_gate);
}

void ErrorStateEkf::feedback(const EkfVector& dx) {
  NavState x = ins_.state();
  x.p_n_m += dx.segment<3>(P_ID);
  x.v_n_mps += dx.segment<3>(V_ID);
  x.q_n_b = (so3_exp(dx.segment<3>(PHI_ID)) * x.q_n_b).normalized();
  ins_.set_state(x);
  errors_.gyro_bias_b_rad_s += dx.segment<3>(BG_ID);
  errors_.accel_bias_b_mps2 += dx.segment<3>(BA_ID);
  if (options_.estimate_scale_factors) {
    errors_.gyro_scale += dx.segment<3>(SG_ID);
    errors_.accel_scale += dx.segment<3>(SA_ID);
  }
  if (has_misalignment()) errors_.accel_misalignment += dx.segment<kAccelMisalignmentDim>(MA_ID);
  if (options_.estimate_gnss_error) gnss_error_n_m_ += dx.segment<3>(options_.gnss_error_index());
}

void ErrorStateEkf::reset_gnss_error(const Eigen::Vector3d& sigma_gm_ned_m) {
  const int ge = options_.gnss_error_index();
  P_.middleRows<3>(ge).setZero();
  P_.middleCols<3>(ge).setZero();
  P_.block<3, 3>(ge, ge) = sigma_gm_ned_m.cwiseAbs2().asDiagonal();
  gnss_error_n_m_.setZero();
}

void ErrorStateEkf::condition_covariance() {
  P_ = 0.5 * (P_ + P_.transpose());
  Eigen::MatrixXd Pd = P_;
  if (make_positive_definite(&Pd, options_.min_eigenvalue_rel)) P_ = Pd;
}

std::string ErrorStateEkf::health() const {
  const NavState& x = ins_.state();
  if (!x.p_n_m.allFinite() || !x.v_n_mps.allFinite() || !x.q_n_b.coeffs().allFinite())
    return "non-finite navigation state";
  if (!P_.allFinite()) return "non-finite covariance";
  const double lim = options_.divergence_position_sigma_m;
  if (P_.block<3, 3>(P_ID, P_ID).trace() > 3.0 * lim * lim) return "position covariance diverged";
  if (x.v_n_mps.norm() > 1e3) return "velocity diverged (|v| > 1 km/s)";
  return {};
}

}  // namespace winta::est
