#include "estimator/lio/iterated_update.h"
#include "estimator/lio/thread_cpu_clock.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>

#include "core/rotation.h"
#include "estimator/lio/imu_propagator.h"
#include "estimator/lio/plane_fit.h"

namespace winta::est {

namespace {
using Clock = ThreadCpuClock;  // CPU time of this thread (see thread_cpu_clock.h)
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Correspondence {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  double d = 0.0;
  bool valid = false;
};

// A plane for every point at pose (R, p): the cached plane of its map voxel if it has one
// (opt.voxel_planes), else kNN + plane fit. Returns how many were answered by a voxel plane.
std::size_t search(const LioOptions& opt, const VoxelHashMap& map, const std::vector<Eigen::Vector3f>& points_b,
                   const Eigen::Matrix3d& R, const Eigen::Vector3d& p, std::vector<Correspondence>* corr) {
  corr->assign(points_b.size(), Correspondence{});
  const Eigen::Matrix3f Rf = R.cast<float>();
  const Eigen::Vector3f pf = p.cast<float>();
  const float max_d2 = static_cast<float>(opt.max_neighbour_dist_m * opt.max_neighbour_dist_m);
  std::vector<Eigen::Vector3f> nb;
  std::vector<float> nb_d2;
  nb.reserve(16);
  nb_d2.reserve(16);
  std::size_t voxel_plane_hits = 0;
  for (std::size_t i = 0; i < points_b.size(); ++i) {
    const Eigen::Vector3f q_l = Rf * points_b[i] + pf;
    if (opt.voxel_planes) {
      if (const Plane* vp = map.voxel_plane(q_l)) {
        (*corr)[i].normal = vp->normal;
        (*corr)[i].d = vp->d;
        (*corr)[i].valid = true;
        ++voxel_plane_hits;
        continue;
      }
    }
    map.knn(q_l, opt.knn, &nb, &nb_d2);
    if (static_cast<int>(nb.size()) < opt.knn || nb_d2.back() > max_d2) continue;
    const Plane plane = fit_plane(nb, opt.plane_threshold_m, opt.plane_min_extent_m);
    if (!plane.valid) continue;
    (*corr)[i].normal = plane.normal;
    (*corr)[i].d = plane.d;
    (*corr)[i].valid = true;
  }
  return voxel_plane_hits;
}
}  // namespace

UpdateReport iterated_update(const LioOptions& opt, const VoxelHashMap& map, const std::vector<Eigen::Vector3f>& points_b,
                             LioState* x, LioTimings* timings) {
  UpdateReport rep;
  const LioState prior = *x;
  Eigen::LDLT<LioCovariance> prior_ldlt(prior.P);
  const LioCovariance P_inv = prior_ldlt.solve(LioCovariance::Identity());
  const double w = 1.0 / (opt.point_sigma_m * opt.point_sigma_m);

  LioState xj = prior;
  std::vector<Correspondence> corr;
  Eigen::Matrix3d R_search = xj.R_l_b;
  Eigen::Vector3d p_search = xj.p_l_m;
  bool need_search = true;
  LioCovariance A = P_inv;
  for (int iter = 0; iter < opt.max_iterations; ++iter) {
    if (need_search) {
      const auto t0 = Clock::now();
      const std::size_t hits = search(opt, map, points_b, xj.R_l_b, xj.p_l_m, &corr);
      if (timings) {
        timings->queries += points_b.size();
        timings->voxel_plane_hits += hits;
      }
      R_search = xj.R_l_b;
      p_search = xj.p_l_m;
      ++rep.searches;
      if (timings) timings->correspondences_s += seconds_since(t0);
    }
    const auto t1 = Clock::now();
    // Residuals and the normal equations of the 6 pose states.
    Eigen::Matrix<double, 6, 6> HtH_upper = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> Htz = Eigen::Matrix<double, 6, 1>::Zero();
    int used = 0;
    for (std::size_t i = 0; i < points_b.size(); ++i) {
      const Correspondence& c = corr[i];
      if (!c.valid) continue;
      const Eigen::Vector3d q = points_b[i].cast<double>();
      const double z = c.normal.dot(xj.R_l_b * q + xj.p_l_m) + c.d;
      // FAST-LIO2's gate: far points may have larger residuals (angular error grows with range).
      if (1.0 - 0.9 * std::abs(z) / std::sqrt(q.norm()) <= opt.residual_gate) continue;
      Eigen::Matrix<double, 6, 1> h;
      h.head<3>() = q.cross(xj.R_l_b.transpose() * c.normal);
      h.tail<3>() = c.normal;
      HtH_upper.selfadjointView<Eigen::Upper>().rankUpdate(h);
      Htz += h * z;
      ++used;
    }
    const Eigen::Matrix<double, 6, 6> HtH = HtH_upper.selfadjointView<Eigen::Upper>();
    // Degeneracy-aware remapping (Zhang et al. 2016): directions of the pose in which the planes
    // carry almost no information (open field: horizontal position and yaw) are removed from the
    // measurement, so there the IMU prediction alone decides instead of noise in nearly parallel normals.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(HtH);
    Eigen::Matrix<double, 6, 6> V = eig.eigenvectors();
    Eigen::Matrix<double, 6, 1> lam = eig.eigenvalues();
    for (int k = 0; k < 6; ++k) {
      if (!(lam(k) >= opt.degeneracy_project_eig)) {
        lam(k) = 0.0;
        V.col(k).setZero();
      }
    }
    const Eigen::Matrix<double, 6, 6> HtH_kept = V * lam.asDiagonal() * V.transpose();
    const Eigen::Matrix<double, 6, 1> Htz_kept = V * (V.transpose() * Htz);
    A = P_inv;
    A.topLeftCorner<6, 6>() += w * HtH_kept;
    LioErrorVector b = -P_inv * boxminus(xj, prior);
    b.head<6>() -= w * Htz_kept;
    const LioErrorVector dx = A.ldlt().solve(b);
    rep.correspondences = used;
    rep.info = HtH;
    ++rep.iterations;
    if (!dx.allFinite()) {
      xj = prior;
      A = P_inv;
      rep.degenerate = true;
      if (timings) timings->solve_s += seconds_since(t1);
      break;
    }
    xj = boxplus(xj, dx);
    if (timings) timings->solve_s += seconds_since(t1);

    const bool converged = dx.segment<3>(kRot).norm() < opt.converge_rot_rad && dx.segment<3>(kPos).norm() < opt.converge_trans_m;
    const double moved_rot = so3_log(Eigen::Quaterniond(R_search.transpose() * xj.R_l_b)).norm();
    const double moved_trans = (xj.p_l_m - p_search).norm();
    need_search = moved_rot > opt.research_rot_rad || moved_trans > opt.research_trans_m;
    if (converged && !need_search) break;
  }
  // Posterior covariance from the last linearization.
  LioCovariance P = A.ldlt().solve(LioCovariance::Identity());
  P = 0.5 * (P + P.transpose());
  if (P.allFinite() && xj.R_l_b.allFinite() && xj.p_l_m.allFinite()) {
    xj.P = P;
    *x = xj;
  } else {
    *x = prior;
    rep.degenerate = true;
  }

  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> e3;
  e3.computeDirect(rep.info.bottomRightCorner<3, 3>(), Eigen::EigenvaluesOnly);
  rep.min_eig_translation = e3.eigenvalues()(0);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> e6(rep.info, Eigen::EigenvaluesOnly);
  rep.min_eig_full = e6.eigenvalues()(0);
  rep.degenerate = rep.degenerate || !(rep.min_eig_translation >= opt.degeneracy_min_eig);
  if (timings) {
    timings->iterations += static_cast<std::uint64_t>(rep.iterations);
    timings->searches += static_cast<std::uint64_t>(rep.searches);
  }
  return rep;
}

}  // namespace winta::est
