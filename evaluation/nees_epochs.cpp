#include "evaluation/nees_epochs.h"

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "evaluation/chi_square.h"

namespace winta::eval {

NeesEpochSeries sample_nees_epochs(const std::vector<ErrorSample>& errors, NeesQuantity q, double period_s) {
  if (!(period_s > 0.0)) throw std::invalid_argument("sample_nees_epochs: period_s must be > 0");
  NeesEpochSeries s;
  for (const ErrorSample& e : errors) {
    const double v = q == NeesQuantity::Heading ? e.nees_heading : e.nees_position;
    if (!std::isfinite(v) || !std::isfinite(e.t_s)) continue;
    const double k = std::round(e.t_s / period_s);
    if (std::abs(e.t_s - k * period_s) > 1e-6) continue;
    const auto kk = static_cast<long long>(k);
    if (!s.epoch.empty() && s.epoch.back() == kk) continue;  // a duplicate time: the first sample
    s.epoch.push_back(kk);
    s.nees.push_back(v);
  }
  return s;
}

void NeesEpochAccumulator::add(const NeesEpochSeries& r) {
  for (std::size_t i = 0; i < r.epoch.size(); ++i) {
    auto& a = acc_[r.epoch[i]];
    a.first += r.nees[i];
    ++a.second;
  }
  ++runs_;
}

NeesEpochSummary NeesEpochAccumulator::summary(double dof, double period_s, double level, int min_runs) const {
  if (!(dof > 0.0)) throw std::invalid_argument("aggregate_nees_epochs: dof must be > 0");
  if (!(level > 0.0 && level < 1.0)) throw std::invalid_argument("aggregate_nees_epochs: level must be in (0, 1)");
  if (!(period_s > 0.0)) throw std::invalid_argument("aggregate_nees_epochs: period_s must be > 0");
  if (min_runs < 1) throw std::invalid_argument("aggregate_nees_epochs: min_runs must be >= 1");
  NeesEpochSummary s;
  s.dof = dof;
  s.level = level;
  s.period_s = period_s;
  std::map<int, std::pair<double, double>> bounds;  // the interval depends on M only
  int inside = 0, above = 0;
  double sum = 0.0;
  for (const auto& [k, a] : acc_) {
    if (a.second < min_runs) continue;
    auto b = bounds.find(a.second);
    if (b == bounds.end()) b = bounds.emplace(a.second, nees_bounds(dof, a.second, level)).first;
    const double m = a.first / a.second;
    s.t_s.push_back(static_cast<double>(k) * period_s);
    s.runs.push_back(a.second);
    s.mean.push_back(m);
    s.lo.push_back(b->second.first);
    s.hi.push_back(b->second.second);
    inside += (m >= b->second.first && m <= b->second.second) ? 1 : 0;
    above += m > b->second.second ? 1 : 0;
    sum += m;
  }
  s.epochs = static_cast<int>(s.mean.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.fraction_inside = s.epochs ? static_cast<double>(inside) / s.epochs : nan;
  s.fraction_above = s.epochs ? static_cast<double>(above) / s.epochs : nan;
  s.mean_over_epochs = s.epochs ? sum / s.epochs : nan;
  return s;
}

NeesEpochSummary aggregate_nees_epochs(const std::vector<NeesEpochSeries>& runs, double dof, double period_s,
                                       double level, int min_runs) {
  NeesEpochAccumulator acc;
  for (const NeesEpochSeries& r : runs) acc.add(r);
  return acc.summary(dof, period_s, level, min_runs);
}

nlohmann::json to_json(const NeesEpochSummary& s) {
  const auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"dof", s.dof}, {"level", s.level}, {"period_s", s.period_s}, {"epochs", s.epochs},
          {"fraction_inside", num(s.fraction_inside)}, {"fraction_above", num(s.fraction_above)},
          {"mean_over_epochs", num(s.mean_over_epochs)}, {"t_s", s.t_s}, {"runs", s.runs},
          {"mean", s.mean}, {"lo", s.lo}, {"hi", s.hi}};
}

}  // namespace winta::eval
