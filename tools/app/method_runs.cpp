#include "app/method_runs.h"

#include <algorithm>
#include <exception>

namespace winta::app {
namespace {
// A simulated LIO that produced nothing still counts (its methods run and fail); a log without
// odometry samples does not.
bool has_odometry(const SensorStreams& s) { return s.odometry == OdometrySource::Simulated || !s.lio.empty(); }
}  // namespace

std::vector<est::MethodId> selected_methods(const std::vector<std::string>& requested) {
  std::vector<est::MethodId> out;
  for (const auto& name : est::method_names()) {
    if (!requested.empty() && std::find(requested.begin(), requested.end(), name) == requested.end()) continue;
    if (const auto id = est::method_from_name(name)) out.push_back(*id);
  }
  return out;
}

bool needs_odometry(est::MethodId id) { return id != est::MethodId::GnssOnly && id != est::MethodId::GnssIns; }

std::vector<MethodRun> run_methods(const SensorStreams& streams, const std::vector<est::MethodId>& methods,
                                   const est::EstimatorOptions& options) {
  const est::EstimatorInput input = estimator_input(streams);
  std::vector<MethodRun> out;
  out.reserve(methods.size());
  for (const est::MethodId id : methods) {
    MethodRun m;
    m.id = id;
    m.name = est::to_string(id);
    if (needs_odometry(id) && !has_odometry(streams)) {
      m.applicable = false;
      m.note = "needs LiDAR odometry; the replay has no odometry source (source.odometry_tum or source.pcd_dir)";
      out.push_back(std::move(m));
      continue;
    }
    try {
      m.result = est::run_method(id, input, options);
    } catch (const std::exception& e) {
      m.result.failed = true;
      m.result.failure_reason = e.what();
    }
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace winta::app
