// kerf: the command line.
//   kerf DECK [--quiet] [--check] [--output-dir DIR] [--restart | --fresh]
//   kerf --help | --parameters NAME | --parameters-markdown | --version
// Exit codes: 0 success, 2 bad deck or unsupported feature, 3 run failure, 4 interrupted
// (SIGINT/SIGTERM: the current step is finished and written first).
#include "app/simulation.hpp"
#include "core/errors.hpp"
#include "core/interrupt.hpp"

#include <Tpetra_Core.hpp>

#include <cstdio>
#include <cstring>
#include <string>

namespace {

const char* kUsage =
    "usage: kerf DECK.xml|DECK.yaml [--quiet] [--check] [--output-dir DIR] [--restart | --fresh]\n"
    "       kerf --help | --parameters NAME | --parameters-markdown | --version\n"
    "  --quiet         no progress line or summary\n"
    "  --check         check the deck and mesh, write nothing\n"
    "  --output-dir D  write output files into D (default: the current directory)\n"
    "  --restart       resume from the newest checkpoint (written by the deck's Restart or an interruption)\n"
    "  --fresh         start over: remove the deck's checkpoints instead of resuming from them\n"
    "  --parameters N  print the parameter reference of component N (e.g. 'Elastic', 'Verlet')\n";

}  // namespace

int main(int argc, char** argv) {
  Tpetra::ScopeGuard tpetra(&argc, &argv);
  MPI_Comm comm = MPI_COMM_WORLD;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  auto say = [&](const std::string& s) {
    if (rank == 0) std::fputs(s.c_str(), stdout);
  };

  kerf::RunOptions options;
  std::string deck_file;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--help" || a == "-h") {
      say(std::string(kUsage) + "\n" + kerf::component_catalogue());
      return 0;
    } else if (a == "--parameters-markdown") {
      say(kerf::parameter_reference_markdown());
      return 0;
    } else if (a == "--version") {
      say(std::string("kerf ") + KERF_VERSION + "\n");
      return 0;
    } else if (a == "--parameters") {
      if (k + 1 >= argc) {
        say("kerf: --parameters needs a component name\n");
        return 2;
      }
      const std::string ref = kerf::component_reference(argv[++k]);
      if (ref.empty()) {
        say(std::string("kerf: no component named '") + argv[k] + "'\n" + kerf::component_catalogue());
        return 2;
      }
      say(ref);
      return 0;
    } else if (a == "--quiet" || a == "-q") {
      options.quiet = true;
    } else if (a == "--check") {
      options.check_only = true;
    } else if (a == "--restart") {
      options.restart = true;
    } else if (a == "--fresh") {
      options.fresh = true;
    } else if (a == "--output-dir") {
      if (k + 1 >= argc) {
        say("kerf: --output-dir needs a folder\n");
        return 2;
      }
      options.output_dir = argv[++k];
    } else if (!a.empty() && a[0] == '-') {
      say("kerf: unknown option '" + a + "'\n" + kUsage);
      return 2;
    } else if (deck_file.empty()) {
      deck_file = a;
    } else {
      say("kerf: more than one deck given\n" + std::string(kUsage));
      return 2;
    }
  }
  if (deck_file.empty()) {
    say(kUsage);
    return 2;
  }
  if (options.restart && options.fresh) {
    say("kerf: --restart and --fresh exclude each other\n");
    return 2;
  }

  try {
    kerf::Simulation sim(kerf::read_deck(deck_file), options, comm);
    sim.setup();
    if (options.check_only) {
      say("kerf: " + deck_file + " is valid\n");
      return 0;
    }
    kerf::install_interrupt_handlers();
    sim.run();
  } catch (const kerf::Interrupted& e) {
    if (rank == 0)
      std::fprintf(stderr, "kerf: %s.\nkerf: resume with: kerf %s --restart%s\n", e.what(), deck_file.c_str(),
                   options.output_dir.empty() ? "" : (" --output-dir " + options.output_dir).c_str());
    return 4;
  } catch (const kerf::DeckError& e) {
    if (rank == 0) std::fprintf(stderr, "kerf: error in %s: %s\n", deck_file.c_str(), e.what());
    return 2;
  } catch (const kerf::RunError& e) {
    if (rank == 0) std::fprintf(stderr, "kerf: run stopped: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kerf: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
