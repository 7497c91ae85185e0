#include "apps/command_guard.hpp"

#include <iostream>

#include "apps/exit_codes.hpp"
#include "kinematics/json_fields.hpp"
#include "core/input_error.hpp"

namespace aisketch {

int run_guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return exit_code::bad_input;
  } catch (const ConfigError& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return exit_code::bad_input;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return exit_code::failure;
  }
}

}  // namespace aisketch
