#pragma once
// Display names of the methods, read from evaluation/method_labels.json (embedded at build time,
// the same file report.py reads): winta's own name for each method, with the published program
// it stands in for only as a reference ("GNSS/INS EKF (KF-GINS-style)"), so that no table names a
// peer program for winta's re-implementation.
#include <string>
#include <vector>

namespace winta::eval {

enum class MethodRole { Proposed, Fusion, Reference, Ablation };

struct MethodLabel {
  std::string id;     // method key of runs.jsonl / summary.json, e.g. "gnss_ins"
  std::string label;  // display name, e.g. "GNSS/INS EKF (KF-GINS-style)"
  MethodRole role = MethodRole::Reference;
};

// All labelled methods, in the file's order.
const std::vector<MethodLabel>& method_labels();
// Display name of a method key; unknown keys unchanged.
std::string method_display_name(const std::string& method);

}  // namespace winta::eval
