// kerf-diff: compares two Exodus II files as exodiff does (see cli.hpp for the command line).
#include <iostream>

#include "cli.hpp"

int main(int argc, char** argv) {
  return kerf::diff::run_kerf_diff({argv + 1, argv + argc}, std::cout, std::cerr);
}
