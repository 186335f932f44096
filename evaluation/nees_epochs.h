#pragma once
// NEES as the field evaluates a filter's consistency (Bar-Shalom, Li, Kirubarajan, "Estimation with
// Applications to Tracking and Navigation", Sec. 5.4; ov_eval's per-epoch NEES): at each epoch k the
// NEES of M independent runs is averaged, and M * mean_k ~ chi2(M * dof) for a consistent filter, so
// mean_k must lie in [chi2^-1((1-level)/2, M dof), chi2^-1((1+level)/2, M dof)] / M. The figure of merit
// is the fraction of epochs inside that interval (about `level` for a consistent filter, far below for
// an optimistic or a pessimistic one). The one-number time mean of a run stays a summary only.
// Epochs are grid times k * period_s (the fused methods output on a 10 Hz grid, GNSS epochs included),
// so every run of a batch has the same epochs; an epoch with fewer than min_runs runs is left out.
#include <map>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluation/error_series.h"

namespace winta::eval {

enum class NeesQuantity { Heading, Position };  // 1 dof, 3 dof

// One run's NEES at the grid epochs (grid index k = round(t / period_s), kept when |t - k period_s| <=
// 1e-6 s and the NEES is finite), in time order.
struct NeesEpochSeries {
  std::vector<long long> epoch;  // grid index k
  std::vector<double> nees;
};
NeesEpochSeries sample_nees_epochs(const std::vector<ErrorSample>& errors, NeesQuantity q, double period_s);

struct NeesEpochSummary {
  double dof = 0.0, level = 0.0, period_s = 0.0;
  std::vector<double> t_s;          // epoch time
  std::vector<int> runs;            // M_k
  std::vector<double> mean, lo, hi;  // mean NEES over the runs and its two-sided interval
  int epochs = 0;                   // epochs with >= min_runs runs
  double fraction_inside = 0.0;     // of those epochs, inside [lo, hi] (NaN without epochs)
  double fraction_above = 0.0;      // above hi (optimistic)
  double mean_over_epochs = 0.0;    // time mean of mean_k (the old one-number summary's analogue)
};

// The per-epoch sums of runs added one at a time, so that a batch can stream its runs instead of
// holding them all. Each epoch's sum is taken in the order of add(): add the runs in run-index order
// and the result does not depend on how the batch was run (threads, shards, resumes).
class NeesEpochAccumulator {
 public:
  void add(const NeesEpochSeries& run);
  int runs() const { return runs_; }  // series added
  // Throws std::invalid_argument as aggregate_nees_epochs does.
  NeesEpochSummary summary(double dof, double period_s, double level = 0.95, int min_runs = 2) const;

 private:
  std::map<long long, std::pair<double, int>> acc_;  // epoch -> (sum, count), in epoch order
  int runs_ = 0;
};

// Throws std::invalid_argument for dof <= 0, level outside (0, 1), period_s <= 0 or min_runs < 1.
NeesEpochSummary aggregate_nees_epochs(const std::vector<NeesEpochSeries>& runs, double dof, double period_s,
                                       double level = 0.95, int min_runs = 2);

// {dof, level, period_s, epochs, fraction_inside, fraction_above, mean_over_epochs, t_s, runs, mean, lo, hi}
nlohmann::json to_json(const NeesEpochSummary& s);

}  // namespace winta::eval
