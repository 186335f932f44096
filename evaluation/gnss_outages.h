#pragma once
// GNSS outage windows: derived from the receiver's solution stream (gaps and stretches below
// a required solution state) and/or given as scheduled windows, merged into one sorted list.
#include <string>
#include <utility>
#include <vector>

#include "core/gnss_sample.h"
#include "core/time_window.h"

namespace winta::eval {

using TimeWindow = winta::TimeWindow;  // [start, end] [s]

struct GnssOutageOptions {
  double rate_hz = 1.0;                        // [Hz] nominal solution rate (default 1)
  double gap_factor = 1.5;                     // [-] a gap > gap_factor / rate_hz is an outage (default 1.5)
  GnssStatus min_status = GnssStatus::Fix;     // epochs below this state count as unavailable (default Fix)
  bool include_leading = false;                // count a bad stretch before the first good epoch (default false:
                                               // that is the startup, not an outage)
  double min_duration_s = 0.0;                 // [s] drop outages shorter than this (default 0)

  std::vector<std::string> validate() const;
};

// Outages from a time-sorted epoch stream. A gap outage runs from the first missing epoch
// (last good + 1/rate) to the next good epoch; a bad-state outage from the first bad epoch (or
// the first missing one) to the next good epoch. A stretch that never ends gets end = +inf.
std::vector<TimeWindow> derive_gnss_outages(const std::vector<GnssSample>& epochs,
                                            const GnssOutageOptions& opts);

// Sorted union of windows (overlapping or touching windows are joined).
std::vector<TimeWindow> merge_windows(std::vector<TimeWindow> windows);

}  // namespace winta::eval
