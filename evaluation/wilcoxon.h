#pragma once
// Paired two-sided Wilcoxon signed-rank test and simple paired effect measures.
//  - differences d = a - b; non-finite pairs are dropped.
//  - zero differences: Wilcox (default: dropped before ranking) or Pratt (ranked with the
//    others, then their ranks dropped; Cureton's adjustment of mean/variance in the normal case).
//  - ties get mid-ranks.
//  - exact p-value for n <= exact_max_n: the permutation distribution of W+ over all 2^n sign
//    assignments of the (mid-)ranks, by dynamic programming on doubled ranks, so it is exact
//    with ties too (scipy's exact mode ignores ties; without ties both agree).
//  - above: normal approximation with the tie correction of the variance and a continuity
//    correction of 0.5 (as scipy.stats.wilcoxon(method="approx", correction=True)).
//  p = min(1, 2 * min(P(W+ <= w), P(W+ >= w))).
#include <string>
#include <vector>

namespace winta::eval {

enum class ZeroMethod { Wilcox, Pratt };

struct WilcoxonOptions {
  ZeroMethod zero_method = ZeroMethod::Wilcox;  // zero-difference handling (default Wilcox)
  int exact_max_n = 25;                         // [-] exact distribution up to this many ranks (default 25)
  bool continuity_correction = true;            // 0.5 correction in the normal approximation (default true)

  std::vector<std::string> validate() const;
};

struct WilcoxonResult {
  std::size_t n = 0;           // non-zero differences used
  std::size_t n_zero = 0;      // zero differences
  double w_plus = 0.0;         // sum of ranks of positive differences
  double w_minus = 0.0;        // sum of ranks of negative differences
  double z = 0.0;              // normal-approximation statistic (NaN in exact mode)
  double p_value = 1.0;        // two-sided; 1 when nothing is left to test
  bool exact = false;
};

WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& a, const std::vector<double>& b,
                                    const WilcoxonOptions& opts = {});

struct PairedComparison {
  std::size_t n = 0;           // finite pairs
  double wilcoxon_p = 1.0;     // two-sided p of the signed-rank test
  double win_rate = 0.0;       // fraction of pairs with a < b strictly (lower is better for errors)
  double median_diff = 0.0;    // median of a - b
  std::size_t identical = 0;   // pairs with a == b exactly (the method did the same in that run)
};

// a, b index-aligned (same run at the same index); NaN/inf pairs are dropped.
PairedComparison compare_paired(const std::vector<double>& a, const std::vector<double>& b,
                                const WilcoxonOptions& opts = {});

}  // namespace winta::eval
