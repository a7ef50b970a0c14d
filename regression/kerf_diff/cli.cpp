#include "cli.hpp"

#include <exception>
#include <optional>

#include "comp_file.hpp"
#include "compare.hpp"
#include "exodus_reader.hpp"
#include "report.hpp"

namespace kerf::diff {

namespace {

constexpr const char* usage =
    "usage: kerf-diff [-stat] [-f CASE.comp] FILE1.e FILE2.e\n"
    "  Compares two Exodus II files: coordinates, time values and global, nodal and element\n"
    "  variables at every step, nodes and elements matched by id. Without -f, every variable\n"
    "  both files have is compared at relative 1e-6 (exodiff's defaults).\n"
    "  -f FILE  exodiff command file naming variables and tolerances\n"
    "  -stat    accepted for exodiff compatibility; the exit status is always set\n"
    "  exit status: 0 files match, 1 files differ, 2 could not compare as asked\n";

struct Options {
  std::string command_file;
  std::vector<std::string> files;
  bool help = false;
};

// nullopt, with the reason written to err, on a command line it cannot use.
std::optional<Options> parse_options(const std::vector<std::string>& args, std::ostream& err) {
  Options options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "-f" || arg == "-file" || arg == "--file") {
      if (++i == args.size()) {
        err << "kerf-diff: error: " << arg << " needs a command file\n";
        return std::nullopt;
      }
      options.command_file = args[i];
    } else if (arg == "-stat" || arg == "-status") {
      continue;  // exodiff needs it to set the exit status; kerf-diff always does
    } else if (arg == "-h" || arg == "-help" || arg == "--help") {
      options.help = true;
    } else if (arg.size() > 1 && arg[0] == '-') {
      err << "kerf-diff: error: unknown option " << arg << '\n';
      return std::nullopt;
    } else {
      options.files.push_back(arg);
    }
  }
  if (!options.help && options.files.size() != 2) {
    err << "kerf-diff: error: expected two Exodus files, got " << options.files.size() << '\n';
    return std::nullopt;
  }
  return options;
}

}  // namespace

int run_kerf_diff(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const std::optional<Options> options = parse_options(args, err);
  if (!options) {
    err << usage;
    return exit_status::error;
  }
  if (options->help) {
    out << usage;
    return exit_status::match;
  }
  try {
    const ComparisonSpec spec = options->command_file.empty()
                                    ? compare_everything()
                                    : parse_comp_file(options->command_file);
    const ExodusData file1 = read_exodus(options->files[0]);
    const ExodusData file2 = read_exodus(options->files[1]);
    const ComparisonResult result = compare(file1, file2, spec);
    print_report(out, {options->files[0], options->files[1], options->command_file}, result);
    return result.exit_code();
  } catch (const CompFileError& error) {
    err << "kerf-diff: error: bad command file: " << error.what() << '\n';
  } catch (const std::exception& error) {  // unreadable Exodus input, or out of memory
    err << "kerf-diff: error: " << error.what() << '\n';
  }
  return exit_status::error;
}

}  // namespace kerf::diff
