#pragma once
// One run's per-epoch NEES of every method as one line of OUT/nees_epochs.jsonl, the sidecar of
// runs.jsonl that the per-epoch consistency check of a batch is computed from (nees_epochs.h,
// nees_epochs_summary.h):
//   {"run":3,"seed":123,"period_s":0.1,"methods":{"<method>":{"heading":{"epochs":[[k0,n],...],
//    "nees":[...]},"position":{...}},...}}
// "epochs" lists the grid indices k (t = k * period_s) as spans [first k, count], "nees" the values
// in that order. Values are stored at float precision (the shortest decimal that reads back as the
// same float, ~7 significant digits: half the bytes of doubles, far finer than any chi-square bound;
// evaluation/README.md, "Per-epoch NEES"). A series is left out when the method has no such
// covariance; a method without either is left out.
// The line is a function of the run's seed alone, so the sidecar lines of a batch are the same
// bytes however it was run (threads, shards, resumes, MPI ranks).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "evaluation/nees_epochs.h"

namespace winta::eval {

struct MethodNeesEpochs {
  NeesEpochSeries heading;   // 1 dof; empty: no yaw covariance
  NeesEpochSeries position;  // 3 dof; empty: no position covariance
};

struct RunNeesEpochs {
  std::uint64_t run = 0;
  std::uint64_t seed = 0;
  double period_s = 0.1;
  std::map<std::string, MethodNeesEpochs> methods;

  bool operator==(const RunNeesEpochs& o) const;
};

// The values of `s` rounded to float, as the sidecar stores them (so that a record built in memory
// equals the one read back).
NeesEpochSeries at_float_precision(NeesEpochSeries s);

std::string to_nees_line(const RunNeesEpochs& r);  // no trailing newline
// Throws std::runtime_error naming the missing or ill-typed field.
RunNeesEpochs parse_nees_line(const std::string& line);
// The "run" of a line without parsing the whole of it (lines written by to_nees_line start with
// {"run":N,); any other line is parsed. Throws std::runtime_error if there is no run index.
std::uint64_t nees_line_run(const std::string& line);

// Sidecar lines of several sources (shards, MPI ranks) as one: sorted by run; a line repeated
// byte for byte is kept once, two different lines of one run index throw std::runtime_error.
std::vector<std::string> merge_nees_lines(const std::vector<std::vector<std::string>>& parts);

}  // namespace winta::eval
