#include "app/exit_codes.h"

#include <stdexcept>

#include "app/scenario_error.h"
#include "io/input_error.h"

namespace winta::app {

int run_with_exit_codes(const std::function<int()>& action, std::ostream& err) {
  try {
    return action ? action() : 0;
  } catch (const ScenarioError& e) {
    err << "winta: error: " << e.what() << "\n";
    return 2;
  } catch (const io::InputError& e) {
    err << "winta: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << "winta: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "winta: failed: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace winta::app
