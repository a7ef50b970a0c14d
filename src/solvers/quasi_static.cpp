// `QuasiStatic`: Peridigm's load-stepping Newton solver for static equilibrium, f_int + b = 0.
// Per load step t_prev -> t: prescribed DOFs take their increment, the free DOFs start from the
// previous step's rate (Peridigm's predictor), then Newton iterations on the residual
// r = V (f + b) (prescribed DOFs zeroed; Peridigm's computeQuasiStaticResidual) with the analytic
// stiffness K = -dr/du (implicit_system.hpp) and a backtracking line search, until Peridigm's
// measure |r|_2 + 20 |r|_inf is within the tolerance. A step that does not converge is halved and
// retried a bounded number of times; then the run stops (RunError) with the residual history,
// the outputs holding the last converged step.
// `NOXQuasiStatic`: the same load stepping, each step solved by NOX (nox_group.hpp).
#include "core/errors.hpp"
#include "solvers/implicit_support.hpp"
#include "solvers/implicit_system.hpp"
#include "solvers/nox_group.hpp"
#include "solvers/solver.hpp"

#include <NOX_Solver_Factory.H>
#include <NOX_Solver_Generic.H>
#include <NOX_StatusTest_Combo.H>
#include <NOX_StatusTest_FiniteValue.H>
#include <NOX_StatusTest_MaxIters.H>
#include <NOX_StatusTest_NormF.H>
#include <NOX_Utils.H>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iterator>
#include <memory>
#include <new>
#include <sstream>

namespace kerf {

namespace {

// r = V (f + b) at y = x + u + du, zero on prescribed DOFs; returns Peridigm's measure
// |r|_2 + w |r|_inf (w = 20 for QuasiStatic; 0, NOX's plain |r|_2, for NOXQuasiStatic), infinite
// when r is not finite or the positions invert a point (Scene::inverted_points).
double step_residual(Scene& s, RunControl& rc, double t, const double* du, const char* prescribed, double* r,
                     double infinity_weight) {
  const int n3 = 3 * s.dec.num_owned;
  const double* x = s.fields.get(field::coordinates);
  const double* u = s.fields.get(field::displacement);
  double* y = s.fields.get(field::current_position);
  for (int q = 0; q < n3; ++q) y[q] = x[q] + u[q] + du[q];
  timed_force(s, rc);
  s.compute_body_force(t);
  const double* f = s.fields.get(field::force_density);
  const double* b = s.has_body_force ? s.fields.get(field::body_force) : nullptr;
  const double* vol = s.fields.get(field::volume);
  double sum_squares = 0.0, local_max = 0.0;
  for (int q = 0; q < n3; ++q) {
    r[q] = prescribed[q] ? 0.0 : vol[q / 3] * (f[q] + (b ? b[q] : 0.0));
    sum_squares += r[q] * r[q];
    local_max = std::max(local_max, std::abs(r[q]));
    if (!std::isfinite(r[q])) local_max = INFINITY;
  }
  if (s.inverted_points > 0) local_max = INFINITY;
  double total = 0.0, global_max = 0.0;
  MPI_Allreduce(&sum_squares, &total, 1, MPI_DOUBLE, MPI_SUM, s.comm);
  MPI_Allreduce(&local_max, &global_max, 1, MPI_DOUBLE, MPI_MAX, s.comm);
  const double m = std::sqrt(total) + infinity_weight * global_max;
  return std::isfinite(m) ? m : INFINITY;
}

// The state a load step starts from, which a retried (halved) attempt is put back to: the bond
// damage and the fields models carry in place from step to step (FieldSpec::history); the
// two-state fields' N+1, which the failed attempt's last trial left behind and a damage model
// reads before the next force evaluation rewrites it, is reset from N.
class StepStart {
 public:
  explicit StepStart(Scene& s) : s_(s), history_fields_(s.fields.history_names()), history_(history_fields_.size()) {}
  void save() {
    if (s_.fields.has_bond_field(field::bond_damage)) {
      const float* d = s_.fields.bond(field::bond_damage);
      damage_.assign(d, d + s_.local_bonds());
    }
    const size_t n = static_cast<size_t>(s_.dec.num_local);
    for (size_t h = 0; h < history_fields_.size(); ++h) {
      const double* f = s_.fields.get(history_fields_[h]);
      history_[h].assign(f, f + n * s_.fields.spec(history_fields_[h]).components);
    }
  }
  void restore() {
    s_.fields.revert_state();
    if (!damage_.empty()) std::copy(damage_.begin(), damage_.end(), s_.fields.bond(field::bond_damage));
    for (size_t h = 0; h < history_fields_.size(); ++h)
      std::copy(history_[h].begin(), history_[h].end(), s_.fields.get(history_fields_[h]));
  }

 private:
  Scene& s_;
  const std::vector<std::string> history_fields_;
  std::vector<float> damage_;
  std::vector<std::vector<double>> history_;
};

// How one attempt at a load step went: the measure before the first iteration and after each.
struct StepOutcome {
  bool converged = false;
  int iterations = 0, linear = 0;
  std::vector<double> measures;
  std::string why;  // when not converged
};

// An attempt's measures for a message: all of them, or the first and last few of a long run
// (NOX's nonlinear CG may take hundreds of iterations).
std::string join_measures(const std::vector<double>& m) {
  const size_t n = m.size(), edge = 4;
  std::string s;
  for (size_t k = 0; k < n; ++k) {
    if (n > 3 * edge && k == edge) {
      s += ", ... (" + std::to_string(n - 2 * edge) + " more)";
      k = n - edge - 1;
      continue;
    }
    s += (s.empty() ? "" : ", ") + fmt6(m[k]);
  }
  return s;
}

// Peridigm's "Adaptive Load-Stepping" list: how often a load step may be halved.
ComponentSpec adaptive_spec() {
  return ComponentSpec("Adaptive Load-Stepping", "halving of load steps that do not converge")
      .required_int("Maximum load step reductions in one step", "halvings allowed within one load step")
      .required_int("Maximum total load step reductions", "halvings allowed over the whole solver list")
      .optional_bool("Reduce all remaining load steps", false, "after a halving, the remaining steps use the reduced increment")
      .optional_bool("Adaptive output frequency", false,
                     "after a switch to Verlet, write every output at the Switch to Verlet list's Output Frequency")
      .sublist("Switch to Verlet", "past the limits, go on with Verlet (its parameters, and with Adaptive output "
                                   "frequency its Output Frequency)");
}

class QuasiStatic : public Solver {
 public:
  static ComponentSpec spec() {
    return ComponentSpec("QuasiStatic", "load-stepping Newton solver for static equilibrium (Peridigm's QuasiStatic)")
        .optional_int("Number of Load Steps", 0, "equal load steps from Initial to Final Time (or give Time Steps)")
        .optional_string("Time Steps", "", "the times of the load steps, space-separated, starting at Initial Time")
        .optional_double("Absolute Tolerance", 0.0, "N",
                         "convergence when |r|_2 + 20 |r|_inf <= this (r = V (f + b) on free DOFs); 0: use Relative Tolerance",
                         0.0)
        .optional_double("Relative Tolerance", 1e-6, "",
                         "without Absolute Tolerance: the tolerance is this times the norm of the reactions", 0.0, true)
        .optional_int("Maximum Solver Iterations", 10, "Newton iterations per load step attempt", 1)
        .optional_string("Belos Linear Solver", "BlockCG", "Krylov method (Belos): BlockCG or BlockGMRES",
                         {"BlockCG", "BlockGMRES"})
        .optional_int("Belos Maximum Iterations", 0, "linear iterations per solve; 0: the number of unknowns")
        .optional_double("Belos Relative Tolerance", 1e-8, "",
                         "relative residual of each linear solve (Peridigm's default is 1e-4)", 0.0, true)
        .optional_bool("Belos Print Status", false, "accepted for Peridigm decks (Kerf logs linear iterations per load step)")
        .optional_string("Kerf Preconditioner", "Jacobi",
                         "preconditioner of the linear solves: Jacobi (3x3 blocks matrix-free, Ifpack2's assembled), RILUK (ILU(0), assembled only), "
                         "MueLu (smoothed aggregation; matrix-free: built on the bonds' spring stiffness with rigid-body modes, assembled: on the "
                         "matrix through Stratimikos, translations only) or None; RILUK and MueLu fall back to Jacobi if they fail",
                         {"Jacobi", "RILUK", "MueLu", "None"})
        .optional_string("Kerf Tangent", "Matrix-Free",
                         "Matrix-Free: the analytic K applied in O(bonds) per product (3x3 block Jacobi; finite-difference products "
                         "when a material has no analytic tangent); Assembled: a CrsMatrix "
                         "(O(neighbors^2) entries per point for LPS); Finite Difference: one force evaluation per product (any material)",
                         {"Matrix-Free", "Assembled", "Finite Difference"})
        .optional_double("Damped Newton Diagonal Scale Factor", 1.0001, "", "accepted at its default only (Kerf halves the load step instead of damping)")
        .optional_double("Damped Newton Diagonal Shift Factor", 0.00001, "", "accepted at its default only (as above)")
        .optional_bool("Verbose", false, "log every Newton iteration's residual")
        .sublist("Stratimikos", "the linear solves through Stratimikos with this list (Linear Solver Type Belos or Amesos2, "
                                "Preconditioner Type MueLu, Ifpack2 or None, their options lists; Peridigm's AztecOO, Amesos, "
                                "Ifpack, ML run as Belos, Amesos2, Ifpack2, MueLu); assembled only, instead of Belos Linear Solver "
                                "and Kerf Preconditioner")
        .sublist("Adaptive Load-Stepping", "Peridigm's halving limits; without it Kerf halves a step up to 4 times (1000 in all)");
  }

  QuasiStatic(const Teuchos::ParameterList& p, const std::string& path) : path_(path) {
    read_time_steps(p, path);
    absolute_ = get_double(p, "Absolute Tolerance", path);
    relative_ = get_double(p, "Relative Tolerance", path);
    max_iterations_ = get_int(p, "Maximum Solver Iterations", path);
    linear_.method = get_string(p, "Belos Linear Solver", path) == "BlockGMRES" ? "GMRES" : "CG";
    linear_.max_iterations = get_int(p, "Belos Maximum Iterations", path);
    linear_.tolerance = get_double(p, "Belos Relative Tolerance", path);
    linear_.preconditioner = get_string(p, "Kerf Preconditioner", path);
    linear_.matrix_free = get_string(p, "Kerf Tangent", path) != "Assembled";
    linear_.finite_difference = get_string(p, "Kerf Tangent", path) == "Finite Difference";
    const bool chosen = get_string(p, "Belos Linear Solver", path) != "BlockCG" || linear_.preconditioner != "Jacobi";
    read_stratimikos(p, path, chosen ? "'Belos Linear Solver' and 'Kerf Preconditioner'" : "");
    check_assembled(join_path(path, linear_.stratimikos ? "Stratimikos" : "Kerf Preconditioner"), "'Kerf Tangent' = 'Assembled'");
    verbose_ = get_bool(p, "Verbose", path);
    if (get_double(p, "Damped Newton Diagonal Scale Factor", path) != 1.0001)
      throw NotSupported(join_path(path, "Damped Newton Diagonal Scale Factor"),
                         format_number(get_double(p, "Damped Newton Diagonal Scale Factor", path)));
    if (get_double(p, "Damped Newton Diagonal Shift Factor", path) != 0.00001)
      throw NotSupported(join_path(path, "Damped Newton Diagonal Shift Factor"),
                         format_number(get_double(p, "Damped Newton Diagonal Shift Factor", path)));
    read_adaptive(p, path);
  }

  void run(Scene& s, RunControl& rc) override {
    const int n3 = 3 * s.dec.num_owned;
    std::vector<double> times = step_times(rc);
    if (std::abs(times.front() - rc.initial_time) > 1e-12 * std::max(1.0, std::abs(rc.initial_time)))
      throw DeckError(join_path(path_, "Time Steps"), "must start at the solver list's Initial Time " +
                                                          format_number(rc.initial_time));
    double* u = s.fields.get(field::displacement);
    double* v = s.fields.get(field::velocity);
    double* y = s.fields.get(field::current_position);
    const double* x = s.fields.get(field::coordinates);
    BCState bc = s.bc_state();
    const auto setup_start = std::chrono::steady_clock::now();
    ImplicitSystem system(s, linear_);
    const bool log = s.rank == 0 && !rc.quiet;
    if (log)
      std::fprintf(stderr, "%s: %zu load steps, %lld unknowns, %s (%.3f s)\n", name_.c_str(), times.size() - 1,
                   system.global_rows(),
                   linear_.matrix_free ? "matrix-free tangent"
                                       : ("stiffness matrix with " + std::to_string(system.global_nonzeros()) + " nonzeros").c_str(),
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - setup_start).count());

    // A resumed list continues from the checkpoint's load step: the deck's times after it remain
    // (a halved step's midpoint is a time of its own; Reduce all remaining load steps is not
    // replayed).
    int converged_steps = 0;
    if (rc.resume) {
      const double at = rc.resume->time;
      std::vector<double> rest{at};
      for (double tk : times)
        if (tk > at + 1e-12 * std::max(1.0, std::abs(at))) rest.push_back(tk);
      times.swap(rest);
      converged_steps = static_cast<int>(rc.resume->solver_step);
    }
    auto position = [&](double t_now) {
      return RunPosition{rc.solver_index, converged_steps, rc.first_step + converged_steps, t_now, 0.0,
                         rc.output_context.nonlinear_solver_iterations, rc.output_context.linear_solver_iterations};
    };
    // Peridigm starts quasi-statics at rest (a resumed one keeps its last step's rate); with
    // Initialize Predictor From Previous Solver, the previous list's final velocity becomes the
    // first load step's predictor.
    const std::vector<double> previous_rate(v, v + n3);
    const bool use_previous_rate = rc.initialize_predictor && !rc.resume;
    if (!rc.resume) std::fill(v, v + n3, 0.0);
    if (rc.first_solver && !rc.resume) {
      for (auto& c : s.conditions) c->apply_initial(bc, times.front());
      std::fill(v, v + n3, 0.0);  // initial velocities too: a static solve has none
      s.set_current_position();
      timed_force(s, rc);
      s.compute_acceleration(times.front());
      rc.write_outputs(rc.first_step, times.front());
    }

    std::vector<double> du(n3), r(n3), rate(use_previous_rate ? previous_rate : std::vector<double>(v, v + n3)),
        trial(n3);
    std::vector<char> prescribed(n3);
    StepStart step_start(s);
    int cuts_total = 0, cuts_this_step = 0;
    long long linear_total = 0;
    std::string history;  // residual histories of the attempts of the current load step
    double t_prev = times.front();
    RateStepGuard rate_guard{s};  // rate-form materials see each load step as a time step
    for (size_t k = 1; k < times.size(); ++k) {
      const double t = times[k], dt = t - t_prev;
      s.rate_dt = dt;
      if (cuts_this_step == 0) step_start.save();  // a retry starts from the state restored into it
      // Prescribed increments; the free DOFs start from the last step's rate.
      std::fill(du.begin(), du.end(), 0.0);
      std::fill(prescribed.begin(), prescribed.end(), 0);
      for (auto& c : s.conditions) c->set_displacement_increment(bc, t_prev, t, du.data(), prescribed.data());
      double measure = residual(s, rc, t, du, prescribed, r);
      const double tolerance = step_tolerance(s, prescribed);
      if (converged_steps > 0 || use_previous_rate) {  // Peridigm's predictor (a resumed run has its rate back)
        trial = du;
        for (int q = 0; q < n3; ++q)
          if (!prescribed[q]) trial[q] += rate[q] * dt;
        const double predicted = residual(s, rc, t, trial, prescribed, r);
        if (predicted < measure) measure = predicted, du.swap(trial);
        else measure = residual(s, rc, t, du, prescribed, r);
      }
      const StepOutcome step =
          std::isfinite(measure) ? solve_step(s, rc, system, t, du, prescribed, r, measure, tolerance) : inadmissible_start(s, measure);
      rc.output_context.nonlinear_solver_iterations += step.iterations;
      rc.output_context.linear_solver_iterations += step.linear;
      linear_total += step.linear;
      measure = step.measures.back();
      if (!step.converged) {
        const std::string& why = step.why;
        history += (history.empty() ? "" : "; ") + ("[" + fmt6(t_prev) + " -> " + fmt6(t) + "] ") +
                   join_measures(step.measures) + " (" + why + ")";
        step_start.restore();  // back to the last converged state
        ++cuts_this_step, ++cuts_total;
        if (cuts_this_step > max_cuts_per_step_ || cuts_total > max_cuts_total_) {
          s.set_current_position();
          s.rate_dt = 0.0;
          if (switch_to_verlet_) {
            // Peridigm's switch: explicit dynamics from the last converged step to the final
            // time, starting from its state and its rate.
            if (log)
              std::fprintf(stderr, "%s: load step to t = %s not converged after %d halvings; switching to Verlet from t = %s\n",
                           name_.c_str(), fmt6(t).c_str(), cuts_this_step - 1, fmt6(t_prev).c_str());
            std::copy(rate.begin(), rate.end(), v);
            timed_force(s, rc);
            s.compute_acceleration(t_prev);
            rc.steps_taken += converged_steps;
            // Peridigm counts the load step that failed as a step: Verlet's steps are numbered on
            // from it (its AdaptiveQuasiStaticSolver gold records land at Verlet steps 9, 19, ...).
            rc.first_step += converged_steps + 1;
            if (verlet_output_frequency_ > 0)
              for (auto& o : *rc.outputs) o->set_frequency(verlet_output_frequency_);
            rc.initial_time = t_prev;
            rc.final_time = times.back();
            rc.first_solver = false;
            switch_to_verlet_->run(s, rc);
            return;
          }
          throw RunError(name_ + " (" + path_ + "): load step to time " + fmt6(t) + " did not converge (tolerance " +
                         fmt6(tolerance) + ") after " + std::to_string(cuts_this_step - 1) +
                         " halvings of this step (" + std::to_string(cuts_total - 1) + " in all); residual (" +
                         (infinity_weight_ > 0 ? "|r|_2 + 20 |r|_inf" : "|r|_2") + ") per " + iteration_name_ +
                         " iteration of each attempt: " + history +
                         ". The outputs hold the last converged load step (time " + fmt6(t_prev) +
                         "). Try more load steps, a larger '" + max_iterations_name_ + "' or 'Absolute Tolerance'.");
        }
        if (log)
          std::fprintf(stderr, "%s: load step to t = %s not converged (%s); halving it\n", name_.c_str(), fmt6(t).c_str(), why.c_str());
        times.insert(times.begin() + static_cast<long>(k), t_prev + 0.5 * dt);
        --k;
        continue;
      }
      // Converged: the increment becomes the displacement and the rate the velocity (Peridigm).
      for (int q = 0; q < n3; ++q) {
        u[q] += du[q];
        v[q] = du[q] / dt;
        rate[q] = v[q];
      }
      for (int q = 0; q < n3; ++q) y[q] = x[q] + u[q];
      s.compute_acceleration(t);
      s.fields.advance_state();
      rc.output_context.residual_norm = measure;
      rc.output_context.residual_tolerance = tolerance;
      ++converged_steps;
      const int global_step = rc.first_step + converged_steps;
      rc.write_outputs(global_step, t);
      if (log)
        std::fprintf(stderr, "%s: load step %d, t = %s: %d %s iterations, %d linear iterations, residual %s (tolerance %s)\n",
                     name_.c_str(), global_step, fmt6(t).c_str(), step.iterations, iteration_name_.c_str(), step.linear,
                     fmt6(measure).c_str(), fmt6(tolerance).c_str());
      if (reduce_remaining_ && cuts_this_step > 0) {
        const double final_time = times.back();
        times.erase(times.begin() + static_cast<long>(k) + 1, times.end());
        for (int q = 1; t + q * dt < final_time - 1e-12 * dt; ++q) times.push_back(t + q * dt);
        times.push_back(final_time);
      }
      cuts_this_step = 0;
      history.clear();
      t_prev = t;
      rc.checkpoints->step_completed(position(t), true);
      if (any_rank_interrupted(s.comm)) {
        const std::string checkpoint = rc.checkpoints->write(position(t));  // before the extra record
        rc.write_outputs(global_step, t, true);
        throw Interrupted("interrupted after load step " + std::to_string(converged_steps) + " (time " + fmt6(t) +
                          " s); every output holds the state up to that step; checkpoint " + checkpoint);
      }
    }
    if (rc.checkpoints->enabled()) rc.checkpoints->write(position(t_prev));  // end of the list, as Peridigm
    rc.steps_taken += converged_steps - (rc.resume ? static_cast<int>(rc.resume->solver_step) : 0);
    rc.first_step += converged_steps;
    if (log)
      std::fprintf(stderr,
                   "%s: %d load steps, %lld %s iterations, %lld linear iterations; stiffness assembly %.3f s, "
                   "linear solves %.3f s\n", name_.c_str(),
                   converged_steps, rc.output_context.nonlinear_solver_iterations, iteration_name_.c_str(), linear_total,
                   assemble_seconds_, solve_seconds_);
  }

 protected:
  std::vector<double> step_times(const RunControl& rc) const {
    if (!time_list_.empty()) return time_list_;
    std::vector<double> t{rc.initial_time};
    // Peridigm: t_k = t0 + k (t_final - t0) / N.
    for (int k = 1; k <= load_steps_; ++k) t.push_back(rc.initial_time + k * (rc.final_time - rc.initial_time) / load_steps_);
    return t;
  }

  // Newton that stalls (the last three residuals within a factor of 2) far from its quadratic
  // descent is usually at the round-off of the force sums: say so.
  static std::string stall_hint(const std::vector<double>& m) {
    const size_t n = m.size();
    if (n < 4) return "";
    const double hi = std::max({m[n - 1], m[n - 2], m[n - 3]}), lo = std::min({m[n - 1], m[n - 2], m[n - 3]});
    if (!(hi < 2.0 * lo) || !(m[0] > 1e3 * hi)) return "";
    return "; the residual stalls near " + fmt6(lo) + ", likely the round-off of the force sums: the tolerance may be too small";
  }

  // The `Stratimikos` list of `p` (at `path`), when it has one: the linear solves go through it.
  // `conflict`: the deck's other choices of method and preconditioner that it gave ("" if none),
  // which a list replaces.
  void read_stratimikos(const Teuchos::ParameterList& p, const std::string& path, const std::string& conflict) {
    if (!p.isSublist("Stratimikos")) return;
    const std::string spath = join_path(path, "Stratimikos");
    if (!conflict.empty()) throw DeckError(spath, "the list chooses the method and the preconditioner: leave out " + conflict);
    linear_.stratimikos = checked_stratimikos_list(p.sublist("Stratimikos"), spath);
    linear_.preconditioner = "Stratimikos";
  }

  // RILUK and a Stratimikos list precondition with the matrix: `where` (a deck path) says which,
  // `how` how to assemble it. MueLu takes either form (matrix-free: built on a bond stiffness
  // scaled by the analytic tangent's diagonal, which finite differences do not give).
  void check_assembled(const std::string& where, const std::string& how) const {
    const std::string& p = linear_.preconditioner;
    if (linear_.matrix_free && (p == "RILUK" || p == "Stratimikos"))
      throw DeckError(where, (p == "Stratimikos" ? std::string("a Stratimikos list") : p) + " needs the assembled tangent (" + how + ")");
    if (linear_.finite_difference && p == "MueLu")
      throw DeckError(where, "MueLu needs the analytic tangent ('Kerf Tangent' = 'Matrix-Free' or 'Assembled', not 'Finite Difference')");
  }

  double residual(Scene& s, RunControl& rc, double t, const std::vector<double>& du, const std::vector<char>& prescribed,
                  std::vector<double>& r) const {
    return step_residual(s, rc, t, du.data(), prescribed.data(), r.data(), infinity_weight_);
  }

  // One attempt at the load step to time t from du (the fields and r at du, whose measure is
  // `measure`): Newton iterations until the measure is within the tolerance. Leaves du, the
  // fields and r at the last iterate. NOXQuasiStatic solves it with NOX instead.
  virtual StepOutcome solve_step(Scene& s, RunControl& rc, ImplicitSystem& system, double t, std::vector<double>& du,
                                 const std::vector<char>& prescribed, std::vector<double>& r, double measure,
                                 double tolerance) {
    StepOutcome o;
    o.measures.push_back(measure);
    const bool log = verbose_ && s.rank == 0 && !rc.quiet;
    std::vector<double> dir(du.size()), trial(du.size());
    while (measure > tolerance && o.iterations < max_iterations_) {
      auto t0 = std::chrono::steady_clock::now();
      system.assemble(s, prescribed.data());
      auto t1 = std::chrono::steady_clock::now();
      const LinearSolveResult lin = system.solve(r.data(), dir.data());
      auto t2 = std::chrono::steady_clock::now();
      assemble_seconds_ += std::chrono::duration<double>(t1 - t0).count();
      solve_seconds_ += std::chrono::duration<double>(t2 - t1).count();
      o.linear += lin.iterations;
      ++o.iterations;
      if (!lin.converged) {
        o.why = "the linear solve did not converge in " + std::to_string(lin.iterations) + " iterations" +
                (lin.message.empty() ? "" : ": " + lin.message);
        return o;
      }
      for (size_t q = 0; q < du.size(); ++q)
        if (prescribed[q]) dir[q] = 0.0;
      measure = line_search(s, rc, t, du, dir, prescribed, r, measure, trial);
      o.measures.push_back(measure);
      if (log) std::fprintf(stderr, "  iteration %d: residual %s\n", o.iterations, fmt6(measure).c_str());
    }
    o.converged = measure <= tolerance;
    if (!o.converged)
      o.why = "not converged in " + std::to_string(o.iterations) + " Newton iterations" + stall_hint(o.measures);
    return o;
  }

  // A step whose prescribed increment (and predictor) already gives no finite residual is not
  // iterated on: it fails at once, saying why.
  static StepOutcome inadmissible_start(Scene& s, double measure) {
    StepOutcome o;
    o.measures.push_back(measure);
    long long inverted = 0;
    MPI_Allreduce(&s.inverted_points, &inverted, 1, MPI_LONG_LONG, MPI_SUM, s.comm);
    o.why = inverted > 0 ? "its increment inverts " + std::to_string(inverted) + " points (det F <= 0)"
                         : "the residual is not finite";
    return o;
  }

  // Peridigm: the absolute tolerance, or the relative one times |V f| over the prescribed DOFs
  // (the reactions) at the start of the step. Kerf: with no reactions (loads only), relative to
  // |V b| instead, so that a pure body-force problem can converge.
  double step_tolerance(Scene& s, const std::vector<char>& prescribed) const {
    if (absolute_ > 0.0) return absolute_;
    const double* f = s.fields.get(field::force_density);
    const double* b = s.has_body_force ? s.fields.get(field::body_force) : nullptr;
    const double* vol = s.fields.get(field::volume);
    double mine[2] = {0.0, 0.0}, all[2] = {0.0, 0.0};
    for (int q = 0; q < 3 * s.dec.num_owned; ++q) {
      const double vf = vol[q / 3] * f[q], vb = b ? vol[q / 3] * b[q] : 0.0;
      if (prescribed[q]) mine[0] += vf * vf;
      mine[1] += vb * vb;
    }
    MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_SUM, s.comm);
    return relative_ * std::sqrt(all[0] > 0.0 ? all[0] : all[1]);
  }

  // Backtracking on the Newton direction: the first of alpha = 1, 1/2, ..., 1/128 that lowers the
  // measure; when none does, the best tried. Leaves du, the fields and r at the chosen step.
  double line_search(Scene& s, RunControl& rc, double t, std::vector<double>& du, const std::vector<double>& dir,
                     const std::vector<char>& prescribed, std::vector<double>& r, double current,
                     std::vector<double>& trial) const {
    const size_t n = du.size();
    double best = INFINITY, best_alpha = 1.0, alpha = 1.0, m = INFINITY;
    for (int k = 0; k < 8; ++k, alpha *= 0.5) {
      for (size_t q = 0; q < n; ++q) trial[q] = du[q] + alpha * dir[q];
      m = residual(s, rc, t, trial, prescribed, r);
      if (m < best) best = m, best_alpha = alpha;
      if (m < current) break;
    }
    if (alpha != best_alpha || !(m < current)) {
      for (size_t q = 0; q < n; ++q) trial[q] = du[q] + best_alpha * dir[q];
      m = residual(s, rc, t, trial, prescribed, r);
    }
    du.swap(trial);
    return m;
  }

  std::string path_;
  int load_steps_ = 0;
  std::vector<double> time_list_;
  double absolute_ = 0, relative_ = 1e-6;
  int max_iterations_ = 10;
  LinearSolverOptions linear_;
  bool verbose_ = false, reduce_remaining_ = false;
  int max_cuts_per_step_ = 4, max_cuts_total_ = 1000;
  std::unique_ptr<Solver> switch_to_verlet_;  // Adaptive Load-Stepping/Switch to Verlet
  int verlet_output_frequency_ = 0;  // Adaptive output frequency: the outputs' frequency after a switch
  double assemble_seconds_ = 0, solve_seconds_ = 0;  // rank 0's wall time, for the summary line

 protected:
  QuasiStatic() = default;
  // Shared by both deck forms.
  void read_time_steps(const Teuchos::ParameterList& p, const std::string& path);
  void read_adaptive(const Teuchos::ParameterList& p, const std::string& path);
  std::string name_ = "QuasiStatic";
  std::string iteration_name_ = "Newton";  // what the log and messages count
  std::string max_iterations_name_ = "Maximum Solver Iterations";  // its limit's name in the deck
  double infinity_weight_ = 20.0;  // Peridigm's QuasiStatic measure; 0 for NOX's |r|_2
};

void QuasiStatic::read_adaptive(const Teuchos::ParameterList& p, const std::string& path) {
  if (!p.isSublist("Adaptive Load-Stepping")) return;
  const std::string apath = join_path(path, "Adaptive Load-Stepping");
  Teuchos::ParameterList a = p.sublist("Adaptive Load-Stepping");
  adaptive_spec().check(a, apath);
  max_cuts_per_step_ = get_int(a, "Maximum load step reductions in one step", apath);
  max_cuts_total_ = get_int(a, "Maximum total load step reductions", apath);
  if (max_cuts_total_ < max_cuts_per_step_)
    throw DeckError(join_path(apath, "Maximum total load step reductions"),
                    "must not be smaller than 'Maximum load step reductions in one step'");
  reduce_remaining_ = get_bool(a, "Reduce all remaining load steps", apath);
  const bool adaptive_output = get_bool(a, "Adaptive output frequency", apath);
  if (a.isSublist("Switch to Verlet")) {
    const std::string vpath = join_path(apath, "Switch to Verlet");
    Teuchos::ParameterList v = a.sublist("Switch to Verlet");
    if (v.isParameter("Output Frequency") && !adaptive_output)
      throw NotSupported(join_path(vpath, "Output Frequency"), "(value)",
                         "without 'Adaptive output frequency' the output lists keep their frequency");
    const auto* verlet = Registry<Solver>::instance().find("Verlet");
    verlet->spec().check(v, vpath);
    switch_to_verlet_ = verlet->make(v, vpath);
    if (adaptive_output) verlet_output_frequency_ = get_int(v, "Output Frequency", vpath);
  }
  if (adaptive_output && !(verlet_output_frequency_ > 0))
    throw DeckError(join_path(apath, "Adaptive output frequency"),
                    "true needs a 'Switch to Verlet' list with an 'Output Frequency' (the frequency after the switch)");
}

void QuasiStatic::read_time_steps(const Teuchos::ParameterList& p, const std::string& path) {
    load_steps_ = get_int(p, "Number of Load Steps", path);
    const std::string times = get_string(p, "Time Steps", path);
    if ((load_steps_ > 0) == !times.empty())
      throw DeckError(path, "give exactly one of 'Number of Load Steps' and 'Time Steps'");
    if (!times.empty()) {
      std::istringstream is(times);
      std::string w;
      while (is >> w) {
        try {
          size_t used = 0;
          time_list_.push_back(std::stod(w, &used));
          if (used != w.size()) throw std::invalid_argument(w);
        } catch (const std::exception&) {
          throw DeckError(join_path(path, "Time Steps"), "'" + w + "' is not a number");
        }
      }
      if (time_list_.size() < 2) throw DeckError(join_path(path, "Time Steps"), "needs at least two times");
      for (size_t k = 1; k < time_list_.size(); ++k)
        if (!(time_list_[k] > time_list_[k - 1]))
          throw DeckError(join_path(path, "Time Steps"), "times must increase");
    }
}

// One load step as NOX sees it. x = du, the step's displacement increment (its prescribed
// entries stay at their increment: every direction NOX forms is zero there), and F = -r, the
// gradient of the strain energy less the loads' work, so that J = K (symmetric positive definite)
// and -F is a descent direction, which nonlinear CG and steepest descent take it to be.
// |F|_2 = |r|_2, NOX's NormF.
class LoadStep : public NoxSystem {
 public:
  LoadStep(Scene& s, RunControl& rc, ImplicitSystem& system, double t, const std::vector<char>& prescribed,
           double& assemble_seconds, double& solve_seconds)
      : s_(s), rc_(rc), system_(system), t_(t), prescribed_(prescribed), assemble_seconds_(assemble_seconds),
        solve_seconds_(solve_seconds) {}

  MPI_Comm comm() const override { return s_.comm; }
  int size() const override { return 3 * s_.dec.num_owned; }
  double evaluate(const double* x, double* f) override {
    const double norm = step_residual(s_, rc_, t_, x, prescribed_.data(), f, 0.0);
    for (int q = 0; q < size(); ++q) f[q] = -f[q];
    return norm;
  }
  void restore(const double* x) override {
    const double* X = s_.fields.get(field::coordinates);
    const double* u = s_.fields.get(field::displacement);
    double* y = s_.fields.get(field::current_position);
    for (int q = 0; q < size(); ++q) y[q] = X[q] + u[q] + x[q];
    const auto start = std::chrono::steady_clock::now();
    s_.evaluate_internal_force(0.0, /*update_damage=*/false);
    rc_.force_seconds += seconds_since(start);
  }
  void linearize() override {
    const auto start = std::chrono::steady_clock::now();
    system_.assemble(s_, prescribed_.data());
    assemble_seconds_ += seconds_since(start);
  }
  LinearSolveResult solve(const double* rhs, double* x, double tolerance) override {
    const auto start = std::chrono::steady_clock::now();
    const LinearSolveResult r = system_.solve(rhs, x, tolerance);
    solve_seconds_ += seconds_since(start);
    for (int q = 0; q < size(); ++q)
      if (prescribed_[q]) x[q] = 0.0;  // the identity rows' round-off
    linear_ += r.iterations;
    if (!r.converged) {
      ++failed_solves_;
      last_failure_ = "in " + std::to_string(r.iterations) + " iterations" + (r.message.empty() ? "" : ": " + r.message);
    }
    return r;
  }
  void apply(const double* x, double* y) override { system_.apply(x, y); }
  bool precondition(const double* x, double* y) override { return system_.precondition(x, y); }
  bool products_keep_state() const override { return !system_.finite_difference(); }

  int linear_iterations() const { return linear_; }
  // "" when every linear solve converged (NOX goes on from an unconverged one by default).
  std::string solve_failures() const {
    if (failed_solves_ == 0) return "";
    return std::to_string(failed_solves_) + " linear solve(s) did not converge (the last " + last_failure_ + ")";
  }

 private:
  static double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  Scene& s_;
  RunControl& rc_;
  ImplicitSystem& system_;
  double t_;
  const std::vector<char>& prescribed_;
  double &assemble_seconds_, &solve_seconds_;
  int linear_ = 0, failed_solves_ = 0;
  std::string last_failure_;
};

// F(x) = x on one entry of this rank alone: enough for NOX to build its solver from the deck's
// lists, which is where NOX checks them, so that a bad list stops the run before it starts.
class ScalarProbe : public NoxSystem {
 public:
  MPI_Comm comm() const override { return MPI_COMM_SELF; }
  int size() const override { return 1; }
  double evaluate(const double* x, double* f) override {
    f[0] = x[0];
    return std::abs(x[0]);
  }
  void restore(const double*) override {}
  void linearize() override {}
  LinearSolveResult solve(const double* rhs, double* x, double) override {
    x[0] = rhs[0];
    return {true, 0, ""};
  }
  void apply(const double* x, double* y) override { y[0] = x[0]; }
  bool precondition(const double* x, double* y) override {
    y[0] = x[0];
    return true;
  }
};

// The lines of a NOX or Teuchos message that say something: not Teuchos' source locations and
// throw counts, whitespace collapsed; the last `keep` of them, joined.
std::string message_lines(const std::string& text, size_t keep) {
  std::istringstream is(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(is, line);) {
    std::istringstream words(line);
    std::string word, joined;
    while (words >> word) joined += (joined.empty() ? "" : " ") + word;
    const bool location = !joined.empty() && joined.back() == ':' && joined.find('/') != std::string::npos;
    if (joined.empty() || location || joined.rfind("Throw number", 0) == 0 || joined.rfind("Throw test", 0) == 0) continue;
    lines.push_back(joined);
  }
  std::string out;
  for (size_t k = lines.size() > keep ? lines.size() - keep : 0; k < lines.size(); ++k) out += (out.empty() ? "" : " ") + lines[k];
  return out.substr(0, 400);
}

// Runs a call into NOX; "" when it returned, else what NOX said: what it printed (it prints the
// reason, then throws "NOX Error", some of it as a bare string) and the exception's text.
// Kerf's own errors, raised in the group's callbacks, go on up as they are.
std::string call_nox(const std::function<void()>& call, const std::ostringstream& printed) {
  std::string thrown;
  try {
    call();
    return "";
  } catch (const DeckError&) {
    throw;
  } catch (const RunError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    thrown = e.what();
  } catch (const char* e) {
    thrown = e;
  } catch (...) {
    thrown = "an unknown exception";
  }
  std::string text = message_lines(printed.str(), 2);
  if (thrown != "NOX Error") text += (text.empty() ? "" : "; ") + message_lines(thrown, 8);
  return text.empty() ? "NOX Error" : text;
}

// NOX's Status Tests as Peridigm builds them: any of a non-finite residual, |F|_2 < tolerance
// and the iteration limit ends the solve.
struct StatusTests {
  Teuchos::RCP<NOX::StatusTest::Combo> any;
  Teuchos::RCP<NOX::StatusTest::FiniteValue> finite;
  Teuchos::RCP<NOX::StatusTest::MaxIters> iterations;
  StatusTests(double tolerance, int max_iterations)
      : any(new NOX::StatusTest::Combo(NOX::StatusTest::Combo::OR)),
        finite(new NOX::StatusTest::FiniteValue),
        iterations(new NOX::StatusTest::MaxIters(max_iterations)) {
    any->addStatusTest(finite);
    any->addStatusTest(Teuchos::rcp(new NOX::StatusTest::NormF(tolerance, NOX::StatusTest::NormF::Unscaled)));
    any->addStatusTest(iterations);
  }
};

// `NOXQuasiStatic`: Peridigm's deck form for its NOX-driven quasi-statics. Kerf's load stepping
// (predictor, halving, Switch to Verlet, outputs, checkpoints) with each load step solved by NOX:
// the solver, direction and line search the deck's lists name, NOX's own options passed through
// (NOX checks them when it builds the solver), on a NoxGroup over the load step (LoadStep) with
// Kerf's tangent and Belos solves for NOX's Jacobian. Peridigm's status tests: |r|_2 against the
// absolute tolerance (or the relative one times the reactions' norm), the iteration limit, and a
// finite residual.
class NoxQuasiStatic : public QuasiStatic {
 public:
  static ComponentSpec spec() {
    return ComponentSpec("NOXQuasiStatic", "Peridigm's NOX quasi-static deck form: Kerf's load stepping, each load step solved by NOX")
        .optional_string("Nonlinear Solver", "Line Search Based",
                         "NOX solver (the others NOX has are refused: docs/behaviour.md says why)",
                         {"Line Search Based", "Trust Region Based", "Inexact Trust Region Based"})
        .optional_int("Number of Load Steps", 0, "equal load steps from Initial to Final Time (or give Time Steps)")
        .optional_string("Time Steps", "", "the times of the load steps, space-separated, starting at Initial Time")
        .optional_int("Max Solver Iterations", 50, "NOX iterations per load step attempt (NOX's MaxIters test)", 1)
        .optional_double("Absolute Tolerance", 0.0, "N",
                         "convergence when |r|_2 < this (NOX's NormF test); 0: use Relative Tolerance", 0.0)
        .optional_double("Relative Tolerance", 1e-6, "", "without Absolute Tolerance: this times the norm of the reactions",
                         0.0, true)
        .optional_int("Max Age Of Prec", 1, "accepted (Kerf's block-Jacobi preconditioner is rebuilt with every Jacobian)")
        .optional_bool("Verbose", false, "log every NOX iteration's residual, and NOX's inner iterations (line search, trust region)")
        .sublist("Direction", "NOX's: Method Newton, NonlinearCG or Steepest Descent, and the method's list (Newton/Linear "
                              "Solver or Nonlinear CG/Linear Solver: the linear solves)")
        .sublist("Line Search", "NOX's: Method Full Step, Backtrack, Polynomial, More'-Thuente or NonlinearCG, and its list")
        .sublist("Trust Region", "NOX's trust-region options (radii, ratios), passed to NOX")
        .sublist("Cauchy Direction", "NOX's (trust-region solvers): the Cauchy step's Steepest Descent options, passed to NOX")
        .sublist("Solver Options", "NOX's, passed to NOX (which checks them)")
        .sublist("Adaptive Load-Stepping", "as QuasiStatic's (Kerf's; Peridigm's NOX form has none): halving limits, Switch to Verlet");
  }

  NoxQuasiStatic(const Teuchos::ParameterList& p, const std::string& path) {
    path_ = path;
    name_ = "NOXQuasiStatic";
    iteration_name_ = "NOX";
    max_iterations_name_ = "Max Solver Iterations";
    infinity_weight_ = 0.0;  // NOX's NormF: the unscaled 2-norm
    read_time_steps(p, path);
    max_iterations_ = get_int(p, "Max Solver Iterations", path);
    absolute_ = get_double(p, "Absolute Tolerance", path);
    relative_ = get_double(p, "Relative Tolerance", path);
    verbose_ = get_bool(p, "Verbose", path);
    read_adaptive(p, path);
    nox_ = p;  // NOX takes its lists from the whole solver list, as Peridigm passes it
    read_direction(path);
    check_line_search(path);
    check_with_nox(path);
  }

 private:
  // The direction's list, and Kerf's linear solves from its Linear Solver list (Peridigm's
  // placement: Newton/Linear Solver, or Nonlinear CG/Linear Solver for nonlinear CG). Kerf
  // checks NOX's lists on copies: NOX gets them as the deck gave them, to apply its own defaults
  // (not always the ones its documentation gives).
  void read_direction(const std::string& path) {
    const std::string dpath = join_path(path, "Direction");
    Teuchos::ParameterList d = nox_.sublist("Direction");
    ComponentSpec("Direction", "NOX direction")
        .optional_string("Method", "Newton", "NOX direction", {"Newton", "NonlinearCG", "Steepest Descent"})
        .sublist("Newton", "NOX's Newton options and the Linear Solver")
        .sublist("Nonlinear CG", "NOX's nonlinear CG options and the Linear Solver")
        .sublist("Steepest Descent", "NOX's steepest descent options")
        .check(d, dpath);
    const std::string method = get_string(d, "Method", dpath);
    newton_ = method == "Newton";
    // NOX's own options of each direction: Kerf checks their names, types and choices, since NOX
    // silently takes an unknown name or choice (the defaults shown are NOX's documented ones).
    Teuchos::ParameterList newton = d.sublist("Newton"), cg = d.sublist("Nonlinear CG"), sd = d.sublist("Steepest Descent");
    ComponentSpec("Newton", "NOX Newton direction")
        .optional_string("Forcing Term Method", "Constant", "NOX's: the linear tolerance per iteration",
                         {"Constant", "Type 1", "Type 2"})
        .optional_double("Forcing Term Initial Tolerance", 0.1, "", "NOX's", 0.0, true)
        .optional_double("Forcing Term Minimum Tolerance", 1.0e-6, "", "NOX's", 0.0, true)
        .optional_double("Forcing Term Maximum Tolerance", 0.01, "", "NOX's", 0.0, true)
        .optional_double("Forcing Term Alpha", 1.5, "", "NOX's (Type 2)")
        .optional_double("Forcing Term Gamma", 0.9, "", "NOX's (Type 2)")
        .optional_bool("Rescue Bad Newton Solve", true, "NOX's: go on with an unconverged linear solve's direction")
        .sublist("Linear Solver", "the linear solves")
        .check(newton, join_path(dpath, "Newton"));
    ComponentSpec("Nonlinear CG", "NOX nonlinear CG direction")
        .optional_string("Precondition", "Off", "NOX's: On preconditions with Kerf's 3x3 block Jacobi", {"On", "Off"})
        .optional_string("Orthogonalize", "Fletcher-Reeves", "NOX's", {"Fletcher-Reeves", "Polak-Ribiere"})
        .optional_int("Restart Frequency", 10, "NOX's: iterations between steepest-descent restarts", 1)
        .optional_int("Update Jacobian", 1, "accepted (Peridigm's; Kerf's preconditioner is rebuilt with every Jacobian)")
        .sublist("Linear Solver", "the linear solves")
        .check(cg, join_path(dpath, "Nonlinear CG"));
    ComponentSpec("Steepest Descent", "NOX steepest descent direction")
        .optional_string("Scaling Type", "2-Norm", "NOX's", {"2-Norm", "Quadratic Model Min", "F 2-Norm", "None"})
        .check(sd, join_path(dpath, "Steepest Descent"));
    const bool cg_direction = method == "NonlinearCG";
    read_linear_solver((cg_direction ? cg : newton).sublist("Linear Solver"),
                       join_path(join_path(dpath, cg_direction ? "Nonlinear CG" : "Newton"), "Linear Solver"));
    if (cg_direction && !linear_.matrix_free && get_string(cg, "Precondition", join_path(dpath, "Nonlinear CG")) == "On")
      throw NotSupported(join_path(join_path(dpath, "Nonlinear CG"), "Precondition"), "On",
                         "with 'Jacobian Operator' = 'Derivative': Kerf's preconditioner for NOX is the matrix-free "
                         "Jacobian's 3x3 block Jacobi");
  }

  void read_linear_solver(Teuchos::ParameterList& l, const std::string& lpath) {
    ComponentSpec("Linear Solver", "NOX linear solver")
        .optional_string("Jacobian Operator", "Matrix-Free", "Matrix-Free: Kerf's matrix-free tangent; Derivative: the assembled one",
                         {"Matrix-Free", "Derivative"})
        .optional_string("Preconditioner", "None",
                         "None; User Defined / AztecOO: Kerf's Jacobi; MueLu / ML: MueLu (as QuasiStatic's Kerf Preconditioner MueLu)",
                         {"None", "User Defined", "AztecOO", "MueLu", "ML"})
        .optional_int("Max Iterations", 0, "linear iterations per solve; 0: the number of unknowns")
        .optional_double("Tolerance", 1e-8, "", "relative residual of each linear solve (Kerf's default)", 0.0, true)
        .sublist("Stratimikos", "the linear solves through Stratimikos with this list, as QuasiStatic's (Derivative only, "
                                "instead of Preconditioner)")
        .check(l, lpath);
    linear_.matrix_free = get_string(l, "Jacobian Operator", lpath) == "Matrix-Free";
    const std::string preconditioner = get_string(l, "Preconditioner", lpath);
    linear_.preconditioner = preconditioner == "None" ? "None" : preconditioner == "MueLu" || preconditioner == "ML" ? "MueLu" : "Jacobi";
    linear_.max_iterations = get_int(l, "Max Iterations", lpath);
    linear_.tolerance = get_double(l, "Tolerance", lpath);
    read_stratimikos(l, lpath, preconditioner != "None" ? "'Preconditioner'" : "");
    check_assembled(join_path(lpath, linear_.stratimikos ? "Stratimikos" : "Preconditioner"), "'Jacobian Operator' = 'Derivative'");
  }

  void check_line_search(const std::string& path) {
    const std::string lpath = join_path(path, "Line Search");
    Teuchos::ParameterList l = nox_.sublist("Line Search");  // a copy, as above
    ComponentSpec("Line Search", "NOX line search")
        .optional_string("Method", "Full Step", "NOX line search", {"Full Step", "Backtrack", "Polynomial", "More'-Thuente", "NonlinearCG"})
        .sublist("Full Step", "NOX's").sublist("Backtrack", "NOX's").sublist("Polynomial", "NOX's")
        .sublist("More'-Thuente", "NOX's").sublist("NonlinearCG", "NOX's")
        .check(l, lpath);
  }

  // NOX builds its solver, and so reads and checks the lists, once up front on a probe problem.
  void check_with_nox(const std::string& path) const {
    ScalarProbe probe;
    auto group = Teuchos::rcp(new NoxGroup(probe, {1.0}));
    auto printed = Teuchos::rcp(new std::ostringstream);
    const StatusTests tests(1.0, max_iterations_);
    const std::string refused =
        call_nox([&] { NOX::Solver::buildSolver(group, tests.any, nox_parameters(0, printed)); }, *printed);
    if (!refused.empty()) throw DeckError(path, "NOX does not accept these lists: " + refused);
  }

  // A fresh copy per solve (NOX writes its defaults and results into it). NOX prints into
  // `printed` (errors and warnings; inner iterations too when Verbose), which Kerf shows.
  Teuchos::RCP<Teuchos::ParameterList> nox_parameters(int rank, const Teuchos::RCP<std::ostringstream>& printed) const {
    auto p = Teuchos::rcp(new Teuchos::ParameterList(nox_));
    Teuchos::ParameterList& print = p->sublist("Printing");
    print.set("MyPID", rank);
    print.set("Output Processor", 0);
    print.set("Output Information",
              NOX::Utils::Error + NOX::Utils::Warning + (verbose_ ? NOX::Utils::InnerIteration : 0));
    print.set("Output Stream", Teuchos::RCP<std::ostream>(printed));
    print.set("Error Stream", Teuchos::RCP<std::ostream>(printed));
    // Kerf's linear tolerance unless NOX's forcing terms change it (NOX's own default is 1e-10).
    p->sublist("Direction").sublist("Newton").sublist("Linear Solver").set("Tolerance", linear_.tolerance);
    return p;
  }

  StepOutcome solve_step(Scene& s, RunControl& rc, ImplicitSystem& system, double t, std::vector<double>& du,
                         const std::vector<char>& prescribed, std::vector<double>& r, double measure,
                         double tolerance) override {
    StepOutcome o;
    o.measures.push_back(measure);
    // NOX's NormF is strict (|F| < tolerance): a step already within the tolerance, zero
    // included (nothing loaded, no reactions), takes no iteration, as in QuasiStatic.
    if (measure <= tolerance) {
      o.converged = true;
      return o;
    }
    const bool log = verbose_ && s.rank == 0 && !rc.quiet;
    LoadStep step(s, rc, system, t, prescribed, assemble_seconds_, solve_seconds_);
    auto group = Teuchos::rcp(new NoxGroup(step, du));
    std::vector<double> f(r);
    for (double& v : f) v = -v;
    group->set_evaluated(f, measure);  // the caller left the scene at du
    auto printed = Teuchos::rcp(new std::ostringstream);
    const StatusTests tests(tolerance, max_iterations_);
    Teuchos::RCP<NOX::Solver::Generic> solver;
    NOX::StatusTest::StatusType status = NOX::StatusTest::Unconverged;
    size_t shown = 0;
    const std::string stopped = call_nox(
        [&] {
          solver = NOX::Solver::buildSolver(group, tests.any, nox_parameters(s.rank, printed));
          while (status == NOX::StatusTest::Unconverged) {
            status = solver->step();
            o.measures.push_back(solver->getSolutionGroup().getNormF());
            if (log) {
              const std::string text = printed->str();
              std::fputs(text.substr(shown).c_str(), stderr);
              shown = text.size();
              std::fprintf(stderr, "  iteration %d: residual %s\n", solver->getNumIterations(),
                           fmt6(o.measures.back()).c_str());
            }
          }
        },
        *printed);
    if (!stopped.empty()) o.why = "NOX stopped: " + stopped;
    o.iterations = solver.is_null() ? 0 : solver->getNumIterations();
    o.linear = step.linear_iterations();
    if (o.why.empty() && status == NOX::StatusTest::Converged) {
      const auto& solution = dynamic_cast<const NoxGroup&>(solver->getSolutionGroup());
      du = solution.x();
      solution.make_state_current();  // the outputs and the next step read the scene
      o.converged = true;
      return o;
    }
    if (o.why.empty()) o.why = failure(tests, o, printed->str());
    const std::string solves = step.solve_failures();
    if (!solves.empty()) o.why += "; " + solves;
    return o;
  }

  std::string failure(const StatusTests& tests, const StepOutcome& o, const std::string& printed) const {
    if (tests.finite->getStatus() == NOX::StatusTest::Failed) return "the residual is not finite";
    if (tests.iterations->getStatus() == NOX::StatusTest::Failed)
      return "not converged in " + std::to_string(o.iterations) + " NOX iterations" +
             (newton_ ? stall_hint(o.measures) : "");  // the hint knows Newton's quadratic descent only
    const std::string said = message_lines(printed, 1);
    return "NOX stopped after " + std::to_string(o.iterations) + " iterations" + (said.empty() ? "" : ": " + said);
  }

  Teuchos::ParameterList nox_;  // the checked solver list, handed to NOX per load step
  bool newton_ = true;          // Direction/Method is Newton
};
}  // namespace

KERF_REGISTER(Solver, "QuasiStatic", QuasiStatic)
KERF_REGISTER(Solver, "NOXQuasiStatic", NoxQuasiStatic)

}  // namespace kerf
