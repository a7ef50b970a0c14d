#pragma once
// Helpers shared by the unit tests: temporary folders, files, lazy MPI start-up, and running the
// `kerf` executable with the environment the test binary started with.
#include <Teuchos_ParameterList.hpp>

#include <string>
#include <vector>

namespace kerf_test {

// Starts MPI (and Kokkos) through Tpetra::ScopeGuard on first call; finalized at the end of main.
// Only tests that need MPI (the Simulation class) call it: starting MPI costs ~0.3 s per process.
void ensure_mpi();

// A fresh folder under the system temp folder, removed (with its contents) on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  // Names of the entries of the folder, sorted.
  std::vector<std::string> entries() const;

 private:
  std::string path_;
};

void write_file(const std::string& path, const std::string& text);
std::string read_file(const std::string& path);
bool file_exists(const std::string& path);

struct RunResult {
  int exit_code = -1;  // -1: did not exit normally
  std::string out, err;
};
// Runs the kerf executable with `args` in folder `cwd`, with the environment the test binary had
// at start-up (a singleton MPI start in this process adds variables a child must not inherit).
RunResult run_kerf(const std::vector<std::string>& args, const std::string& cwd);

// Replaces the first occurrence of `from` in `text` (which must occur) by `to`.
std::string replace_once(const std::string& text, const std::string& from, const std::string& to);

// Small valid decks: 4 x 1 x 1 PdQuickGrid (ids 1..4, x = 0.5 .. 3.5), one Elastic material,
// horizon 1.5, an initial velocity on "Left Node Set" (point 1), Verlet for 3 steps, one output
// "OUTNAME.e" with Displacement and Dilatation.
std::string valid_yaml_deck(const std::string& outname);
std::string valid_xml_deck(const std::string& outname);

// The parameters of a PdQuickGrid Discretization list: a box of nx x ny x nz cells.
inline Teuchos::ParameterList grid_params(double ox, double oy, double oz, double lx, double ly, double lz, int nx,
                                          int ny, int nz) {
  Teuchos::ParameterList p;
  p.set("Type", std::string("PdQuickGrid"));
  Teuchos::ParameterList& b = p.sublist("TensorProduct3DMeshGenerator");
  b.set("Type", std::string("PdQuickGrid"));
  b.set("X Origin", ox);
  b.set("Y Origin", oy);
  b.set("Z Origin", oz);
  b.set("X Length", lx);
  b.set("Y Length", ly);
  b.set("Z Length", lz);
  b.set("Number Points X", nx);
  b.set("Number Points Y", ny);
  b.set("Number Points Z", nz);
  return p;
}

}  // namespace kerf_test
