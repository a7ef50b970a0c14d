// NoxVector and NoxGroup (src/solvers/nox_group.hpp) under NOX itself, on a small nonlinear
// problem with a known answer: F(x) = A x + c x^3 - b, the gradient of a convex energy (A is
// SPD, c > 0), so J = A + 3c diag(x^2) is symmetric positive definite like Kerf's stiffness.
// Every NOX solver and direction Kerf offers must reach the same x; the group's Newton step must
// be the direct solve's; and the group must bring the system's state back to a Jacobian's point
// before using it (as the scene's must be for the PMB tangent), which the test system checks.
#include "solvers/nox_group.hpp"
#include "test_support.hpp"

#include <Eigen/Dense>
#include <NOX_Solver_Factory.H>
#include <NOX_Solver_Generic.H>
#include <NOX_StatusTest_Combo.H>
#include <NOX_StatusTest_MaxIters.H>
#include <NOX_StatusTest_NormF.H>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

using kerf::LinearSolveResult;
using kerf::NoxGroup;
using kerf::NoxSystem;
using kerf::NoxVector;

constexpr int kN = 12;
constexpr double kCubic = 4.0;

Eigen::MatrixXd stiffness() {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(kN, kN);
  for (int i = 0; i < kN; ++i) {
    a(i, i) = 2.0 + 0.1 * i;
    if (i + 1 < kN) a(i, i + 1) = a(i + 1, i) = -1.0;
  }
  return a;
}

Eigen::VectorXd load() {
  Eigen::VectorXd b(kN);
  for (int i = 0; i < kN; ++i) b(i) = 1.0 + 0.5 * std::sin(1.0 + i);
  return b;
}

// The system with one state, like the scene: F and J are taken at the state, and J's products
// read it again (as the PMB tangent reads positions), so a product away from J's point is an
// error the test counts.
class Cubic : public NoxSystem {
 public:
  MPI_Comm comm() const override { return MPI_COMM_WORLD; }
  int size() const override { return kN; }
  double evaluate(const double* x, double* f) override {
    state_ = Eigen::Map<const Eigen::VectorXd>(x, kN);
    ++evaluations;
    const Eigen::VectorXd r = residual(state_);
    Eigen::Map<Eigen::VectorXd>(f, kN) = r;
    return r.norm();
  }
  void restore(const double* x) override {
    state_ = Eigen::Map<const Eigen::VectorXd>(x, kN);
    ++restores;
  }
  void linearize() override {
    at_ = state_;
    j_ = jacobian(at_);
  }
  LinearSolveResult solve(const double* rhs, double* x, double) override {
    check_state();
    Eigen::Map<Eigen::VectorXd>(x, kN) = j_.ldlt().solve(Eigen::Map<const Eigen::VectorXd>(rhs, kN));
    ++solves;
    return {true, 1, ""};
  }
  void apply(const double* x, double* y) override {
    check_state();
    Eigen::Map<Eigen::VectorXd>(y, kN) = j_ * Eigen::Map<const Eigen::VectorXd>(x, kN);
  }
  bool precondition(const double* x, double* y) override {
    for (int i = 0; i < kN; ++i) y[i] = x[i] / j_(i, i);
    return true;
  }

  static Eigen::VectorXd residual(const Eigen::VectorXd& x) {
    return stiffness() * x + kCubic * x.array().cube().matrix() - load();
  }
  static Eigen::MatrixXd jacobian(const Eigen::VectorXd& x) {
    Eigen::MatrixXd j = stiffness();
    for (int i = 0; i < kN; ++i) j(i, i) += 3.0 * kCubic * x(i) * x(i);
    return j;
  }

  int evaluations = 0, restores = 0, solves = 0, off_point_products = 0;

 private:
  void check_state() {
    if ((state_ - at_).norm() != 0.0) ++off_point_products;
  }
  Eigen::VectorXd state_ = Eigen::VectorXd::Zero(kN), at_ = Eigen::VectorXd::Zero(kN);
  Eigen::MatrixXd j_;
};

// The answer, by plain Newton to round-off.
Eigen::VectorXd reference() {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(kN);
  for (int k = 0; k < 50; ++k) x -= Cubic::jacobian(x).ldlt().solve(Cubic::residual(x));
  return x;
}

struct Solved {
  bool converged = false;
  int iterations = 0;
  Eigen::VectorXd x;
  Cubic system;
};

// NOX with Kerf's status tests (|F| < 1e-10, the iteration limit) on `params` from x = 0.
void solve(Teuchos::ParameterList params, Solved& out, int max_iterations = 200) {
  auto group = Teuchos::rcp(new NoxGroup(out.system, std::vector<double>(kN, 0.0)));
  auto tests = Teuchos::rcp(new NOX::StatusTest::Combo(NOX::StatusTest::Combo::OR));
  tests->addStatusTest(Teuchos::rcp(new NOX::StatusTest::NormF(1e-10, NOX::StatusTest::NormF::Unscaled)));
  tests->addStatusTest(Teuchos::rcp(new NOX::StatusTest::MaxIters(max_iterations)));
  params.sublist("Printing").set("Output Information", 0);
  auto solver = NOX::Solver::buildSolver(group, tests, Teuchos::rcp(new Teuchos::ParameterList(params)));
  out.converged = solver->solve() == NOX::StatusTest::Converged;
  out.iterations = solver->getNumIterations();
  const auto& solution = dynamic_cast<const NoxGroup&>(solver->getSolutionGroup());
  out.x = Eigen::Map<const Eigen::VectorXd>(solution.x().data(), kN);
}

Teuchos::ParameterList method(const std::string& solver, const std::string& direction, const std::string& line_search) {
  Teuchos::ParameterList p;
  p.set("Nonlinear Solver", solver);
  p.sublist("Direction").set("Method", direction);
  p.sublist("Line Search").set("Method", line_search);
  return p;
}

TEST(NoxVector, ReducedNormsInnerProductsAndUpdates) {
  kerf_test::ensure_mpi();
  NoxVector a(MPI_COMM_WORLD, 3);
  a.values() = {3.0, -4.0, 12.0};
  EXPECT_EQ(a.length(), 3);
  EXPECT_DOUBLE_EQ(a.norm(), 13.0);
  EXPECT_DOUBLE_EQ(a.norm(NOX::Abstract::Vector::OneNorm), 19.0);
  EXPECT_DOUBLE_EQ(a.norm(NOX::Abstract::Vector::MaxNorm), 12.0);
  auto b = a.clone(NOX::ShapeCopy);
  b->init(2.0);
  EXPECT_DOUBLE_EQ(a.innerProduct(*b), 22.0);
  EXPECT_DOUBLE_EQ(a.norm(*b), std::sqrt(2.0 * 169.0));
  b->update(1.0, a, -1.0, a, 0.5);  // a - a + b/2
  EXPECT_DOUBLE_EQ(b->norm(NOX::Abstract::Vector::MaxNorm), 1.0);
  auto& v = dynamic_cast<NoxVector&>(*b).values();
  b->abs(a).scale(a);  // |a| a
  EXPECT_DOUBLE_EQ(v[1], -16.0);
  b->reciprocal(a);
  EXPECT_DOUBLE_EQ(v[1], -0.25);
  b->random(true, 3);
  auto c = a.clone();
  c->random(true, 3);
  EXPECT_DOUBLE_EQ(b->innerProduct(*c), c->innerProduct(*c));  // the same seed, the same draw
  EXPECT_LE(c->norm(NOX::Abstract::Vector::MaxNorm), 1.0);
}

// The group's Newton step is J^-1 (-F) at its x, and its gradient J F.
TEST(NoxGroup, NewtonStepAndGradientAgainstADirectSolve) {
  kerf_test::ensure_mpi();
  Cubic system;
  std::vector<double> x0(kN);
  for (int i = 0; i < kN; ++i) x0[i] = 0.1 * i - 0.3;
  NoxGroup g(system, x0);
  Teuchos::ParameterList linear;
  EXPECT_EQ(g.computeNewton(linear), NOX::Abstract::Group::BadDependency);  // no F, no J yet
  ASSERT_EQ(g.computeF(), NOX::Abstract::Group::Ok);
  ASSERT_EQ(g.computeJacobian(), NOX::Abstract::Group::Ok);
  ASSERT_EQ(g.computeNewton(linear), NOX::Abstract::Group::Ok);
  ASSERT_EQ(g.computeGradient(), NOX::Abstract::Group::Ok);
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(x0.data(), kN);
  const Eigen::VectorXd newton = -Cubic::jacobian(x).lu().solve(Cubic::residual(x));
  const Eigen::VectorXd gradient = Cubic::jacobian(x) * Cubic::residual(x);
  const auto& n = dynamic_cast<const NoxVector&>(g.getNewton()).values();
  const auto& grad = dynamic_cast<const NoxVector&>(g.getGradient()).values();
  for (int i = 0; i < kN; ++i) {
    EXPECT_NEAR(n[i], newton(i), 1e-12 * newton.norm());
    EXPECT_NEAR(grad[i], gradient(i), 1e-12 * gradient.norm());
  }
  EXPECT_DOUBLE_EQ(g.getNormF(), Cubic::residual(x).norm());
}

// NOX's shared-Jacobian semantics: copies of a group own its J; a group at a new x does not; a J
// applied after another group moved the state is applied at its own point (the state restored).
TEST(NoxGroup, CopiesShareTheJacobianAndItsPointIsRestored) {
  kerf_test::ensure_mpi();
  Cubic system;
  NoxGroup g(system, std::vector<double>(kN, 0.2));
  g.computeJacobian();  // computes F first: J is taken at x's state
  EXPECT_EQ(system.evaluations, 1);
  auto copy = g.clone(NOX::DeepCopy);
  EXPECT_TRUE(copy->isF());
  EXPECT_TRUE(copy->isJacobian());
  auto moved = g.clone(NOX::DeepCopy);
  NoxVector d(MPI_COMM_WORLD, kN);
  d.init(0.01);
  moved->computeX(g, d, 1.0);
  EXPECT_FALSE(moved->isF());
  EXPECT_FALSE(moved->isJacobian());
  moved->computeF();  // the state is now moved's
  NoxVector out(MPI_COMM_WORLD, kN);
  ASSERT_EQ(g.applyJacobian(d, out), NOX::Abstract::Group::Ok);
  EXPECT_EQ(system.restores, 1);
  EXPECT_EQ(system.off_point_products, 0);
  ASSERT_EQ(copy->applyJacobianTranspose(d, out), NOX::Abstract::Group::Ok);  // the same point: no restore
  EXPECT_EQ(system.restores, 1);
  moved->computeJacobian();  // J is moved's now
  EXPECT_FALSE(g.isJacobian());
  EXPECT_EQ(g.applyJacobian(d, out), NOX::Abstract::Group::BadDependency);
  *copy = *moved;
  EXPECT_TRUE(copy->isJacobian());
  EXPECT_EQ(system.off_point_products, 0);
}

// Each solver, direction and line search Kerf offers, through the group, to the same answer.
TEST(NoxGroup, EveryOfferedNoxMethodReachesTheSameAnswer) {
  kerf_test::ensure_mpi();
  const Eigen::VectorXd want = reference();
  ASSERT_LT(Cubic::residual(want).norm(), 1e-13);
  struct Case {
    const char* name;
    Teuchos::ParameterList params;
  };
  std::vector<Case> cases = {
      {"line search, Newton, full step", method("Line Search Based", "Newton", "Full Step")},
      {"line search, Newton, backtrack", method("Line Search Based", "Newton", "Backtrack")},
      {"line search, Newton, polynomial", method("Line Search Based", "Newton", "Polynomial")},
      {"line search, Newton, More'-Thuente", method("Line Search Based", "Newton", "More'-Thuente")},
      {"trust region", method("Trust Region Based", "Newton", "Full Step")},
      {"inexact trust region", method("Inexact Trust Region Based", "Newton", "Full Step")},
      {"nonlinear CG", method("Line Search Based", "NonlinearCG", "NonlinearCG")},
      {"preconditioned nonlinear CG", method("Line Search Based", "NonlinearCG", "NonlinearCG")},
      {"steepest descent", method("Line Search Based", "Steepest Descent", "Polynomial")},
  };
  // Small trust regions, so that Cauchy and dogleg steps are taken, not only Newton's.
  for (int k : {4, 5})
    for (const char* name : {"Initial Trust Region Radius", "Maximum Trust Region Radius"})
      cases[k].params.sublist("Trust Region").set(name, std::string(name).front() == 'I' ? 0.05 : 0.1);
  cases[6].params.sublist("Direction").sublist("Nonlinear CG").set("Restart Frequency", 1000);
  cases[7].params.sublist("Direction").sublist("Nonlinear CG").set("Precondition", "On");
  cases[7].params.sublist("Direction").sublist("Nonlinear CG").set("Orthogonalize", "Polak-Ribiere");
  cases[8].params.sublist("Direction").sublist("Steepest Descent").set("Scaling Type", "Quadratic Model Min");
  for (auto& c : cases) {
    Solved s;
    solve(c.params, s, 2000);
    ASSERT_TRUE(s.converged) << c.name << ": " << s.iterations << " iterations";
    EXPECT_LT((s.x - want).norm(), 1e-9 * want.norm()) << c.name;
    EXPECT_EQ(s.system.off_point_products, 0) << c.name;
    if (std::string(c.name).find("trust") != std::string::npos) {
      EXPECT_GT(s.iterations, 3) << c.name << ": only Newton steps";
      // The ratio of actual to predicted reduction applies the old x's J after the trial moved
      // the state: the group restored it first (about twice per iteration).
      EXPECT_GT(s.system.restores, s.iterations) << c.name;
    }
  }
}

}  // namespace
