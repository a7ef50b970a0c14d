// `Implicit`: Peridigm's implicit dynamics, Newmark-beta with Newton iterations per time step
// (Peridigm's executeImplicit). Per step from t_n to t_n + dt:
//   predictor  u~ = u_n + dt v_n + dt^2 (1 - 2 beta)/2 a_n,  v~ = v_n + dt (1 - gamma) a_n
//   then       a = (u - u~) / (beta dt^2),  v = v~ + gamma dt a
// and Newton on R = beta dt^2 (rho a - f - b) = 0 over the free DOFs (prescribed DOFs take their
// increment), converged when |R|_2 <= Absolute Tolerance (Peridigm's test). The Newton matrix is
// V rho / (beta dt^2) + K with the stiffness K = -d(V f)/du of implicit_system.hpp.
// Rate-form (correspondence) materials see the time step as a load step (Scene::rate_dt): their
// rate is the step's displacement increment over dt, v_rate = (u - u_n) / dt, the rate the
// trapezoidal rule (beta 1/4, gamma 1/2) integrates exactly, and the finite-difference tangent
// products perturb it consistently; the Newmark velocity is restored after each evaluation.
#include "core/errors.hpp"
#include "solvers/implicit_support.hpp"
#include "solvers/implicit_system.hpp"
#include "solvers/solver.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

namespace kerf {

namespace {

class Implicit : public Solver {
 public:
  static ComponentSpec spec() {
    return ComponentSpec("Implicit", "implicit Newmark-beta dynamics with Newton iterations (Peridigm's Implicit)")
        .optional_double("Fixed dt", 1.0, "s", "time step (Peridigm's default 1)", 0.0, true)
        .optional_double("Beta", 0.25, "", "Newmark beta", 0.0, true)
        .optional_double("Gamma", 0.5, "", "Newmark gamma", 0.0)
        .optional_double("Absolute Tolerance", 1e-6, "m", "convergence when |beta dt^2 (rho a - f - b)|_2 <= this", 0.0, true)
        .optional_int("Maximum Solver Iterations", 10, "Newton iterations per time step (Peridigm allows one more)", 0)
        .optional_string("Kerf Preconditioner", "Jacobi", "preconditioner of the CG solves: Jacobi, RILUK (assembled only) or None",
                         {"Jacobi", "RILUK", "None"})
        .optional_string("Kerf Tangent", "Matrix-Free",
                         "Matrix-Free: the analytic K applied in O(bonds) per product (3x3 block Jacobi; finite-difference products "
                         "when a material has no analytic tangent); Assembled: a CrsMatrix "
                         "(O(neighbors^2) entries per point for LPS); Finite Difference: one force evaluation per product (any material)",
                         {"Matrix-Free", "Assembled", "Finite Difference"})
        .optional_bool("Verbose", false, "log every Newton iteration's residual");
  }
  Implicit(const Teuchos::ParameterList& p, const std::string& path)
      : dt_(get_double(p, "Fixed dt", path)),
        beta_(get_double(p, "Beta", path)),
        gamma_(get_double(p, "Gamma", path)),
        tolerance_(get_double(p, "Absolute Tolerance", path)),
        max_iterations_(get_int(p, "Maximum Solver Iterations", path)),
        verbose_(get_bool(p, "Verbose", path)),
        path_(path) {
    linear_.preconditioner = get_string(p, "Kerf Preconditioner", path);
    linear_.matrix_free = get_string(p, "Kerf Tangent", path) != "Assembled";
    linear_.finite_difference = get_string(p, "Kerf Tangent", path) == "Finite Difference";
    if (linear_.matrix_free && linear_.preconditioner == "RILUK")
      throw DeckError(join_path(path, "Kerf Preconditioner"), "RILUK needs the assembled tangent ('Kerf Tangent' = 'Assembled')");
    linear_.tolerance = 1e-10;  // Peridigm's fixed CG tolerance for Implicit
  }

  void run(Scene& s, RunControl& rc) override {
    const int n3 = 3 * s.dec.num_owned;
    const double t0 = rc.initial_time, dt = dt_, bdt2 = beta_ * dt * dt;
    // Peridigm: nsteps = floor((final - initial) / dt).
    const long long nsteps = static_cast<long long>(std::floor((rc.final_time - t0) / dt));
    double* u = s.fields.get(field::displacement);
    double* v = s.fields.get(field::velocity);
    double* a = s.fields.get(field::acceleration);
    double* y = s.fields.get(field::current_position);
    const double* x = s.fields.get(field::coordinates);
    const double* vol = s.fields.get(field::volume);
    const double* rho = s.fields.get(field::density);
    BCState bc = s.bc_state();
    bool rate_form = false;
    for (const auto& b : s.blocks) rate_form = rate_form || b.material->rate_form();
    RateStepGuard rate_guard{s};
    ImplicitSystem system(s, linear_);
    const bool log = s.rank == 0 && !rc.quiet;
    // u, v and a of the last step are in the field store: a resumed list goes on from there.
    const long long first = rc.resume ? rc.resume->solver_step + 1 : 1;
    auto position = [&](long long step) {
      return RunPosition{rc.solver_index, step, rc.first_step + static_cast<int>(step), t0 + step * dt, dt,
                         rc.output_context.nonlinear_solver_iterations, rc.output_context.linear_solver_iterations};
    };
    if (rc.first_solver && !rc.resume) {
      for (auto& c : s.conditions) c->apply_initial(bc, t0);
      s.set_current_position();
      timed_force(s, rc);
      rc.write_outputs(rc.first_step, t0);
      // Peridigm starts the Newmark recursion from a = 0, whatever the initial loads (its gold
      // files of Body_Force_Implicit lag a consistent start by half a step).
      std::fill(a, a + n3, 0.0);
    }
    if (log)
      std::fprintf(stderr, "Implicit: dt = %s s, %lld steps, %lld unknowns, %s\n", fmt6(dt).c_str(), nsteps,
                   system.global_rows(), linear_.matrix_free ? "matrix-free tangent" : "assembled stiffness matrix");
    std::vector<double> u2(n3), v2(n3), R(n3), rhs(n3), d(n3), mass(n3), du(n3), u_start(rate_form ? n3 : 0);
    std::vector<char> prescribed(n3);
    for (int q = 0; q < n3; ++q) mass[q] = vol[q / 3] * rho[q / 3] / bdt2;
    long long linear_total = 0;
    for (long long step = first; step <= nsteps; ++step) {
      const double t_old = t0 + (step - 1) * dt, t_new = t0 + step * dt;
      for (int q = 0; q < n3; ++q) {
        u2[q] = u[q] + dt * v[q] + 0.5 * dt * dt * (1.0 - 2.0 * beta_) * a[q];
        v2[q] = v[q] + dt * (1.0 - gamma_) * a[q];
      }
      std::fill(du.begin(), du.end(), 0.0);
      std::fill(prescribed.begin(), prescribed.end(), 0);
      for (auto& c : s.conditions) c->set_displacement_increment(bc, t_old, t_new, du.data(), prescribed.data());
      if (rate_form) {
        std::copy(u, u + n3, u_start.begin());
        s.rate_dt = dt, s.rate_origin = u_start.data();
      }
      for (int q = 0; q < n3; ++q) u[q] = prescribed[q] ? u[q] + du[q] : u2[q];
      double norm = residual(s, rc, t_new, u2, v2, prescribed, R);
      std::ostringstream history;
      history << fmt6(norm);
      int iterations = 0;
      // Peridigm's loop: while |R| > tol and iterations <= maximum.
      while (norm > tolerance_ && iterations <= max_iterations_) {
        system.assemble(s, prescribed.data(), mass.data());
        for (int q = 0; q < n3; ++q) rhs[q] = prescribed[q] ? 0.0 : -vol[q / 3] * R[q] / bdt2;
        const LinearSolveResult lin = system.solve(rhs.data(), d.data());
        linear_total += lin.iterations;
        rc.output_context.linear_solver_iterations += lin.iterations;
        ++iterations;
        if (!lin.converged)
          throw RunError("Implicit (" + path_ + "): the linear solve of step " + std::to_string(step) + " (time " +
                         fmt6(t_new) + ") did not converge: " + lin.message + ". The outputs hold the steps before it.");
        for (int q = 0; q < n3; ++q)
          if (!prescribed[q]) u[q] += d[q];
        norm = residual(s, rc, t_new, u2, v2, prescribed, R);
        history << ", " << fmt6(norm);
        if (verbose_ && log) std::fprintf(stderr, "  iteration %d: residual %s\n", iterations, fmt6(norm).c_str());
      }
      rc.output_context.nonlinear_solver_iterations += iterations;
      if (!(norm <= tolerance_))
        throw RunError("Implicit (" + path_ + "): step " + std::to_string(step) + " (time " + fmt6(t_new) +
                       ") did not converge (tolerance " + fmt6(tolerance_) + "); residual per Newton iteration: " +
                       history.str() + ". The outputs hold the steps before it. Try a smaller 'Fixed dt' or a larger "
                       "'Maximum Solver Iterations'.");
      for (int q = 0; q < n3; ++q) y[q] = x[q] + u[q];
      s.rate_dt = 0.0, s.rate_origin = nullptr;
      s.fields.advance_state();
      rc.output_context.residual_norm = norm;
      rc.output_context.residual_tolerance = tolerance_;
      const int global_step = rc.first_step + static_cast<int>(step);
      rc.write_outputs(global_step, t_new);
      if (log)
        std::fprintf(stderr, "Implicit: step %d, t = %s: %d Newton iterations, residual %s\n", global_step,
                     fmt6(t_new).c_str(), iterations, fmt6(norm).c_str());
      rc.checkpoints->step_completed(position(step), true);
      if (any_rank_interrupted(s.comm)) {
        const std::string checkpoint = rc.checkpoints->write(position(step));  // before the extra record
        rc.write_outputs(global_step, t_new, true);
        throw Interrupted("interrupted after step " + std::to_string(step) + " of " + std::to_string(nsteps) + " (time " +
                          fmt6(t_new) + " s); every output holds the state up to that step; checkpoint " + checkpoint);
      }
    }
    if (rc.checkpoints->enabled()) rc.checkpoints->write(position(nsteps));  // end of the list, as Peridigm
    rc.steps_taken += nsteps - first + 1;
    rc.first_step += static_cast<int>(nsteps);
    if (log)
      std::fprintf(stderr, "Implicit: %lld steps, %lld Newton iterations, %lld linear iterations\n", nsteps,
                   rc.output_context.nonlinear_solver_iterations, linear_total);
  }

 private:
  // From u: the Newmark a and v, the forces, and R = beta dt^2 (rho a - f - b) on free DOFs;
  // returns |R|_2 over all ranks (infinite when not finite or when a point is inverted).
  double residual(Scene& s, RunControl& rc, double t, const std::vector<double>& u2, const std::vector<double>& v2,
                  const std::vector<char>& prescribed, std::vector<double>& R) const {
    const int n3 = 3 * s.dec.num_owned;
    const double dt = dt_, bdt2 = beta_ * dt * dt;
    double* u = s.fields.get(field::displacement);
    double* v = s.fields.get(field::velocity);
    double* a = s.fields.get(field::acceleration);
    double* y = s.fields.get(field::current_position);
    const double* x = s.fields.get(field::coordinates);
    const double* rho = s.fields.get(field::density);
    for (int q = 0; q < n3; ++q) {
      a[q] = (u[q] - u2[q]) / bdt2;
      v[q] = v2[q] + gamma_ * dt * a[q];
      y[q] = x[q] + u[q];
    }
    timed_force(s, rc);
    // A rate-form material's evaluation set v to the step's mean rate (Scene::rate_dt): the
    // Newmark velocity again.
    if (s.rate_dt > 0)
      for (int q = 0; q < n3; ++q) v[q] = v2[q] + gamma_ * dt * a[q];
    s.compute_body_force(t);
    const double* f = s.fields.get(field::force_density);
    const double* b = s.has_body_force ? s.fields.get(field::body_force) : nullptr;
    double sum = 0.0;
    for (int q = 0; q < n3; ++q) {
      R[q] = prescribed[q] ? 0.0 : bdt2 * (rho[q / 3] * a[q] - f[q] - (b ? b[q] : 0.0));
      sum += R[q] * R[q];
    }
    // A point the iterate inverts (det F <= 0) makes the state inadmissible, not released.
    if (s.inverted_points > 0) sum = INFINITY;
    double total = 0.0;
    MPI_Allreduce(&sum, &total, 1, MPI_DOUBLE, MPI_SUM, s.comm);
    const double norm = std::sqrt(total);
    return std::isfinite(norm) ? norm : INFINITY;
  }

  double dt_, beta_, gamma_, tolerance_;
  int max_iterations_;
  bool verbose_;
  std::string path_;
  LinearSolverOptions linear_;
};

}  // namespace

KERF_REGISTER(Solver, "Implicit", Implicit)

}  // namespace kerf
