#include "estimator/winta/yaw_aligner.h"

#include <ceres/ceres.h>

#include <cmath>
#include <limits>

#include "core/rotation.h"

namespace winta::est {

namespace {

Eigen::Matrix3d rot_down(double yaw) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  const double c = std::cos(yaw), s = std::sin(yaw);
  R(0, 0) = c;
  R(0, 1) = -s;
  R(1, 0) = s;
  R(1, 1) = c;
  return R;
}

// Eq. (8) residual of one pair, scaled by sqrt(w_k): sqrt(w) (p_G - t - R(psi) a).
// x = [psi, t_N, t_E, t_D].
struct PairResidual {
  PairResidual(const Eigen::Vector3d& g, const Eigen::Vector3d& a, double w) : g_(g), a_(a), sw_(std::sqrt(w)) {}
  template <typename T>
  bool operator()(const T* x, T* r) const {
    using std::cos;
    using std::sin;
    const T c = cos(x[0]), s = sin(x[0]);
    r[0] = T(sw_) * (T(g_.x()) - x[1] - (c * T(a_.x()) - s * T(a_.y())));
    r[1] = T(sw_) * (T(g_.y()) - x[2] - (s * T(a_.x()) + c * T(a_.y())));
    r[2] = T(sw_) * (T(g_.z()) - x[3] - T(a_.z()));
    return true;
  }
  static ceres::CostFunction* Create(const Eigen::Vector3d& g, const Eigen::Vector3d& a, double w) {
    return new ceres::AutoDiffCostFunction<PairResidual, 3, 4>(new PairResidual(g, a, w));
  }
  Eigen::Vector3d g_, a_;
  double sw_;
};

bool weights_valid(const std::vector<AlignPoint>& points, std::string* why) {
  for (const AlignPoint& p : points) {
    if (!(p.weight > 0.0) || !std::isfinite(p.weight) || !p.p_n_m.allFinite() || !p.p_l_m.allFinite()) {
      *why = "non-finite point or non-positive weight";
      return false;
    }
  }
  if (points.size() < 2) {
    *why = "fewer than 2 points";
    return false;
  }
  return true;
}

}  // namespace

void fill_alignment_statistics(const std::vector<AlignPoint>& points, AlignmentResult& r) {
  const Eigen::Matrix3d R = rot_down(r.yaw_rad);
  double s3 = 0.0, sh = 0.0, cost = 0.0, wsum = 0.0;
  Eigen::Vector3d a_bar = Eigen::Vector3d::Zero();
  for (const AlignPoint& p : points) {
    const Eigen::Vector3d e = p.p_n_m - r.t_n_m - R * p.p_l_m;
    s3 += e.squaredNorm();
    sh += e.head<2>().squaredNorm();
    cost += p.weight * e.squaredNorm();
    wsum += p.weight;
    a_bar += p.weight * p.p_l_m;
  }
  const double n = static_cast<double>(points.size());
  r.pairs = static_cast<int>(points.size());
  r.residual_rms_m = n > 0 ? std::sqrt(s3 / n) : 0.0;
  r.residual_rms_h_m = n > 0 ? std::sqrt(sh / n) : 0.0;
  r.cost = cost;
  // Weighted LS yaw variance, sandwich form: dr_k/dpsi has norm ||a'_k,h|| (a' centred on the
  // weighted centroid, which t absorbs): var = sum w^2 s^2 |a'|^2 / (sum w |a'|^2)^2.
  if (wsum > 0.0) {
    a_bar /= wsum;
    double H = 0.0, V = 0.0;
    for (const AlignPoint& p : points) {
      const double d2 = (p.p_l_m - a_bar).head<2>().squaredNorm();
      H += p.weight * d2;
      V += p.weight * p.weight * p.sigma_m * p.sigma_m * d2;
    }
    r.yaw_sigma_pred_rad = H > 0.0 ? std::sqrt(V) / H : 0.0;
  }
}

AlignmentResult align_closed_form(const std::vector<AlignPoint>& points) {
  AlignmentResult r;
  if (!weights_valid(points, &r.message)) return r;
  double wsum = 0.0;
  Eigen::Vector3d g_bar = Eigen::Vector3d::Zero(), a_bar = Eigen::Vector3d::Zero();
  for (const AlignPoint& p : points) {
    wsum += p.weight;
    g_bar += p.weight * p.p_n_m;
    a_bar += p.weight * p.p_l_m;
  }
  g_bar /= wsum;
  a_bar /= wsum;
  // maximise sum w g'^T R(psi) a' = C cos(psi) + S sin(psi)
  double C = 0.0, S = 0.0, spread = 0.0;
  for (const AlignPoint& p : points) {
    const Eigen::Vector2d a = (p.p_l_m - a_bar).head<2>();
    const Eigen::Vector2d g = (p.p_n_m - g_bar).head<2>();
    C += p.weight * a.dot(g);
    S += p.weight * (a.x() * g.y() - a.y() * g.x());
    spread += p.weight * a.squaredNorm();
  }
  if (!(spread > 1e-12 * wsum) || std::hypot(C, S) <= 0.0) {
    r.message = "no horizontal spread: yaw unobservable";
    return r;
  }
  r.yaw_rad = wrap_pi(std::atan2(S, C));
  r.t_n_m = g_bar - rot_down(r.yaw_rad) * a_bar;  // vertical: g_bar.z - a_bar.z
  r.ok = true;
  r.message = "closed form";
  fill_alignment_statistics(points, r);
  return r;
}

AlignmentResult align_ceres(const std::vector<AlignPoint>& points, double yaw0_rad, const Eigen::Vector3d& t0_n_m,
                            int max_iterations) {
  AlignmentResult r;
  if (!weights_valid(points, &r.message)) return r;
  double x[4] = {yaw0_rad, t0_n_m.x(), t0_n_m.y(), t0_n_m.z()};
  ceres::Problem problem;
  for (const AlignPoint& p : points) {
    problem.AddResidualBlock(PairResidual::Create(p.p_n_m, p.p_l_m, p.weight), nullptr, x);
  }
  ceres::Solver::Options opt;
  opt.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  opt.logging_type = ceres::SILENT;
  opt.minimizer_progress_to_stdout = false;
  opt.max_num_iterations = max_iterations;
  opt.num_threads = 1;  // tiny problem; results must not depend on threads
  // Converge to the closed form's precision: the defaults (1e-6 relative cost change) stop
  // ~1e-6 rad short, and each extra iteration costs microseconds here.
  opt.function_tolerance = 1e-14;
  opt.gradient_tolerance = 1e-14;
  opt.parameter_tolerance = 1e-12;
  std::string err;
  if (!opt.IsValid(&err)) {
    r.message = "invalid Ceres options: " + err;
    return r;
  }
  ceres::Solver::Summary summary;
  ceres::Solve(opt, &problem, &summary);
  r.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  r.ok = summary.IsSolutionUsable();
  r.message = summary.BriefReport();
  r.yaw_rad = wrap_pi(x[0]);
  r.t_n_m = Eigen::Vector3d(x[1], x[2], x[3]);
  fill_alignment_statistics(points, r);
  return r;
}

AlignmentResult align_window(const std::vector<AlignPoint>& points, int max_iterations) {
  // Start Ceres from the exact closed form: a start far from the truth (e.g. yaw 0 against a
  // 170 deg offset) sits near the maximum of the periodic cost and may stall there.
  AlignmentResult cf = align_closed_form(points);
  if (!cf.ok || max_iterations <= 0) return cf;
  AlignmentResult ce = align_ceres(points, cf.yaw_rad, cf.t_n_m, max_iterations);
  if (!ce.ok || ce.cost > cf.cost * (1.0 + 1e-9) + 1e-15) return cf;  // never worse than the start
  return ce;
}

double yaw_crb_sigma_rad(const std::vector<AlignPoint>& points) {
  double wsum = 0.0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const AlignPoint& p : points) {
    if (!(p.sigma_m > 0.0)) return std::numeric_limits<double>::infinity();
    const double w = 1.0 / (p.sigma_m * p.sigma_m);
    centroid += w * p.p_l_m.head<2>();
    wsum += w;
  }
  if (!(wsum > 0.0)) return std::numeric_limits<double>::infinity();
  centroid /= wsum;
  double info = 0.0;
  for (const AlignPoint& p : points) info += (p.p_l_m.head<2>() - centroid).squaredNorm() / (p.sigma_m * p.sigma_m);
  return info > 0.0 ? 1.0 / std::sqrt(info) : std::numeric_limits<double>::infinity();
}

}  // namespace winta::est
