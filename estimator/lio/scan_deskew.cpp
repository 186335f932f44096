#include "estimator/lio/scan_deskew.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace winta::est {

namespace {
// A propagation step re-expressed relative to the end pose, in float for the per-point loop:
// q_end = A (q + phi x q + 0.5 phi x (phi x q)) + b + V tau + C tau^2, phi = omega tau.
struct NodeRel {
  double t_s;
  Eigen::Matrix3f A;
  Eigen::Vector3f b, V, C, omega;
};
}  // namespace

std::vector<Eigen::Vector3f> deskew_scan(const LidarScan& scan, const Mounting& mounting,
                                         const std::vector<ImuPoseNode>& nodes, const Eigen::Matrix3d& R_l_end,
                                         const Eigen::Vector3d& p_l_end, const DeskewInput& in) {
  if (nodes.empty()) throw std::runtime_error("deskew_scan: no propagation nodes");
  const Eigen::Matrix3d R_end_l = R_l_end.transpose();
  std::vector<NodeRel> rel(nodes.size());
  std::vector<double> times(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const ImuPoseNode& n = nodes[i];
    rel[i].t_s = n.t_s;
    rel[i].A = (R_end_l * n.R_l_b).cast<float>();
    rel[i].b = (R_end_l * (n.p_l_m - p_l_end)).cast<float>();
    rel[i].V = (R_end_l * n.v_l_mps).cast<float>();
    rel[i].C = (0.5 * R_end_l * n.a_l_mps2).cast<float>();
    rel[i].omega = n.omega_b_rad_s.cast<float>();
    times[i] = n.t_s;
  }
  const Eigen::Matrix3f R_b_L = mounting.q_b_lidar.normalized().toRotationMatrix().cast<float>();
  const Eigen::Vector3f p_b_L = mounting.p_b_lidar_m.cast<float>();
  const float rmin2 = static_cast<float>(in.min_range_m * in.min_range_m);
  const float rmax2 = static_cast<float>(in.max_range_m * in.max_range_m);
  const std::size_t stride = static_cast<std::size_t>(std::max(1, in.point_stride));

  std::vector<Eigen::Vector3f> out;
  out.reserve(scan.points.size() / stride + 1);
  std::size_t k = 0;  // node hint: points are mostly time ordered
  for (std::size_t i = 0; i < scan.points.size(); i += stride) {
    const LidarPoint& lp = scan.points[i];
    const Eigen::Vector3f pL(lp.x_m, lp.y_m, lp.z_m);
    const float r2 = pL.squaredNorm();
    if (!(r2 >= rmin2 && r2 <= rmax2)) continue;  // also drops NaN
    const double t = scan.t_start_s + static_cast<double>(lp.t_offset_s);
    if (!(times[k] <= t && (k + 1 == times.size() || t < times[k + 1]))) {
      const auto it = std::upper_bound(times.begin(), times.end(), t);
      k = (it == times.begin()) ? 0 : static_cast<std::size_t>(it - times.begin()) - 1;
    }
    const NodeRel& n = rel[k];
    const float tau = static_cast<float>(t - n.t_s);
    const Eigen::Vector3f q = R_b_L * pL + p_b_L;
    const Eigen::Vector3f phi = n.omega * tau;
    const Eigen::Vector3f pq = phi.cross(q);
    const Eigen::Vector3f q_rot = q + pq + 0.5f * phi.cross(pq);
    out.push_back(n.A * q_rot + n.b + n.V * tau + n.C * (tau * tau));
  }
  return out;
}

void correct_nodes(std::vector<ImuPoseNode>* nodes, double t_end_s, const NodeEndState& prior,
                   const NodeEndState& posterior) {
  const Eigen::Matrix3d R_corr = posterior.R_l_b * prior.R_l_b.transpose();
  const Eigen::Vector3d dv = posterior.v_l_mps - R_corr * prior.v_l_mps;
  for (ImuPoseNode& n : *nodes) {
    n.p_l_m = posterior.p_l_m + R_corr * (n.p_l_m - prior.p_l_m) - dv * (t_end_s - n.t_s);
    n.R_l_b = R_corr * n.R_l_b;
    n.v_l_mps = R_corr * n.v_l_mps + dv;
    n.a_l_mps2 = R_corr * n.a_l_mps2;
  }
}

}  // namespace winta::est
