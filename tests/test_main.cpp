// main() of kerf_unit_tests: GoogleTest, plus MPI/Kokkos started lazily (kerf_test::ensure_mpi)
// so that tests that do not touch MPI do not pay for its start-up, and the environment at start
// kept for child processes (see run_kerf).
#include "test_support.hpp"

#include <Tpetra_Core.hpp>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace kerf_test {

namespace {

int g_argc = 0;
char** g_argv = nullptr;
std::unique_ptr<Tpetra::ScopeGuard> g_tpetra;
std::vector<std::string> g_start_env;

}  // namespace

void ensure_mpi() {
  if (!g_tpetra) g_tpetra = std::make_unique<Tpetra::ScopeGuard>(&g_argc, &g_argv);
}

TempDir::TempDir() {
  std::string tmpl = (std::filesystem::temp_directory_path() / "kerf_test_XXXXXX").string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) throw std::runtime_error("mkdtemp failed");
  path_ = buf.data();
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::vector<std::string> TempDir::entries() const {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(path_)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << text;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool file_exists(const std::string& path) { return std::filesystem::exists(path); }

std::string replace_once(const std::string& text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("replace_once: '" + from + "' not in the text");
  return text.substr(0, at) + to + text.substr(at + from.size());
}

RunResult run_kerf(const std::vector<std::string>& args, const std::string& cwd) {
  TempDir logs;
  const std::string out_file = logs.file("stdout"), err_file = logs.file("stderr");
  std::vector<std::string> argv_s = {KERF_EXE};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<char*> envp;
  for (auto& e : g_start_env) envp.push_back(e.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  pid_t pid = 0;
  RunResult r;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    r.err = "posix_spawn failed: " + std::string(std::strerror(rc));
    return r;
  }
  int status = 0;
  waitpid(pid, &status, 0);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out_file);
  r.err = read_file(err_file);
  return r;
}

std::string valid_yaml_deck(const std::string& outname) {
  return R"(Peridigm:
  Discretization:
    Type: "PdQuickGrid"
    TensorProduct3DMeshGenerator:
      Type: "PdQuickGrid"
      X Origin: 0.0
      Y Origin: 0.0
      Z Origin: 0.0
      X Length: 4.0
      Y Length: 1.0
      Z Length: 1.0
      Number Points X: 4
      Number Points Y: 1
      Number Points Z: 1
  Materials:
    My Material:
      Material Model: "Elastic"
      Density: 7800.0
      Bulk Modulus: 130.0e9
      Shear Modulus: 78.0e9
  Blocks:
    My Group of Blocks:
      Block Names: "block_1"
      Material: "My Material"
      Horizon: 1.5
  Boundary Conditions:
    Left Node Set: "1"
    Left Velocity:
      Type: "Initial Velocity"
      Node Set: "Left Node Set"
      Coordinate: "x"
      Value: "-1.0"
  Solver:
    Initial Time: 0.0
    Final Time: 0.00003
    Verlet:
      Fixed dt: 0.00001
  Output:
    Output Filename: ")" +
         outname + R"("
    Output Frequency: 1
    Output Variables:
      Displacement: true
      Dilatation: true
)";
}

std::string valid_xml_deck(const std::string& outname) {
  return R"(<ParameterList>
  <ParameterList name="Discretization">
    <Parameter name="Type" type="string" value="PdQuickGrid"/>
    <ParameterList name="TensorProduct3DMeshGenerator">
      <Parameter name="Type" type="string" value="PdQuickGrid"/>
      <Parameter name="X Origin" type="double" value="0.0"/>
      <Parameter name="Y Origin" type="double" value="0.0"/>
      <Parameter name="Z Origin" type="double" value="0.0"/>
      <Parameter name="X Length" type="double" value="4.0"/>
      <Parameter name="Y Length" type="double" value="1.0"/>
      <Parameter name="Z Length" type="double" value="1.0"/>
      <Parameter name="Number Points X" type="int" value="4"/>
      <Parameter name="Number Points Y" type="int" value="1"/>
      <Parameter name="Number Points Z" type="int" value="1"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="My Material">
      <Parameter name="Material Model" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="7800.0"/>
      <Parameter name="Bulk Modulus" type="double" value="130.0e9"/>
      <Parameter name="Shear Modulus" type="double" value="78.0e9"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Blocks">
    <ParameterList name="My Group of Blocks">
      <Parameter name="Block Names" type="string" value="block_1"/>
      <Parameter name="Material" type="string" value="My Material"/>
      <Parameter name="Horizon" type="double" value="1.5"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <Parameter name="Left Node Set" type="string" value="1"/>
    <ParameterList name="Left Velocity">
      <Parameter name="Type" type="string" value="Initial Velocity"/>
      <Parameter name="Node Set" type="string" value="Left Node Set"/>
      <Parameter name="Coordinate" type="string" value="x"/>
      <Parameter name="Value" type="string" value="-1.0"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Solver">
    <Parameter name="Initial Time" type="double" value="0.0"/>
    <Parameter name="Final Time" type="double" value="0.00003"/>
    <ParameterList name="Verlet">
      <Parameter name="Fixed dt" type="double" value="0.00001"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Output Filename" type="string" value=")" +
         outname + R"("/>
    <Parameter name="Output Frequency" type="int" value="1"/>
    <ParameterList name="Output Variables">
      <Parameter name="Displacement" type="bool" value="true"/>
      <Parameter name="Dilatation" type="bool" value="true"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
)";
}

}  // namespace kerf_test

int main(int argc, char** argv) {
  for (char** e = environ; e && *e; ++e) kerf_test::g_start_env.emplace_back(*e);
  ::testing::InitGoogleTest(&argc, argv);
  kerf_test::g_argc = argc;
  kerf_test::g_argv = argv;
  const int rc = RUN_ALL_TESTS();
  kerf_test::g_tpetra.reset();
  return rc;
}
