#pragma once
// Tests on the real logs in ../shared/data/real. Outside CI a missing log skips the test (a
// developer machine may not hold the data); with CI=true it fails it, so a CI run cannot pass by
// skipping the only checks against real sensors.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace winta::test {

inline bool in_ci() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

}  // namespace winta::test

// Use in a TEST body: skips (or fails, with CI=true) when `present` is false.
#define WINTA_REQUIRE_REAL_DATA(present, message)                                   \
  do {                                                                               \
    if (!(present)) {                                                                \
      if (::winta::test::in_ci()) {                                                  \
        FAIL() << "CI=true and the real data are missing: " << message;              \
      } else {                                                                       \
        GTEST_SKIP() << message;                                                     \
      }                                                                              \
    }                                                                                \
  } while (0)
