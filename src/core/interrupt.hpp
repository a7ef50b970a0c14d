#pragma once
// Clean interruption: SIGINT and SIGTERM only raise a flag; the solver checks it between steps,
// writes the current state to every output and stops with exit code 4 (see src/app/main.cpp).
#include <stdexcept>
#include <string>

namespace kerf {

void install_interrupt_handlers();
bool interrupt_requested();

// Thrown by a solver once the interrupted step is complete and written.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace kerf
