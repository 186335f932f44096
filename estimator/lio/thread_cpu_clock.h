#pragma once
// A std::chrono clock that reads the calling thread's CPU time (CLOCK_THREAD_CPUTIME_ID). The
// LIO's stage timings use it so that `winta bench lio` reports the work of one core even on a
// shared, loaded machine, where wall-clock time mostly measures waiting for the CPU.
#include <chrono>
#include <ctime>

namespace winta::est {

struct ThreadCpuClock {
  using duration = std::chrono::nanoseconds;
  using rep = duration::rep;
  using period = duration::period;
  using time_point = std::chrono::time_point<ThreadCpuClock>;
  static constexpr bool is_steady = true;
  static time_point now() noexcept {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return time_point(duration(static_cast<rep>(ts.tv_sec) * 1000000000 + ts.tv_nsec));
  }
};

}  // namespace winta::est
