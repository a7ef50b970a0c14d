#pragma once
// The linearized system of the implicit solvers: the stiffness K = -d(V f)/du over the owned DOFs
// from the materials' analytic tangents, prescribed DOFs' rows and columns replaced by the
// identity, solved by a Belos Krylov method. Three forms: matrix-free (K applied in O(bonds) per
// product, a 3 x 3 block-Jacobi preconditioner from the diagonal blocks, or MueLu built on a
// bond-spring matrix scaled by those blocks), finite-difference
// (K w = -V (f(y + eps w) - f(y)) / eps, one force evaluation per product, for materials without
// an analytic tangent), or assembled (a Tpetra CrsMatrix with the peridynamic sparsity,
// O(neighbors^2) entries per point for state-based materials, Ifpack2 preconditioners, or
// Stratimikos: Belos with Ifpack2 or MueLu, stratimikos_solve.hpp). Trilinos stays inside
// implicit_system.cpp and stratimikos_solve.cpp (a parameter list is only named here).
#include "solvers/scene.hpp"

#include <memory>
#include <string>

namespace Teuchos {
class ParameterList;
}

namespace kerf {

struct LinearSolverOptions {
  bool matrix_free = true;               // false: assemble a CrsMatrix
  bool finite_difference = false;        // matrix-free by force differences (any material)
  std::string method = "CG";             // Belos: "CG" (K is symmetric positive definite) or "GMRES"
  std::string preconditioner = "Jacobi";  // "Jacobi" (3 x 3 blocks matrix-free, Ifpack2's point Jacobi
                                         // assembled), "RILUK" (ILU(0), assembled only), "MueLu"
                                         // (matrix-free: on the bond springs; assembled: through
                                         // Stratimikos; not with finite differences), "Stratimikos"
                                         // (the `stratimikos` list decides, assembled only) or "None"
  std::shared_ptr<const Teuchos::ParameterList> stratimikos;  // with "Stratimikos": the list, in
                                                              // Stratimikos' names
  int max_iterations = 0;                // 0: the number of rows
  double tolerance = 1e-8;               // relative residual of the linear solve
};

struct LinearSolveResult {
  bool converged = false;
  int iterations = 0;
  std::string message;  // why the solver stopped, when it threw
};

// A deck's `Stratimikos` list (at deck path `path`) checked and returned in Stratimikos' own
// names: Kerf checks the names and choices it knows (did-you-mean), maps the Epetra packages of
// Peridigm's decks to their Tpetra successors (Linear Solver Type AztecOO -> Belos, Amesos ->
// Amesos2; Preconditioner Type Ifpack -> Ifpack2, ML -> MueLu), then has Stratimikos, Belos,
// Ifpack2 and MueLu build and run the solver once on a one-point probe, since they check their
// own options only then. Throws DeckError (NotSupported for an Epetra package's options list).
std::shared_ptr<const Teuchos::ParameterList> checked_stratimikos_list(const Teuchos::ParameterList& deck,
                                                                       const std::string& path);

class ImplicitSystem {
 public:
  // Builds the maps and the sparsity of the scene's bonds (every material must have a tangent).
  ImplicitSystem(Scene& scene, const LinearSolverOptions& options);
  ~ImplicitSystem();
  ImplicitSystem(const ImplicitSystem&) = delete;
  ImplicitSystem& operator=(const ImplicitSystem&) = delete;

  // K at the scene's current positions (damage as last evaluated). `prescribed`: 3 flags per owned
  // point. `diagonal` (optional, 3 per owned point): added to the free DOFs' diagonal (the mass
  // term of implicit dynamics).
  void assemble(Scene& scene, const char* prescribed, const double* diagonal = nullptr);
  // Solves K x = rhs (owned DOFs, field layout) to the relative residual `tolerance` (0: the
  // options' tolerance); x starts from zero.
  LinearSolveResult solve(const double* rhs, double* x, double tolerance = 0.0);

  // True when K's products are finite differences of the force: they move the scene's positions
  // and forces (asked for, or because a material has no analytic tangent).
  bool finite_difference() const;
  long long global_rows() const;
  long long global_nonzeros() const;
  // y = K x (owned DOFs).
  void apply(const double* x, double* y) const;
  // y = the inverse of K's 3 x 3 diagonal blocks applied to x (the matrix-free forms'
  // preconditioner, formed by every assemble()); false for the assembled form, which has none.
  bool precondition(const double* x, double* y) const;

  struct Impl;  // in implicit_system.cpp

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace kerf
