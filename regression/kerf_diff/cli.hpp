// kerf-diff's command line, as a function so that tests can run it without a process.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace kerf::diff {

// kerf-diff [-stat] [-f CASE.comp] FILE1.e FILE2.e; `args` excludes the program name.
// Returns the exit status (see exit_status in compare.hpp).
int run_kerf_diff(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace kerf::diff
