#include "solvers/nox_group.hpp"

#include <Teuchos_ParameterList.hpp>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <random>
#include <stdexcept>

namespace kerf {

// --- NoxVector ---

NoxVector::NoxVector(MPI_Comm comm, size_t n) : comm_(comm), v_(n, 0.0) {
  long long mine = static_cast<long long>(n), all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_LONG_LONG, MPI_SUM, comm);
  global_length_ = static_cast<NOX::size_type>(all);
}

double NoxVector::sum(double mine) const {
  double all = 0.0;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, comm_);
  return all;
}

namespace {
const NoxVector& as_kerf(const NOX::Abstract::Vector& v) { return dynamic_cast<const NoxVector&>(v); }
}  // namespace

NOX::Abstract::Vector& NoxVector::init(double gamma) {
  std::fill(v_.begin(), v_.end(), gamma);
  return *this;
}

// Uniform in [-1, 1]. Each rank draws its own entries: the seed is offset by the rank, so that
// the ranks' parts are not copies of one another.
NOX::Abstract::Vector& NoxVector::random(bool use_seed, int seed) {
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  std::mt19937 gen(static_cast<unsigned>(use_seed ? seed : 1) + 7919u * static_cast<unsigned>(rank));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double& x : v_) x = u(gen);
  return *this;
}

NOX::Abstract::Vector& NoxVector::abs(const NOX::Abstract::Vector& y) {
  const auto& a = as_kerf(y).v_;
  for (size_t k = 0; k < v_.size(); ++k) v_[k] = std::abs(a[k]);
  return *this;
}

NOX::Abstract::Vector& NoxVector::operator=(const NOX::Abstract::Vector& y) {
  v_ = as_kerf(y).v_;
  return *this;
}

NOX::Abstract::Vector& NoxVector::reciprocal(const NOX::Abstract::Vector& y) {
  const auto& a = as_kerf(y).v_;
  for (size_t k = 0; k < v_.size(); ++k) v_[k] = 1.0 / a[k];
  return *this;
}

NOX::Abstract::Vector& NoxVector::scale(double gamma) {
  for (double& x : v_) x *= gamma;
  return *this;
}

NOX::Abstract::Vector& NoxVector::scale(const NOX::Abstract::Vector& a) {
  const auto& w = as_kerf(a).v_;
  for (size_t k = 0; k < v_.size(); ++k) v_[k] *= w[k];
  return *this;
}

NOX::Abstract::Vector& NoxVector::update(double alpha, const NOX::Abstract::Vector& a, double gamma) {
  const auto& p = as_kerf(a).v_;
  for (size_t k = 0; k < v_.size(); ++k) v_[k] = alpha * p[k] + gamma * v_[k];
  return *this;
}

NOX::Abstract::Vector& NoxVector::update(double alpha, const NOX::Abstract::Vector& a, double beta,
                                         const NOX::Abstract::Vector& b, double gamma) {
  const auto& p = as_kerf(a).v_;
  const auto& q = as_kerf(b).v_;
  for (size_t k = 0; k < v_.size(); ++k) v_[k] = alpha * p[k] + beta * q[k] + gamma * v_[k];
  return *this;
}

Teuchos::RCP<NOX::Abstract::Vector> NoxVector::clone(NOX::CopyType type) const {
  Teuchos::RCP<NoxVector> c(new NoxVector(comm_, v_.size(), global_length_));
  if (type == NOX::DeepCopy) c->v_ = v_;
  return c;
}

double NoxVector::norm(NOX::Abstract::Vector::NormType type) const {
  if (type == NOX::Abstract::Vector::MaxNorm) {
    double mine = 0.0, all = 0.0;
    for (double x : v_) mine = std::max(mine, std::abs(x));
    if (std::any_of(v_.begin(), v_.end(), [](double x) { return std::isnan(x); })) mine = NAN;  // max() drops NaN
    MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_MAX, comm_);
    return all;
  }
  double mine = 0.0;
  if (type == NOX::Abstract::Vector::OneNorm) {
    for (double x : v_) mine += std::abs(x);
    return sum(mine);
  }
  for (double x : v_) mine += x * x;
  return std::sqrt(sum(mine));
}

double NoxVector::norm(const NOX::Abstract::Vector& weights) const {
  const auto& w = as_kerf(weights).v_;
  double mine = 0.0;
  for (size_t k = 0; k < v_.size(); ++k) mine += w[k] * v_[k] * v_[k];
  return std::sqrt(sum(mine));
}

double NoxVector::innerProduct(const NOX::Abstract::Vector& y) const {
  const auto& a = as_kerf(y).v_;
  double mine = 0.0;
  for (size_t k = 0; k < v_.size(); ++k) mine += v_[k] * a[k];
  return sum(mine);
}

void NoxVector::print(std::ostream& stream) const {
  for (double x : v_) stream << x << ' ';
  stream << '\n';
}

// --- NoxGroup ---

const NoxVector& NoxGroup::cast(const NOX::Abstract::Vector& v) { return as_kerf(v); }
NoxVector& NoxGroup::cast(NOX::Abstract::Vector& v) { return dynamic_cast<NoxVector&>(v); }

NoxGroup::NoxGroup(NoxSystem& system, const std::vector<double>& x0) : shared_(new Shared{&system}) {
  x_ = Teuchos::rcp(new NoxVector(system.comm(), static_cast<size_t>(system.size())));
  if (x0.size() != x_->values().size()) throw std::logic_error("NoxGroup: x0 does not match the system's size");
  x_->values() = x0;
  f_ = Teuchos::rcp_dynamic_cast<NoxVector>(x_->clone(NOX::ShapeCopy));
  gradient_ = Teuchos::rcp_dynamic_cast<NoxVector>(x_->clone(NOX::ShapeCopy));
  newton_ = Teuchos::rcp_dynamic_cast<NoxVector>(x_->clone(NOX::ShapeCopy));
  moved();
}

NoxGroup::NoxGroup(const NoxGroup& source, NOX::CopyType type)
    : shared_(source.shared_),
      x_(Teuchos::rcp_dynamic_cast<NoxVector>(source.x_->clone(type))),
      f_(Teuchos::rcp_dynamic_cast<NoxVector>(source.f_->clone(type))),
      gradient_(Teuchos::rcp_dynamic_cast<NoxVector>(source.gradient_->clone(type))),
      newton_(Teuchos::rcp_dynamic_cast<NoxVector>(source.newton_->clone(type))) {
  if (type == NOX::DeepCopy) {
    id_ = source.id_;
    norm_f_ = source.norm_f_;
    valid_f_ = source.valid_f_;
    valid_gradient_ = source.valid_gradient_;
    valid_newton_ = source.valid_newton_;
  } else {
    moved();  // a shape only: an x of its own, to be set
  }
}

Teuchos::RCP<NOX::Abstract::Group> NoxGroup::clone(NOX::CopyType type) const {
  return Teuchos::rcp(new NoxGroup(*this, type));
}

NOX::Abstract::Group& NoxGroup::operator=(const NOX::Abstract::Group& source) {
  const auto& g = dynamic_cast<const NoxGroup&>(source);
  if (&g == this) return *this;
  shared_ = g.shared_;
  x_->values() = g.x_->values();
  f_->values() = g.f_->values();
  gradient_->values() = g.gradient_->values();
  newton_->values() = g.newton_->values();
  id_ = g.id_;
  norm_f_ = g.norm_f_;
  valid_f_ = g.valid_f_;
  valid_gradient_ = g.valid_gradient_;
  valid_newton_ = g.valid_newton_;
  return *this;
}

void NoxGroup::moved() {
  id_ = ++shared_->next_id;
  valid_f_ = valid_gradient_ = valid_newton_ = false;
}

void NoxGroup::set_evaluated(const std::vector<double>& f, double norm) {
  f_->values() = f;
  norm_f_ = norm;
  valid_f_ = true;
  shared_->state_at = id_;
}

void NoxGroup::setX(const NOX::Abstract::Vector& y) {
  x_->values() = cast(y).values();
  moved();
}

void NoxGroup::computeX(const NOX::Abstract::Group& grp, const NOX::Abstract::Vector& d, double step) {
  x_->update(1.0, grp.getX(), step, d, 0.0);
  moved();
}

NOX::Abstract::Group::ReturnType NoxGroup::computeF() {
  if (valid_f_) return Ok;
  // A non-finite F is still "computed": NOX's FiniteValue test and line searches deal with it.
  norm_f_ = shared_->system->evaluate(x_->values().data(), f_->values().data());
  shared_->state_at = id_;
  valid_f_ = true;
  return Ok;
}

bool NoxGroup::isJacobian() const { return shared_->linearized_at == id_; }

void NoxGroup::make_state_current() const {
  if (shared_->state_at == id_) return;
  shared_->system->restore(x_->values().data());
  shared_->state_at = id_;
}

void NoxGroup::after_products() const {
  if (!shared_->system->products_keep_state()) shared_->state_at = -1;
}

NOX::Abstract::Group::ReturnType NoxGroup::computeJacobian() {
  if (isJacobian()) return Ok;
  computeF();  // J is taken at x's state
  make_state_current();
  shared_->system->linearize();
  shared_->linearized_at = id_;
  return Ok;
}

// NOX's gradient of (1/2) |F|^2, J^T F = J F.
NOX::Abstract::Group::ReturnType NoxGroup::computeGradient() {
  if (valid_gradient_) return Ok;
  if (!valid_f_ || !isJacobian()) return BadDependency;
  make_state_current();  // J's products may read the state it was taken at
  shared_->system->apply(f_->values().data(), gradient_->values().data());
  after_products();
  valid_gradient_ = true;
  return Ok;
}

// J s = -F to the "Tolerance" NOX passes (its forcing terms may change it), else the system's.
NOX::Abstract::Group::ReturnType NoxGroup::computeNewton(Teuchos::ParameterList& params) {
  if (valid_newton_) return Ok;
  if (!valid_f_ || !isJacobian()) return BadDependency;
  const double tolerance = params.isType<double>("Tolerance") ? params.get<double>("Tolerance") : 0.0;
  std::vector<double> rhs(f_->values());
  for (double& v : rhs) v = -v;
  make_state_current();  // J's products may read the state it was taken at
  const LinearSolveResult r = shared_->system->solve(rhs.data(), newton_->values().data(), tolerance);
  after_products();
  valid_newton_ = true;  // an unconverged solve is still a direction (NOX's "Rescue Bad Newton Solve")
  return r.converged ? Ok : NotConverged;
}

NOX::Abstract::Group::ReturnType NoxGroup::applyJacobian(const NOX::Abstract::Vector& input,
                                                         NOX::Abstract::Vector& result) const {
  if (!isJacobian()) return BadDependency;
  make_state_current();  // J's products may read the state it was taken at
  shared_->system->apply(cast(input).values().data(), cast(result).values().data());
  after_products();
  return Ok;
}

NOX::Abstract::Group::ReturnType NoxGroup::applyJacobianTranspose(const NOX::Abstract::Vector& input,
                                                                  NOX::Abstract::Vector& result) const {
  return applyJacobian(input, result);  // J is symmetric
}

NOX::Abstract::Group::ReturnType NoxGroup::applyJacobianInverse(Teuchos::ParameterList& params,
                                                                const NOX::Abstract::Vector& input,
                                                                NOX::Abstract::Vector& result) const {
  if (!isJacobian()) return BadDependency;
  const double tolerance = params.isType<double>("Tolerance") ? params.get<double>("Tolerance") : 0.0;
  make_state_current();  // J's products may read the state it was taken at
  const LinearSolveResult r =
      shared_->system->solve(cast(input).values().data(), cast(result).values().data(), tolerance);
  after_products();
  return r.converged ? Ok : NotConverged;
}

// M^-1 from J's preconditioner (M is symmetric too, so the transpose is the same).
NOX::Abstract::Group::ReturnType NoxGroup::applyRightPreconditioning(bool use_transpose, Teuchos::ParameterList& params,
                                                                     const NOX::Abstract::Vector& input,
                                                                     NOX::Abstract::Vector& result) const {
  if (!isJacobian()) return BadDependency;
  return shared_->system->precondition(cast(input).values().data(), cast(result).values().data()) ? Ok : NotDefined;
}

}  // namespace kerf
