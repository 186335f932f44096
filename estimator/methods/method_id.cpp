#include "estimator/methods/method_id.h"

#include <array>
#include <utility>

namespace winta::est {
namespace {
constexpr std::array<std::pair<MethodId, const char*>, 9> kNames{{
    {MethodId::GnssOnly, "gnss_only"},
    {MethodId::LioOnly, "lio_only"},
    {MethodId::GnssIns, "gnss_ins"},
    {MethodId::Baseline, "baseline"},
    {MethodId::WintaGil, "winta_gil"},
    {MethodId::WintaGilConsistent, "winta_gil_consistent"},
    {MethodId::NoImuComp, "no_imu_comp"},
    {MethodId::NoQualityFilter, "no_quality_filter"},
    {MethodId::HalfWeight, "half_weight"},
}};
}  // namespace

std::vector<std::string> method_names() {
  std::vector<std::string> v;
  for (const auto& [id, name] : kNames) v.emplace_back(name);
  return v;
}

std::string to_string(MethodId id) {
  for (const auto& [i, name] : kNames)
    if (i == id) return name;
  return "unknown";
}

std::optional<MethodId> method_from_name(const std::string& name) {
  for (const auto& [id, n] : kNames)
    if (name == n) return id;
  return std::nullopt;
}

bool uses_winta(MethodId id) { return static_cast<int>(id) >= static_cast<int>(MethodId::WintaGil); }

}  // namespace winta::est
