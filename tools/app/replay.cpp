#include "app/replay.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "app/evaluate_methods.h"
#include "app/run_outputs.h"
#include "core/rotation.h"

namespace winta::app {
using nlohmann::json;

ReplayResult execute_replay(const ReplayDescription& d) { return execute_replay(d, load_streams(d)); }

ReplayResult execute_replay(const ReplayDescription& d, LoadedStreams input) {
  ReplayResult r;
  r.input = std::move(input);
  r.methods = run_methods(r.input.streams, selected_methods(d.estimator.methods), d.estimator.options);
  EvaluationSettings settings;
  settings.fixes.heading_min_speed_mps = d.evaluation.heading_min_speed_mps;
  settings.fixes.course_window_s = d.evaluation.course_window_s;
  evaluate(r.input.reference, r.input.streams, settings, r.methods);
  return r;
}

void write_replay_outputs(const std::string& dir, const ReplayDescription& d, const ReplayResult& r) {
  const SensorStreams& s = r.input.streams;
  const Reference& ref = r.input.reference;
  json outages = json::array();
  for (const auto& [a, b] : ref.gnss_outages_s) outages.push_back({number_or_null(a), number_or_null(b)});
  json header = json::object();
  header["run"] = {{"replay", d.name},
                   {"imu_samples", s.imu.size()},
                   {"gnss_epochs", ref.all_gnss.size()},
                   {"gnss_epochs_used", s.gnss.size()},
                   {"outage_reference_epochs", ref.held_back.size()},
                   {"lio_samples", s.lio.size()},
                   {"gnss_outages_s", outages},
                   {"initial_heading_deg", number_or_null(s.heading_prior.yaw_rad * kRadToDeg)},
                   {"initial_heading_sigma_deg", number_or_null(s.heading_prior.sigma_rad * kRadToDeg)},
                   {"initial_heading_note", s.heading_note},
                   {"origin_lat_deg", number_or_null(s.origin.lat_rad * kRadToDeg)},
                   {"origin_lon_deg", number_or_null(s.origin.lon_rad * kRadToDeg)},
                   {"origin_h_m", number_or_null(s.origin.h_m)},
                   {"file_time_of_t0_s", number_or_null(r.input.file_time_of_t0_s)},
                   {"decoding", r.input.info}};
  write_outputs(dir, {s, ref, r.methods, header, "replay.resolved.json", replay_to_json(d)});
}

void print_replay_table(std::ostream& os, const ReplayResult& r) {
  auto f = [](double v) {
    std::ostringstream s;
    if (std::isfinite(v)) s << std::fixed << std::setprecision(3) << v;
    else s << "-";
    return s.str();
  };
  os << std::left << std::setw(18) << "method" << std::right << std::setw(14) << "out_max_m" << std::setw(14) << "out_rms_m"
     << std::setw(14) << "hdg_rms_deg" << std::setw(14) << "hdg_med_deg" << "\n";
  for (const auto& m : r.methods) {
    os << std::left << std::setw(18) << m.name << std::right;
    if (!m.applicable) {
      os << "  not applicable (" << m.note << ")\n";
      continue;
    }
    const eval::FixReferenceMetrics& x = m.fix_metrics;
    os << std::setw(14) << f(x.outage_max_drift_m) << std::setw(14) << f(x.outage_rms_drift_m) << std::setw(14)
       << f(x.heading_vs_course_rms_deg) << std::setw(14) << f(x.heading_vs_course_median_deg)
       << (m.result.failed ? "  FAILED: " + m.result.failure_reason : "") << "\n";
  }
}

}  // namespace winta::app
