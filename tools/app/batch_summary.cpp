#include "app/batch_summary.h"

#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "estimator/methods/method_id.h"
#include "evaluation/nees_epochs_summary.h"
#include "evaluation/summary.h"
#include "evaluation/summary_tables.h"
#include "io/atomic_file.h"

namespace winta::app {
using nlohmann::json;

json write_batch_summary(const std::string& dir, const std::string& scenario_name,
                         const std::vector<eval::RunRecord>& records) {
  json summary = eval::summarize_batch(records);
  const std::string sidecar = dir + "/nees_epochs.jsonl";
  std::optional<eval::NeesBatchSummary> nees;
  if (std::filesystem::exists(sidecar)) {
    nees = eval::summarize_nees_epochs(sidecar, records);
    summary["nees_epochs"] = eval::nees_summary_json(*nees);
    io::write_file_atomic(dir + "/nees_epochs.json", eval::nees_epochs_json(*nees).dump() + "\n");
  }
  io::write_file_atomic(dir + "/summary.json", summary.dump(2) + "\n");
  const std::vector<eval::NamedSummary> named = {{scenario_name, summary}};
  std::ostringstream md, tex;
  eval::write_summary_markdown(md, named);
  if (nees) eval::write_nees_markdown(md, *nees);
  eval::write_summary_latex(tex, named);
  io::write_file_atomic(dir + "/summary.md", md.str());
  io::write_file_atomic(dir + "/summary.tex", tex.str());
  return summary;
}

void print_summary_table(std::ostream& os, const json& summary) {
  const char* metrics[] = {"heading_rmse_deg", "position_rmse_m", "startup_heading_rmse_deg", "recovery_heading_rmse_deg"};
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-21s", "method");
  os << buf;
  for (const char* m : metrics) os << (std::snprintf(buf, sizeof buf, " %27s", m), buf);
  os << "  failed  diverged\n";
  const json& methods = summary.value("methods", json::object());
  for (const auto& name : est::method_names()) {
    if (!methods.contains(name)) continue;
    os << (std::snprintf(buf, sizeof buf, "%-21s", name.c_str()), buf);
    for (const char* m : metrics) {
      const json* st = methods[name].contains(m) ? &methods[name][m] : nullptr;
      if (!st || !(*st)["mean"].is_number()) {
        std::snprintf(buf, sizeof buf, " %27s", "-");
      } else {
        const auto& ci = (*st)["ci95"];
        std::snprintf(buf, sizeof buf, " %8.3f [%7.3f, %7.3f]", (*st)["mean"].get<double>(),
                      ci[0].is_number() ? ci[0].get<double>() : 0.0, ci[1].is_number() ? ci[1].get<double>() : 0.0);
      }
      os << buf;
    }
    const json& f = summary.value("failures", json::object());
    const json& d = summary.value("diverged", json::object());
    os << "  " << (std::snprintf(buf, sizeof buf, "%6s  %8s", f.contains(name) ? f[name].dump().c_str() : "0",
                                 d.contains(name) ? d[name].dump().c_str() : "0"), buf) << "\n";
  }
  if (summary.contains("runs")) os << "runs: " << summary["runs"].dump() << "\n";
  os << "diverged: lost track beyond evaluation.divergence bounds and its own sigmas; those runs stay in the statistics\n";
}

}  // namespace winta::app
