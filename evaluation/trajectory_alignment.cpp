#include "evaluation/trajectory_alignment.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>

namespace winta::eval {
namespace {

// Below this mean squared horizontal spread [m^2] the positions do not determine a yaw.
constexpr double kMinSpreadM2 = 1e-12;
// Below this ratio to the largest the second singular value of the cross-covariance counts as 0.
constexpr double kMinRelativeSingularValue = 1e-12;

AlignmentTransform invalid() {
  AlignmentTransform T;
  T.valid = false;
  return T;
}

// evo refuses an Umeyama fit whose cross-covariance (eq. 38) has rank < 2 (GeometryException
// "Degenerate covariance rank"): positions standing still or on one straight line leave the
// rotation about that line free. The same rule here, relative to the largest singular value.
bool umeyama_determined(const Eigen::Matrix3Xd& p_est_e_m, const Eigen::Matrix3Xd& p_true_n_m) {
  const Eigen::Matrix3Xd x = p_est_e_m.colwise() - p_est_e_m.rowwise().mean();
  const Eigen::Matrix3Xd y = p_true_n_m.colwise() - p_true_n_m.rowwise().mean();
  const Eigen::Vector3d d = Eigen::JacobiSVD<Eigen::Matrix3d>(y * x.transpose()).singularValues();
  return d(0) > 0.0 && d(1) > kMinRelativeSingularValue * d(0);
}

// SE(3) / Sim(3): Eigen::umeyama is Umeyama 1991's closed form (SVD of the cross-covariance,
// eq. 38; reflection guard S, eqs. 39-40; scale eq. 42; translation eq. 41), the same algorithm
// as evo's geometry.umeyama_alignment, so the library's is used rather than a local copy.
AlignmentTransform umeyama_fit(const Eigen::Matrix3Xd& p_est_e_m, const Eigen::Matrix3Xd& p_true_n_m,
                               bool with_scale) {
  const Eigen::Matrix4d T = Eigen::umeyama(p_est_e_m, p_true_n_m, with_scale);
  AlignmentTransform out;
  const Eigen::Matrix3d sR = T.topLeftCorner<3, 3>();
  // |det(sR)| = s^3 with det(R) = +1
  out.scale = with_scale ? std::cbrt(sR.determinant()) : 1.0;
  out.R_n_e = sR / out.scale;
  out.t_n_m = T.topRightCorner<3, 1>();
  return out;
}

// 4-DoF: with x_i, y_i the centred estimated / true positions, sum_i y_i . Rz(yaw) x_i =
// A cos(yaw) + B sin(yaw) with A = sum (x_N y_N + x_E y_E), B = sum (x_N y_E - x_E y_N) (the
// vertical components do not depend on yaw), maximal at yaw = atan2(B, A); then t = y_mean -
// Rz x_mean (the yaw-only Procrustes problem; Umeyama's eq. 41 for the translation).
AlignmentTransform position_yaw_fit(const Eigen::Matrix3Xd& p_est_e_m, const Eigen::Matrix3Xd& p_true_n_m) {
  const Eigen::Vector3d x_mean = p_est_e_m.rowwise().mean();
  const Eigen::Vector3d y_mean = p_true_n_m.rowwise().mean();
  const Eigen::Matrix2Xd x = (p_est_e_m.colwise() - x_mean).topRows<2>();
  const Eigen::Matrix2Xd y = (p_true_n_m.colwise() - y_mean).topRows<2>();
  if (x.squaredNorm() / static_cast<double>(x.cols()) < kMinSpreadM2) return invalid();
  const double A = (x.row(0).cwiseProduct(y.row(0)) + x.row(1).cwiseProduct(y.row(1))).sum();
  const double B = (x.row(0).cwiseProduct(y.row(1)) - x.row(1).cwiseProduct(y.row(0))).sum();
  AlignmentTransform out;
  out.R_n_e = Eigen::AngleAxisd(std::atan2(B, A), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  out.t_n_m = y_mean - out.R_n_e * x_mean;
  return out;
}

}  // namespace

AlignmentTransform align_trajectory(const Eigen::Matrix3Xd& p_est_e_m, const Eigen::Matrix3Xd& p_true_n_m,
                                    Alignment alignment) {
  if (alignment == Alignment::None) return {};
  if (p_est_e_m.cols() < 3 || p_est_e_m.cols() != p_true_n_m.cols()) return invalid();
  if (!p_est_e_m.allFinite() || !p_true_n_m.allFinite()) return invalid();
  if (alignment == Alignment::PositionYaw) return position_yaw_fit(p_est_e_m, p_true_n_m);
  if (!umeyama_determined(p_est_e_m, p_true_n_m)) return invalid();
  return umeyama_fit(p_est_e_m, p_true_n_m, alignment == Alignment::Sim3);
}

Eigen::Matrix3Xd apply_alignment(const AlignmentTransform& T, const Eigen::Matrix3Xd& p_est_e_m) {
  return ((T.scale * T.R_n_e) * p_est_e_m).colwise() + T.t_n_m;
}

}  // namespace winta::eval
