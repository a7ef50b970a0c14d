#include "solvers/stratimikos_solve.hpp"

#include "core/errors.hpp"
#include "core/param_spec.hpp"
#include "solvers/implicit_support.hpp"

#include <MueLu_CreateTpetraPreconditioner.hpp>
#include <Stratimikos_DefaultLinearSolverBuilder.hpp>
#include <Stratimikos_MueLuHelpers.hpp>
#include <Teuchos_AbstractFactoryStd.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Thyra_Ifpack2PreconditionerFactory.hpp>
#include <Thyra_LinearOpWithSolveFactoryHelpers.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <mpi.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <sstream>
#include <vector>

namespace kerf {

namespace {

using Matrix = StratimikosSolver::Matrix;
using MV = StratimikosSolver::MV;
using Map = Tpetra::Map<int, long long>;
using TpetraOp = Tpetra::Operator<double, int, long long>;

// The builder knows Belos and Amesos2 itself; Ifpack2 and MueLu need registering (TOOLCHAIN.md).
void register_tpetra_preconditioners(Stratimikos::DefaultLinearSolverBuilder& builder) {
  builder.setPreconditioningStrategyFactory(
      Teuchos::abstractFactoryStd<Thyra::PreconditionerFactoryBase<double>, Thyra::Ifpack2PreconditionerFactory<Matrix>>(),
      "Ifpack2");
  Stratimikos::enableMueLu<int, long long>(builder);
}

Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>> make_factory(const Teuchos::ParameterList& list) {
  Stratimikos::DefaultLinearSolverBuilder builder;
  register_tpetra_preconditioners(builder);
  builder.setParameterList(Teuchos::rcp(new Teuchos::ParameterList(list)));
  return builder.createLinearSolveStrategy("");
}

// One level of `list` against `valid` (names, types, values), then each sublist `valid` has.
// Stratimikos turns recursive validation off below its packages' lists, and Belos takes unknown
// names in a solver's list silently, so Kerf descends itself; not into MueLu's list (MueLu checks
// its own, in the probe solve) nor Ifpack2 Settings (the valid list shows one Prec Type's).
void validate_levels(const Teuchos::ParameterList& list, const Teuchos::ParameterList& valid) {
  list.validateParameters(valid, 0);
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string& n = list.name(it);
    if (!list.isSublist(n) || n == "MueLu" || n == "Ifpack2 Settings" || !valid.isSublist(n)) continue;
    validate_levels(list.sublist(n), valid.sublist(n));
  }
}

void validate_names(const Teuchos::ParameterList& list) {
  Stratimikos::DefaultLinearSolverBuilder builder;
  register_tpetra_preconditioners(builder);
  validate_levels(list, *builder.getValidParameters());
}

// Peridigm's decks name Epetra packages, which cannot take Kerf's Tpetra matrix: each maps to
// the Tpetra package that replaced it.
const std::map<std::string, std::string>& tpetra_successor() {
  static const std::map<std::string, std::string> m = {
      {"AztecOO", "Belos"}, {"Amesos", "Amesos2"}, {"Ifpack", "Ifpack2"}, {"ML", "MueLu"}};
  return m;
}

// The options lists of Epetra packages are theirs (AztecOO's "Forward Solve", ML's "ML Settings"):
// Kerf does not translate them, it says where the Tpetra package's options go.
void refuse_epetra_lists(const Teuchos::ParameterList& types, const std::string& path) {
  for (const auto& [epetra, tpetra] : tpetra_successor())
    if (types.isSublist(epetra))
      throw NotSupported(join_path(path, epetra), "(list)",
                         "Kerf's matrices are Tpetra's: " + epetra + " runs as " + tpetra + ", whose options go in '" +
                             join_path(path, tpetra) + "' (" + epetra + "'s options are not translated)");
}

// What a Trilinos exception says: its first paragraph that is not a source location or Teuchos'
// throw bookkeeping, whitespace collapsed; when it lists the valid values (Teuchos' validators
// do), a did-you-mean for the value it names first.
std::string explain(const std::string& text) {
  std::vector<std::string> paragraphs{""};
  std::istringstream is(text);
  for (std::string line; std::getline(is, line);) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) {
      if (!paragraphs.back().empty()) paragraphs.emplace_back();
      continue;
    }
    paragraphs.back() += (paragraphs.back().empty() ? "" : "\n") + line;
  }
  auto collapse = [](const std::string& p) {
    std::istringstream words(p);
    std::string w, out;
    while (words >> w) out += (out.empty() ? "" : " ") + w;
    return out;
  };
  auto quoted = [](const std::string& p) {
    std::vector<std::string> q;
    for (size_t a = p.find('"'); a != std::string::npos; a = p.find('"', a + 1)) {
      const size_t b = p.find('"', a + 1);
      if (b == std::string::npos) break;
      q.push_back(p.substr(a + 1, b - a - 1));
      a = b;
    }
    return q;
  };
  std::string said;
  for (const auto& p : paragraphs) {
    const std::string first = p.substr(0, p.find('\n'));
    const bool location = !first.empty() && first.back() == ':' && first.find('/') != std::string::npos;
    if (p.empty() || location || p.rfind("Throw number", 0) == 0 || p.rfind("Throw test", 0) == 0) continue;
    if (said.empty()) said = collapse(p);
    if (p.find("Did you mean") != std::string::npos) said = collapse(p);  // MueLu's own hint
  }
  const auto named = quoted(said);
  const size_t values = text.find("Valid values include:"), names = text.find("The valid parameters and types are:");
  if (values != std::string::npos && !named.empty()) {
    said += did_you_mean_hint(named.front(), quoted(text.substr(values)));
  } else if (names != std::string::npos && said.rfind("Error, the parameter {name=", 0) == 0 && !named.empty()) {
    // Teuchos lists the valid names one a line, as "NAME : type = value" or "NAME -> ".
    std::vector<std::string> valid;
    std::istringstream lines(text.substr(names));
    for (std::string line; std::getline(lines, line);) {
      const size_t begin = line.find_first_not_of(' ');
      const size_t end = std::min(line.find(" : "), line.find(" -> "));
      if (begin == std::string::npos || end == std::string::npos || end <= begin) continue;
      std::string name = line.substr(begin, end - begin);
      if (name.size() > 1 && name.front() == '"' && name.back() == '"') name = name.substr(1, name.size() - 2);
      valid.push_back(name);
    }
    said += did_you_mean_hint(named.front(), valid);
  }
  return said.empty() ? gist(text) : said.substr(0, 400);
}

// MueLu prints its table of valid names on stdout when it refuses one; the deck error says it.
struct QuietStdout {
  std::ostringstream sink;
  std::streambuf* saved = std::cout.rdbuf(sink.rdbuf());
  ~QuietStdout() { std::cout.rdbuf(saved); }
};

// A small SPD matrix on this rank alone, to build and run the deck's solver on.
void probe_solve(const Teuchos::ParameterList& list) {
  QuietStdout quiet;
  auto comm = Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_SELF));
  auto map = Teuchos::rcp(new Map(3, 0, comm));
  auto a = Teuchos::rcp(new Matrix(map, 3));
  for (long long r = 0; r < 3; ++r) {
    std::vector<long long> cols;
    std::vector<double> vals;
    for (long long c = std::max(0LL, r - 1); c <= std::min(2LL, r + 1); ++c) cols.push_back(c), vals.push_back(c == r ? 4.0 : -1.0);
    a->insertGlobalValues(r, Teuchos::ArrayView<const long long>(cols), Teuchos::ArrayView<const double>(vals));
  }
  a->fillComplete();
  MV b(map, 1), x(map, 1);
  b.putScalar(1.0);
  StratimikosSolver solver(list);
  solver.solve(a, b, x, 1e-8, 10);
}

// Kerf's deck check of a Stratimikos list: the top level, and the two lists of options lists.
ComponentSpec stratimikos_spec() {
  return ComponentSpec("Stratimikos", "the linear solves of the assembled tangent through Stratimikos")
      .optional_string("Linear Solver Type", "Belos", "Belos (Krylov) or Amesos2 (direct); AztecOO runs as Belos, Amesos as Amesos2",
                       {"Belos", "Amesos2", "AztecOO", "Amesos"})
      .optional_string("Preconditioner Type", "MueLu", "MueLu, Ifpack2 or None; ML runs as MueLu, Ifpack as Ifpack2",
                       {"MueLu", "Ifpack2", "None", "ML", "Ifpack"})
      .optional_bool("Enable Delayed Solver Construction", false, "Stratimikos'")
      .sublist("Linear Solver Types", "the solvers' options: Belos (Solver Type and Solver Types), Amesos2")
      .sublist("Preconditioner Types", "the preconditioners' options: MueLu (MueLu's own list), Ifpack2 (Prec Type, Overlap, Ifpack2 Settings)")
      .sublist("VerboseObject", "Stratimikos'");
}

}  // namespace

struct StratimikosSolver::Impl {
  Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>> factory;
  Teuchos::RCP<Thyra::LinearOpWithSolveBase<double>> solver;
  Teuchos::RCP<const Thyra::LinearOpBase<double>> op;
  const Matrix* wrapped = nullptr;  // the matrix `op` wraps
};

StratimikosSolver::StratimikosSolver(const Teuchos::ParameterList& list) : impl_(new Impl) {
  impl_->factory = make_factory(list);
}

StratimikosSolver::~StratimikosSolver() = default;

LinearSolveResult StratimikosSolver::solve(const Teuchos::RCP<const Matrix>& a, const MV& b, MV& x, double tolerance,
                                           int max_iterations) {
  Impl& m = *impl_;
  if (m.wrapped != a.get()) {
    m.op = Thyra::createConstLinearOp(Teuchos::rcp_implicit_cast<const TpetraOp>(a));
    m.wrapped = a.get();
    stale_ = true;
  }
  if (stale_) {
    // A preconditioner's setup can fail on one rank only: the ranks agree before the solve's
    // collectives.
    std::string failure;
    try {
      if (m.solver.is_null()) m.solver = m.factory->createOp();
      Thyra::initializeOp(*m.factory, m.op, m.solver.ptr());
    } catch (const std::exception& e) {
      failure = e.what();
    }
    int mine = failure.empty() ? 0 : 1, any = 0;
    MPI_Comm comm = *Teuchos::rcp_dynamic_cast<const Teuchos::MpiComm<int>>(a->getComm(), true)->getRawMpiComm();
    MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, comm);
    if (any) {
      m.solver = Teuchos::null;  // half set up: built anew next time
      throw std::runtime_error(failure.empty() ? "the preconditioner failed on another rank" : failure);
    }
    stale_ = false;
  }
  auto space = m.op->range();
  auto tb = Thyra::createConstMultiVector<double>(Teuchos::rcpFromRef(b), space);
  auto tx = Thyra::createMultiVector<double>(Teuchos::rcpFromRef(x), space);
  Thyra::SolveCriteria<double> criteria;
  criteria.solveMeasureType = Thyra::SolveMeasureType(Thyra::SOLVE_MEASURE_NORM_RESIDUAL, Thyra::SOLVE_MEASURE_NORM_RHS);
  criteria.requestedTol = tolerance;
  criteria.extraParameters = Teuchos::parameterList();
  criteria.extraParameters->set("Maximum Iterations", max_iterations);
  const Thyra::SolveStatus<double> status = m.solver->solve(Thyra::NOTRANS, *tb, tx.ptr(), Teuchos::ptrFromRef(criteria));
  LinearSolveResult result;
  result.converged = status.solveStatus == Thyra::SOLVE_STATUS_CONVERGED;
  // A direct solver (Amesos2) reports no iterations: it counts as one.
  result.iterations = 1;
  if (!status.extraParameters.is_null() && status.extraParameters->isType<int>("Iteration Count"))
    result.iterations = status.extraParameters->get<int>("Iteration Count");
  if (!result.converged) result.message = gist(status.message);
  return result;
}

Teuchos::ParameterList stratimikos_muelu_list(const std::string& method, long long rows) {
  Teuchos::ParameterList list;
  list.set("Linear Solver Type", "Belos");
  list.set("Preconditioner Type", "MueLu");
  Teuchos::ParameterList& belos = list.sublist("Linear Solver Types").sublist("Belos");
  const std::string type = method == "GMRES" ? "Pseudo Block GMRES" : "Pseudo Block CG";
  belos.set("Solver Type", type);
  if (method == "GMRES")
    belos.sublist("Solver Types").sublist(type).set("Num Blocks", static_cast<int>(std::min<long long>(rows, 300)));
  Teuchos::ParameterList& muelu = list.sublist("Preconditioner Types").sublist("MueLu");
  muelu.set("verbosity", "none");
  muelu.set("number of equations", 3);  // a point's 3 DOFs aggregate together (rigid translations)
  // MueLu's default coarse solver, Amesos2's KLU2, made the preconditioner unusable for CG on
  // several ranks (Trilinos 13.2: 1920 CG iterations without converging on PrecrackedPlate on 2
  // ranks; Amesos2 alone gave wrong solutions there): the coarse level is relaxed instead, kept
  // small enough for that to be cheap and effective.
  muelu.set("coarse: type", "RELAXATION");
  muelu.set("coarse: max size", 500);
  return list;
}

struct RigidBodyMultigrid::Impl {
  Teuchos::RCP<MueLu::TpetraOperator<double, int, long long, MV::node_type>> op;
};

RigidBodyMultigrid::RigidBodyMultigrid() : impl_(new Impl) {}
RigidBodyMultigrid::~RigidBodyMultigrid() = default;

Teuchos::RCP<TpetraOp> RigidBodyMultigrid::preconditioner() const { return impl_->op; }

void RigidBodyMultigrid::update(const Teuchos::RCP<Matrix>& a, const double* positions) {
  impl_->op = Teuchos::null;
  const auto map = a->getRowMap();
  const size_t n = map->getNodeNumElements();
  // The modes about the centroid of the points (better conditioned than about the origin).
  double local[4] = {0.0, 0.0, 0.0, static_cast<double>(n / 3)}, all[4];
  for (size_t k = 0; k < n; ++k) local[k % 3] += positions[k];
  MPI_Comm comm = *Teuchos::rcp_dynamic_cast<const Teuchos::MpiComm<int>>(map->getComm(), true)->getRawMpiComm();
  MPI_Allreduce(local, all, 4, MPI_DOUBLE, MPI_SUM, comm);
  double centre[3];
  for (int d = 0; d < 3; ++d) centre[d] = all[3] > 0.0 ? all[d] / all[3] : 0.0;
  auto modes = Teuchos::rcp(new MV(map, 6));
  for (int m = 0; m < 6; ++m) {
    auto v = modes->getDataNonConst(m);
    for (size_t i = 0; i < n / 3; ++i) {
      const double x[3] = {positions[3 * i] - centre[0], positions[3 * i + 1] - centre[1], positions[3 * i + 2] - centre[2]};
      for (int d = 0; d < 3; ++d) v[3 * i + d] = d == m ? 1.0 : 0.0;  // translations (m < 3)
      if (m >= 3) {
        // Rotation about axis m - 3: e_axis x (x - centre).
        const int axis = m - 3, p = (axis + 1) % 3, q = (axis + 2) % 3;
        v[3 * i + p] = -x[q];
        v[3 * i + q] = x[p];
      }
    }
  }
  Teuchos::ParameterList list;
  list.set("verbosity", "none");
  list.set("number of equations", 3);
  list.set("smoother: type", "CHEBYSHEV");
  // Degree 2 (MueLu's default is 1; degree 1 took 137 CG iterations on a 16^3 cube, degree 3 81
  // in the same time): on 97k points 152 iterations in 61 s, against degree 3's 131 in 66 s.
  list.sublist("smoother: params").set("chebyshev: degree", 2);
  list.set("coarse: type", "RELAXATION");  // stratimikos_muelu_list says why
  list.set("coarse: max size", 500);
  list.sublist("user data").set("Nullspace", modes);
  Teuchos::RCP<TpetraOp> op = a;
  impl_->op = MueLu::CreateTpetraPreconditioner<double, int, long long, MV::node_type>(op, list);
}

std::shared_ptr<const Teuchos::ParameterList> checked_stratimikos_list(const Teuchos::ParameterList& deck,
                                                                       const std::string& path) {
  Teuchos::ParameterList list = deck;
  stratimikos_spec().check(list, path);
  Teuchos::ParameterList& solvers = list.sublist("Linear Solver Types");
  Teuchos::ParameterList& preconditioners = list.sublist("Preconditioner Types");
  refuse_epetra_lists(solvers, join_path(path, "Linear Solver Types"));
  refuse_epetra_lists(preconditioners, join_path(path, "Preconditioner Types"));
  for (const char* name : {"Linear Solver Type", "Preconditioner Type"}) {
    const std::string given = get_string(list, name, path);
    const auto it = tpetra_successor().find(given);
    if (it != tpetra_successor().end()) list.set(name, it->second);
  }
  // MueLu prints its hierarchy on stdout unless told not to.
  if (get_string(list, "Preconditioner Type", path) == "MueLu" && !preconditioners.sublist("MueLu").isParameter("verbosity"))
    preconditioners.sublist("MueLu").set("verbosity", "none");
  try {
    validate_names(list);
    probe_solve(list);
  } catch (const std::exception& e) {
    throw DeckError(path, "Stratimikos does not accept this list: " + explain(e.what()));
  }
  return std::make_shared<const Teuchos::ParameterList>(list);
}

}  // namespace kerf
