#pragma once
// Linear solves of the assembled tangent through Stratimikos (Thyra's wrappers of the Tpetra
// matrix): Belos or Amesos2, preconditioned by Ifpack2 or MueLu, as a Stratimikos parameter list
// says. implicit_system.cpp is the one user; this file keeps Stratimikos, Thyra and MueLu (slow
// to compile) out of it. The deck's lists are checked by checked_stratimikos_list
// (implicit_system.hpp).
#include "solvers/implicit_system.hpp"

#include <Teuchos_ParameterList.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>

#include <memory>
#include <string>

namespace kerf {

class StratimikosSolver {
 public:
  using Matrix = Tpetra::CrsMatrix<double, int, long long>;
  using MV = Tpetra::MultiVector<double, int, long long>;

  // `list` in Stratimikos' own names (checked_stratimikos_list's or stratimikos_muelu_list's).
  explicit StratimikosSolver(const Teuchos::ParameterList& list);
  ~StratimikosSolver();

  // The matrix's values changed (a new assembly): the next solve rebuilds the preconditioner.
  void matrix_changed() { stale_ = true; }
  // A x = b to |b - A x|_2 <= tolerance |b|_2 in at most max_iterations (Kerf's figures replace
  // the list's Convergence Tolerance and Maximum Iterations, so that NOX's forcing terms apply).
  // A failure of the preconditioner's setup on any rank is thrown on every rank.
  LinearSolveResult solve(const Teuchos::RCP<const Matrix>& a, const MV& b, MV& x, double tolerance,
                          int max_iterations);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool stale_ = true;
};

// Kerf's list for `Kerf Preconditioner` = `MueLu`: Belos CG (`method` "CG") or GMRES, right
// preconditioned by MueLu's smoothed aggregation over 3 DOFs per point (coarse level relaxed, not
// factored: stratimikos_solve.cpp says why), MueLu silent.
Teuchos::ParameterList stratimikos_muelu_list(const std::string& method, long long rows);

// MueLu's smoothed-aggregation hierarchy of a matrix (3 DOFs per point, point by point in the
// row map's order) with the six rigid-body modes of the points as its near null space:
// translations alone, MueLu's default, leave rotations to the smoother and the iteration count
// grows with the number of points. Chebyshev smoothing (symmetric, for CG); the coarse level
// relaxed, as in stratimikos_muelu_list.
class RigidBodyMultigrid {
 public:
  RigidBodyMultigrid();
  ~RigidBodyMultigrid();
  // Builds the hierarchy anew on `a`'s current values, `positions` 3 per owned point. Throws
  // what MueLu throws.
  void update(const Teuchos::RCP<StratimikosSolver::Matrix>& a, const double* positions);
  Teuchos::RCP<Tpetra::Operator<double, int, long long>> preconditioner() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kerf
