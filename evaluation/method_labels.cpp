#include "evaluation/method_labels.h"

#include <stdexcept>

#include <nlohmann/json.hpp>

#include "evaluation/method_labels_json.h"

namespace winta::eval {
namespace {

MethodRole role_of(const std::string& s) {
  if (s == "proposed") return MethodRole::Proposed;
  if (s == "fusion") return MethodRole::Fusion;
  if (s == "reference") return MethodRole::Reference;
  if (s == "ablation") return MethodRole::Ablation;
  throw std::logic_error("evaluation/method_labels.json: expected role proposed, fusion, reference or ablation, found " + s);
}

std::vector<MethodLabel> parse_labels() {
  const nlohmann::json j = nlohmann::json::parse(detail::kMethodLabelsJson);
  std::vector<MethodLabel> out;
  for (const auto& m : j.at("methods"))
    out.push_back({m.at("id").get<std::string>(), m.at("label").get<std::string>(), role_of(m.at("role").get<std::string>())});
  return out;
}

}  // namespace

const std::vector<MethodLabel>& method_labels() {
  // parsed once: the text is a compile-time constant, so every call sees the same table
  static const std::vector<MethodLabel> labels = parse_labels();
  return labels;
}

std::string method_display_name(const std::string& method) {
  for (const MethodLabel& m : method_labels())
    if (m.id == method) return m.label;
  return method;
}

}  // namespace winta::eval
