#pragma once
// GNSS outages as the two shapes they take: a scheduled outage (where a scenario or a replay
// description says the receiver goes silent) and a time window [start, end] (what the
// evaluation derives from the epoch stream and scores against).
#include <utility>

namespace winta {

// A scheduled outage. The time base is its owner's: receiver time in a scenario
// (gnss.outages), seconds from the log's first GNSS epoch in a replay description.
struct ScheduledOutage {
  double start_s = 0.0;     // start [s]
  double duration_s = 0.0;  // length [s]; the window is [start_s, start_s + duration_s)
};

using TimeWindow = std::pair<double, double>;  // [start, end] [s]

}  // namespace winta
