#pragma once
// The exit codes of every winta command: bad input (a scenario or description key, an input
// file, an argument: ScenarioError, io::InputError, std::invalid_argument) is 2, any other
// failure 1, each with its message on `err`.
#include <functional>
#include <ostream>

namespace winta::app {

int run_with_exit_codes(const std::function<int()>& action, std::ostream& err);

}  // namespace winta::app
