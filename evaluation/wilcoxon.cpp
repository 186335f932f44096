#include "evaluation/wilcoxon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "evaluation/statistics.h"

namespace winta::eval {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Mid-ranks (1-based) of |v|; also the tie-group sizes.
std::vector<double> mid_ranks(const std::vector<double>& absval, std::vector<std::size_t>* tie_sizes) {
  const std::size_t n = absval.size();
  std::vector<std::size_t> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t i, std::size_t j) { return absval[i] < absval[j]; });
  std::vector<double> r(n);
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && absval[idx[j + 1]] == absval[idx[i]]) ++j;
    const double rank = 0.5 * static_cast<double>(i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) r[idx[k]] = rank;
    if (tie_sizes && j > i) tie_sizes->push_back(j - i + 1);
    i = j + 1;
  }
  return r;
}

// Exact two-sided p of W+ given the ranks (doubled to integers: mid-ranks are multiples of 1/2).
double exact_p(const std::vector<double>& ranks, double w_plus) {
  std::vector<int> r2;
  int total = 0;
  for (double r : ranks) {
    r2.push_back(static_cast<int>(std::lround(2.0 * r)));
    total += r2.back();
  }
  // count[s] = number of sign assignments with doubled W+ = s (as double: 2^n fits exactly)
  std::vector<double> count(static_cast<std::size_t>(total) + 1, 0.0);
  count[0] = 1.0;
  int reach = 0;
  for (int r : r2) {
    for (int s = reach; s >= 0; --s) count[static_cast<std::size_t>(s + r)] += count[static_cast<std::size_t>(s)];
    reach += r;
  }
  const double all = std::ldexp(1.0, static_cast<int>(ranks.size()));
  const int w2 = static_cast<int>(std::lround(2.0 * w_plus));
  double le = 0.0, ge = 0.0;
  for (int s = 0; s <= total; ++s) {
    if (s <= w2) le += count[static_cast<std::size_t>(s)];
    if (s >= w2) ge += count[static_cast<std::size_t>(s)];
  }
  return std::min(1.0, 2.0 * std::min(le, ge) / all);
}
}  // namespace

std::vector<std::string> WilcoxonOptions::validate() const {
  std::vector<std::string> bad;
  if (exact_max_n < 0 || exact_max_n > 60) bad.push_back("exact_max_n must be in [0, 60]");
  return bad;
}

WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& a, const std::vector<double>& b,
                                    const WilcoxonOptions& opts) {
  if (a.size() != b.size()) throw std::runtime_error("wilcoxon_signed_rank: a and b differ in length");
  if (!opts.validate().empty()) throw std::runtime_error("wilcoxon_signed_rank: invalid WilcoxonOptions");
  std::vector<double> d;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isfinite(a[i]) && std::isfinite(b[i])) d.push_back(a[i] - b[i]);
  }
  WilcoxonResult res;
  res.z = kNaN;
  res.n_zero = static_cast<std::size_t>(std::count(d.begin(), d.end(), 0.0));
  if (opts.zero_method == ZeroMethod::Wilcox) d.erase(std::remove(d.begin(), d.end(), 0.0), d.end());

  std::vector<double> absd(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) absd[i] = std::abs(d[i]);
  std::vector<std::size_t> ties_all;
  std::vector<double> r = mid_ranks(absd, &ties_all);
  // keep the ranks of non-zero differences (Pratt: zeros were ranked, now dropped)
  std::vector<double> ranks;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i] > 0.0) res.w_plus += r[i];
    if (d[i] < 0.0) res.w_minus += r[i];
    if (d[i] != 0.0) ranks.push_back(r[i]);
  }
  res.n = ranks.size();
  if (ranks.empty()) return res;

  if (static_cast<int>(ranks.size()) <= opts.exact_max_n) {
    res.exact = true;
    res.p_value = exact_p(ranks, res.w_plus);
    return res;
  }
  // normal approximation (scipy's formulas, Cureton's adjustment for Pratt)
  const double count = static_cast<double>(d.size());
  double mean = count * (count + 1.0) * 0.25;
  double var24 = count * (count + 1.0) * (2.0 * count + 1.0);
  if (opts.zero_method == ZeroMethod::Pratt) {
    const double nz = static_cast<double>(res.n_zero);
    mean -= nz * (nz + 1.0) * 0.25;
    var24 -= nz * (nz + 1.0) * (2.0 * nz + 1.0);
  }
  // tie correction over tie groups among the non-zero ranks
  std::vector<double> sorted = ranks;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t j = i;
    while (j + 1 < sorted.size() && sorted[j + 1] == sorted[i]) ++j;
    const double t = static_cast<double>(j - i + 1);
    if (t > 1.0) var24 -= 0.5 * t * (t * t - 1.0);
    i = j + 1;
  }
  const double se = std::sqrt(var24 / 24.0);
  const double t_stat = std::min(res.w_plus, res.w_minus);
  double corr = 0.0;
  if (opts.continuity_correction) corr = 0.5 * ((t_stat > mean) - (t_stat < mean));
  res.z = (t_stat - mean - corr) / se;
  res.p_value = std::min(1.0, std::erfc(std::abs(res.z) / std::sqrt(2.0)));
  return res;
}

PairedComparison compare_paired(const std::vector<double>& a, const std::vector<double>& b,
                                const WilcoxonOptions& opts) {
  if (a.size() != b.size()) throw std::runtime_error("compare_paired: a and b differ in length");
  PairedComparison c;
  std::vector<double> fa, fb, diff;
  std::size_t wins = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(a[i]) || !std::isfinite(b[i])) continue;
    fa.push_back(a[i]);
    fb.push_back(b[i]);
    diff.push_back(a[i] - b[i]);
    if (a[i] < b[i]) ++wins;
    if (a[i] == b[i]) ++c.identical;
  }
  c.n = fa.size();
  if (c.n == 0) {
    c.wilcoxon_p = c.win_rate = c.median_diff = kNaN;
    return c;
  }
  c.wilcoxon_p = wilcoxon_signed_rank(fa, fb, opts).p_value;
  c.win_rate = static_cast<double>(wins) / static_cast<double>(c.n);
  c.median_diff = median(diff);
  return c;
}

}  // namespace winta::eval
