#include "apps/commands/command_guard.hpp"

#include <iostream>

#include "apps/pipeline/exit_codes.hpp"
#include "io/json_fields.hpp"
#include "core/input_error.hpp"
#include "core/input_limits.hpp"
#include "core/progress.hpp"

namespace aisketch {

int run_guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return exit_code::bad_input;
  } catch (const Interrupted&) {
    std::cerr << "interrupted: nothing was written" << std::endl;
    return exit_code::interrupted;
  } catch (const LimitError& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return exit_code::outside_limits;
  } catch (const ConfigError& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return exit_code::bad_input;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return exit_code::failure;
  }
}

}  // namespace aisketch
