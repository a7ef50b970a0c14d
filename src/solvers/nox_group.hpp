#pragma once
// Kerf's side of NOX's abstract interfaces: NoxVector, a NOX::Abstract::Vector over this rank's
// entries of a distributed vector (norms and inner products reduced over the communicator), and
// NoxGroup, a NOX::Abstract::Group over a NoxSystem (F, its symmetric Jacobian and the linear
// solves with it). NOX's solvers (line search and trust region based; Newton, nonlinear CG and
// steepest descent directions) drive the group; no Epetra anywhere.
#include "solvers/implicit_system.hpp"

#include <NOX_Abstract_Group.H>
#include <NOX_Abstract_Vector.H>
#include <mpi.h>

#include <memory>
#include <vector>

namespace kerf {

class NoxVector : public NOX::Abstract::Vector {
 public:
  // `n` entries on this rank, zero (collective: the global length is reduced once, here).
  NoxVector(MPI_Comm comm, size_t n);

  std::vector<double>& values() { return v_; }
  const std::vector<double>& values() const { return v_; }

  NOX::Abstract::Vector& init(double gamma) override;
  NOX::Abstract::Vector& random(bool use_seed = false, int seed = 1) override;
  NOX::Abstract::Vector& abs(const NOX::Abstract::Vector& y) override;
  NOX::Abstract::Vector& operator=(const NOX::Abstract::Vector& y) override;
  NOX::Abstract::Vector& reciprocal(const NOX::Abstract::Vector& y) override;
  NOX::Abstract::Vector& scale(double gamma) override;
  NOX::Abstract::Vector& scale(const NOX::Abstract::Vector& a) override;
  NOX::Abstract::Vector& update(double alpha, const NOX::Abstract::Vector& a, double gamma = 0.0) override;
  NOX::Abstract::Vector& update(double alpha, const NOX::Abstract::Vector& a, double beta,
                                const NOX::Abstract::Vector& b, double gamma = 0.0) override;
  Teuchos::RCP<NOX::Abstract::Vector> clone(NOX::CopyType type = NOX::DeepCopy) const override;
  double norm(NOX::Abstract::Vector::NormType type = NOX::Abstract::Vector::TwoNorm) const override;
  double norm(const NOX::Abstract::Vector& weights) const override;
  double innerProduct(const NOX::Abstract::Vector& y) const override;
  NOX::size_type length() const override { return global_length_; }
  void print(std::ostream& stream) const override;

 private:
  NoxVector(MPI_Comm comm, size_t n, NOX::size_type global_length)
      : comm_(comm), v_(n, 0.0), global_length_(global_length) {}
  double sum(double mine) const;

  MPI_Comm comm_;
  std::vector<double> v_;
  NOX::size_type global_length_;
};

// The system a NoxGroup solves: F(x) = 0 over this rank's entries of x, with a symmetric Jacobian
// J = dF/dx (NOX's J^T products are J products). The system has one state (for Kerf's load step:
// the scene's positions, forces and damage), which follows the last evaluate() or restore(); J is
// taken at a state and its products may read that state again (the PMB tangent reads positions),
// so NoxGroup brings the state back before applying a J whose point the state has since left.
class NoxSystem {
 public:
  virtual ~NoxSystem() = default;
  virtual MPI_Comm comm() const = 0;
  virtual int size() const = 0;  // entries on this rank
  // F(x); the state becomes x's. Returns |F|_2 over all ranks, infinite when F is not finite.
  virtual double evaluate(const double* x, double* f) = 0;
  // Back to the state of an x evaluated before (without damaging anything further).
  virtual void restore(const double* x) = 0;
  // J at the current state; solve, apply and precondition use it until the next linearize().
  virtual void linearize() = 0;
  // J x = rhs to the relative residual `tolerance` (0: the system's own), x from zero.
  virtual LinearSolveResult solve(const double* rhs, double* x, double tolerance) = 0;
  virtual void apply(const double* x, double* y) = 0;  // y = J x
  // y = M^-1 x with J's preconditioner M; false when the system has none to offer.
  virtual bool precondition(const double* x, double* y) { return false; }
  // False when J's products move the state (finite-difference products evaluate forces).
  virtual bool products_keep_state() const { return true; }
};

class NoxGroup : public NOX::Abstract::Group {
 public:
  // At x0, F not computed. Groups cloned from this one share `system` (which must outlive them).
  NoxGroup(NoxSystem& system, const std::vector<double>& x0);
  // F at x is `f`, with 2-norm `norm`, and the system's state is x's (evaluated by the caller).
  void set_evaluated(const std::vector<double>& f, double norm);
  // Brings the system's state to this group's x (F computed): after a solve, the solution's.
  void make_state_current() const;
  const std::vector<double>& x() const { return x_->values(); }

  NOX::Abstract::Group& operator=(const NOX::Abstract::Group& source) override;
  void setX(const NOX::Abstract::Vector& y) override;
  void computeX(const NOX::Abstract::Group& grp, const NOX::Abstract::Vector& d, double step) override;
  ReturnType computeF() override;
  ReturnType computeJacobian() override;
  ReturnType computeGradient() override;
  ReturnType computeNewton(Teuchos::ParameterList& params) override;
  ReturnType applyJacobian(const NOX::Abstract::Vector& input, NOX::Abstract::Vector& result) const override;
  ReturnType applyJacobianTranspose(const NOX::Abstract::Vector& input, NOX::Abstract::Vector& result) const override;
  ReturnType applyJacobianInverse(Teuchos::ParameterList& params, const NOX::Abstract::Vector& input,
                                  NOX::Abstract::Vector& result) const override;
  ReturnType applyRightPreconditioning(bool use_transpose, Teuchos::ParameterList& params,
                                       const NOX::Abstract::Vector& input, NOX::Abstract::Vector& result) const override;
  bool isF() const override { return valid_f_; }
  bool isJacobian() const override;
  bool isGradient() const override { return valid_gradient_; }
  bool isNewton() const override { return valid_newton_; }
  const NOX::Abstract::Vector& getX() const override { return *x_; }
  const NOX::Abstract::Vector& getF() const override { return *f_; }
  double getNormF() const override { return norm_f_; }
  const NOX::Abstract::Vector& getGradient() const override { return *gradient_; }
  const NOX::Abstract::Vector& getNewton() const override { return *newton_; }
  Teuchos::RCP<const NOX::Abstract::Vector> getXPtr() const override { return x_; }
  Teuchos::RCP<const NOX::Abstract::Vector> getFPtr() const override { return f_; }
  Teuchos::RCP<const NOX::Abstract::Vector> getGradientPtr() const override { return gradient_; }
  Teuchos::RCP<const NOX::Abstract::Vector> getNewtonPtr() const override { return newton_; }
  Teuchos::RCP<NOX::Abstract::Group> clone(NOX::CopyType type = NOX::DeepCopy) const override;

 private:
  // What all groups of one solve share: the system, and which x its state and J belong to. Each
  // new x gets a new id; copies of a group keep its id (they stand for the same x, so they own
  // the same J, as NOX's shared Jacobian would have it).
  struct Shared {
    NoxSystem* system;
    long next_id = 0;
    long state_at = -1;       // the id whose x the system's state is at; -1: none
    long linearized_at = -1;  // the id whose x J was taken at
  };
  NoxGroup(const NoxGroup& source, NOX::CopyType type);
  void moved();  // a new x: nothing computed at it yet
  void after_products() const;
  static const NoxVector& cast(const NOX::Abstract::Vector& v);
  static NoxVector& cast(NOX::Abstract::Vector& v);

  std::shared_ptr<Shared> shared_;
  Teuchos::RCP<NoxVector> x_, f_, gradient_, newton_;
  long id_ = 0;
  double norm_f_ = 0.0;
  bool valid_f_ = false, valid_gradient_ = false, valid_newton_ = false;
};

}  // namespace kerf
