// `QuasiStatic`: Peridigm's load-stepping Newton solver for static equilibrium, f_int + b = 0.
// Per load step t_prev -> t: prescribed DOFs take their increment, the free DOFs start from the
// previous step's rate (Peridigm's predictor), then Newton iterations on the residual
// r = V (f + b) (prescribed DOFs zeroed; Peridigm's computeQuasiStaticResidual) with the analytic
// stiffness K = -dr/du (implicit_system.hpp) and a backtracking line search, until Peridigm's
// measure |r|_2 + 20 |r|_inf is within the tolerance. A step that does not converge is halved and
// retried a bounded number of times; then the run stops (RunError) with the residual history,
// the outputs holding the last converged step.
#include "core/errors.hpp"
#include "solvers/implicit_support.hpp"
#include "solvers/implicit_system.hpp"
#include "solvers/solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <memory>
#include <sstream>

namespace kerf {

namespace {

// Peridigm's "Adaptive Load-Stepping" list: how often a load step may be halved.
ComponentSpec adaptive_spec() {
  return ComponentSpec("Adaptive Load-Stepping", "halving of load steps that do not converge")
      .required_int("Maximum load step reductions in one step", "halvings allowed within one load step")
      .required_int("Maximum total load step reductions", "halvings allowed over the whole solver list")
      .optional_bool("Reduce all remaining load steps", false, "after a halving, the remaining steps use the reduced increment")
      .optional_bool("Adaptive output frequency", false, "not supported when true")
      .sublist("Switch to Verlet", "past the limits, go on with Verlet (its parameters; Output Frequency not supported)");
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
                         "preconditioner of the linear solves: Jacobi (3x3 blocks matrix-free, Ifpack2's assembled), RILUK (ILU(0), assembled only; falls back to Jacobi if it breaks down) or None",
                         {"Jacobi", "RILUK", "None"})
        .optional_string("Kerf Tangent", "Matrix-Free",
                         "Matrix-Free: the analytic K applied in O(bonds) per product (3x3 block Jacobi; finite-difference products "
                         "when a material has no analytic tangent); Assembled: a CrsMatrix "
                         "(O(neighbors^2) entries per point for LPS); Finite Difference: one force evaluation per product (any material)",
                         {"Matrix-Free", "Assembled", "Finite Difference"})
        .optional_double("Damped Newton Diagonal Scale Factor", 1.0001, "", "accepted at its default only (Kerf halves the load step instead of damping)")
        .optional_double("Damped Newton Diagonal Shift Factor", 0.00001, "", "accepted at its default only (as above)")
        .optional_bool("Verbose", false, "log every Newton iteration's residual")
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
    if (linear_.matrix_free && linear_.preconditioner == "RILUK")
      throw DeckError(join_path(path, "Kerf Preconditioner"), "RILUK needs the assembled tangent ('Kerf Tangent' = 'Assembled')");
    verbose_ = get_bool(p, "Verbose", path);
    if (get_double(p, "Damped Newton Diagonal Scale Factor", path) != 1.0001)
      throw NotSupported(join_path(path, "Damped Newton Diagonal Scale Factor"),
                         format_number(get_double(p, "Damped Newton Diagonal Scale Factor", path)));
    if (get_double(p, "Damped Newton Diagonal Shift Factor", path) != 0.00001)
      throw NotSupported(join_path(path, "Damped Newton Diagonal Shift Factor"),
                         format_number(get_double(p, "Damped Newton Diagonal Shift Factor", path)));
    if (p.isSublist("Adaptive Load-Stepping")) {
      const std::string apath = join_path(path, "Adaptive Load-Stepping");
      Teuchos::ParameterList a = p.sublist("Adaptive Load-Stepping");
      adaptive_spec().check(a, apath);
      max_cuts_per_step_ = get_int(a, "Maximum load step reductions in one step", apath);
      max_cuts_total_ = get_int(a, "Maximum total load step reductions", apath);
      if (max_cuts_total_ < max_cuts_per_step_)
        throw DeckError(join_path(apath, "Maximum total load step reductions"),
                        "must not be smaller than 'Maximum load step reductions in one step'");
      reduce_remaining_ = get_bool(a, "Reduce all remaining load steps", apath);
      if (get_bool(a, "Adaptive output frequency", apath))
        throw NotSupported(join_path(apath, "Adaptive output frequency"), "true");
      if (a.isSublist("Switch to Verlet")) {
        const std::string vpath = join_path(apath, "Switch to Verlet");
        Teuchos::ParameterList v = a.sublist("Switch to Verlet");
        if (v.isParameter("Output Frequency"))
          throw NotSupported(join_path(vpath, "Output Frequency"), "(value)", "the output lists keep their frequency");
        const auto* verlet = Registry<Solver>::instance().find("Verlet");
        verlet->spec().check(v, vpath);
        switch_to_verlet_ = verlet->make(v, vpath);
      }
    }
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
                         rc.output_context.nonlinear_solver_iterations};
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

    std::vector<double> du(n3), dir(n3), r(n3), rate(use_previous_rate ? previous_rate : std::vector<double>(v, v + n3)),
        trial(n3);
    std::vector<char> prescribed(n3);
    std::vector<float> saved_damage;
    const bool has_damage_field = s.fields.has_bond_field(field::bond_damage);
    int cuts_total = 0, cuts_this_step = 0;
    long long linear_total = 0;
    std::string history;  // residual histories of the attempts of the current load step
    double t_prev = times.front();
    struct RateStepGuard {  // rate-form materials see each load step as a time step (Scene::rate_dt)
      Scene& s;
      ~RateStepGuard() { s.rate_dt = 0.0; }
    } rate_guard{s};
    for (size_t k = 1; k < times.size(); ++k) {
      const double t = times[k], dt = t - t_prev;
      s.rate_dt = dt;
      if (has_damage_field) {
        const float* d = s.fields.bond(field::bond_damage);
        saved_damage.assign(d, d + s.local_bonds());
      }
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
      std::ostringstream attempt;
      attempt << "[" << fmt6(t_prev) << " -> " << fmt6(t) << "] " << fmt6(measure);
      int iterations = 0, linear = 0;
      std::vector<double> measures{measure};
      bool failed = false;
      std::string why;
      while (measure > tolerance && iterations < max_iterations_) {
        auto t0 = std::chrono::steady_clock::now();
        system.assemble(s, prescribed.data());
        auto t1 = std::chrono::steady_clock::now();
        const LinearSolveResult lin = system.solve(r.data(), dir.data());
        auto t2 = std::chrono::steady_clock::now();
        assemble_seconds_ += std::chrono::duration<double>(t1 - t0).count();
        solve_seconds_ += std::chrono::duration<double>(t2 - t1).count();
        linear += lin.iterations;
        ++iterations;
        if (!lin.converged) {
          failed = true;
          why = "the linear solve did not converge in " + std::to_string(lin.iterations) + " iterations" +
                (lin.message.empty() ? "" : ": " + lin.message);
          break;
        }
        for (int q = 0; q < n3; ++q)
          if (prescribed[q]) dir[q] = 0.0;
        measure = line_search(s, rc, t, du, dir, prescribed, r, measure, trial);
        attempt << ", " << fmt6(measure);
        measures.push_back(measure);
        if (verbose_ && log) std::fprintf(stderr, "  iteration %d: residual %s\n", iterations, fmt6(measure).c_str());
      }
      rc.output_context.nonlinear_solver_iterations += iterations;
      linear_total += linear;
      if (failed || !(measure <= tolerance)) {
        if (why.empty()) why = "not converged in " + std::to_string(iterations) + " Newton iterations" + stall_hint(measures);
        history += (history.empty() ? "" : "; ") + attempt.str() + " (" + why + ")";
        // Back to the last converged state.
        if (has_damage_field) std::copy(saved_damage.begin(), saved_damage.end(), s.fields.bond(field::bond_damage));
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
            rc.first_step += converged_steps;
            rc.initial_time = t_prev;
            rc.final_time = times.back();
            rc.first_solver = false;
            switch_to_verlet_->run(s, rc);
            return;
          }
          throw RunError(name_ + " (" + path_ + "): load step to time " + fmt6(t) + " did not converge (tolerance " +
                         fmt6(tolerance) + ") after " + std::to_string(cuts_this_step - 1) +
                         " halvings of this step (" + std::to_string(cuts_total - 1) + " in all); residual (" +
                         (infinity_weight_ > 0 ? "|r|_2 + 20 |r|_inf" : "|r|_2") + ") per Newton iteration of each attempt: " + history +
                         ". The outputs hold the last converged load step (time " + fmt6(t_prev) +
                         "). Try more load steps, a larger 'Maximum Solver Iterations' or 'Absolute Tolerance'.");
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
      ++converged_steps;
      const int global_step = rc.first_step + converged_steps;
      rc.write_outputs(global_step, t);
      if (log)
        std::fprintf(stderr, "%s: load step %d, t = %s: %d Newton iterations, %d linear iterations, residual %s (tolerance %s)\n", name_.c_str(),
                     global_step, fmt6(t).c_str(), iterations, linear, fmt6(measure).c_str(), fmt6(tolerance).c_str());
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
                   "%s: %d load steps, %lld Newton iterations, %lld linear iterations; stiffness assembly %.3f s, "
                   "linear solves %.3f s\n", name_.c_str(),
                   converged_steps, rc.output_context.nonlinear_solver_iterations, linear_total, assemble_seconds_,
                   solve_seconds_);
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

  // r = V (f + b) at y = x + u + du, zero on prescribed DOFs; returns Peridigm's measure
  // |r|_2 + 20 |r|_inf (QuasiStatic; NOX's plain |r|_2 for NOXQuasiStatic), infinite when not finite.
  double residual(Scene& s, RunControl& rc, double t, const std::vector<double>& du, const std::vector<char>& prescribed,
                  std::vector<double>& r) const {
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
    double sums[2] = {0.0, 0.0};  // sum of squares; max |r| (as a negative sum for one reduction)
    double local_max = 0.0;
    for (int q = 0; q < n3; ++q) {
      r[q] = prescribed[q] ? 0.0 : vol[q / 3] * (f[q] + (b ? b[q] : 0.0));
      sums[0] += r[q] * r[q];
      local_max = std::max(local_max, std::abs(r[q]));
      if (!std::isfinite(r[q])) local_max = INFINITY;
    }
    double total = 0.0, global_max = 0.0;
    MPI_Allreduce(&sums[0], &total, 1, MPI_DOUBLE, MPI_SUM, s.comm);
    MPI_Allreduce(&local_max, &global_max, 1, MPI_DOUBLE, MPI_MAX, s.comm);
    const double m = std::sqrt(total) + infinity_weight_ * global_max;
    return std::isfinite(m) ? m : INFINITY;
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
    if (full_step_) {
      for (size_t q = 0; q < n; ++q) du[q] += dir[q];
      return residual(s, rc, t, du, prescribed, r);
    }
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
  double assemble_seconds_ = 0, solve_seconds_ = 0;  // rank 0's wall time, for the summary line

 protected:
  QuasiStatic() = default;
  // Shared by both deck forms.
  void read_time_steps(const Teuchos::ParameterList& p, const std::string& path);
  std::string name_ = "QuasiStatic";
  double infinity_weight_ = 20.0;  // Peridigm's QuasiStatic measure; 0 for NOX's |r|_2
  bool full_step_ = false;         // NOX's "Full Step" line search
};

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

// `NOXQuasiStatic`: Peridigm's deck form for its NOX-driven quasi-statics, solved by the same
// Newton-Krylov load stepping as QuasiStatic (Kerf does not call NOX). What the deck's NOX lists
// choose maps onto it: NOX's convergence test (|r|_2 against the absolute tolerance, or the
// relative one times the reactions' norm), Newton directions, the matrix-free or assembled
// Jacobian, a backtracking or full-step line search; NOX options without a Kerf counterpart
// (nonlinear CG, trust regions, other line searches) are refused.
class NoxQuasiStatic : public QuasiStatic {
 public:
  static ComponentSpec spec() {
    return ComponentSpec("NOXQuasiStatic", "Peridigm's NOX quasi-static deck form, solved by Kerf's Newton-Krylov load stepping")
        .optional_string("Nonlinear Solver", "Line Search Based", "NOX solver: only Line Search Based", {"Line Search Based"})
        .optional_int("Number of Load Steps", 0, "equal load steps from Initial to Final Time (or give Time Steps)")
        .optional_string("Time Steps", "", "the times of the load steps, space-separated, starting at Initial Time")
        .optional_int("Max Solver Iterations", 50, "Newton iterations per load step attempt", 1)
        .optional_double("Absolute Tolerance", 0.0, "N", "convergence when |r|_2 <= this; 0: use Relative Tolerance", 0.0)
        .optional_double("Relative Tolerance", 1e-6, "", "without Absolute Tolerance: this times the norm of the reactions",
                         0.0, true)
        .optional_int("Max Age Of Prec", 1, "accepted (Kerf's block-Jacobi preconditioner is rebuilt every Newton iteration)")
        .optional_bool("Verbose", false, "log every Newton iteration's residual")
        .sublist("Direction", "Method: Newton, with Newton/Linear Solver (Jacobian Operator, Preconditioner, Max Iterations, Tolerance)")
        .sublist("Line Search", "Method: Polynomial or Backtrack (Kerf's backtracking), or Full Step");
  }

  NoxQuasiStatic(const Teuchos::ParameterList& p, const std::string& path) {
    path_ = path;
    name_ = "NOXQuasiStatic";
    infinity_weight_ = 0.0;  // NOX's NormF: the unscaled 2-norm
    read_time_steps(p, path);
    max_iterations_ = get_int(p, "Max Solver Iterations", path);
    absolute_ = get_double(p, "Absolute Tolerance", path);
    relative_ = get_double(p, "Relative Tolerance", path);
    verbose_ = get_bool(p, "Verbose", path);
    read_direction(p, path);
    read_line_search(p, path);
  }

 private:
  void read_direction(const Teuchos::ParameterList& p, const std::string& path) {
    if (!p.isSublist("Direction")) return;
    const std::string dpath = join_path(path, "Direction");
    Teuchos::ParameterList d = p.sublist("Direction");
    ComponentSpec("Direction", "NOX direction")
        .optional_string("Method", "Newton", "only Newton", {"Newton"})
        .sublist("Newton", "Linear Solver")
        .check(d, dpath);
    if (!d.isSublist("Newton")) return;
    const std::string npath = join_path(dpath, "Newton");
    Teuchos::ParameterList n = d.sublist("Newton");
    ComponentSpec("Newton", "NOX Newton direction").sublist("Linear Solver", "the linear solves").check(n, npath);
    if (!n.isSublist("Linear Solver")) return;
    const std::string lpath = join_path(npath, "Linear Solver");
    Teuchos::ParameterList l = n.sublist("Linear Solver");
    ComponentSpec("Linear Solver", "NOX linear solver")
        .optional_string("Jacobian Operator", "Matrix-Free", "Matrix-Free: Kerf's matrix-free tangent; Derivative: the assembled one",
                         {"Matrix-Free", "Derivative"})
        .optional_string("Preconditioner", "None", "None, or User Defined / AztecOO: Kerf's Jacobi",
                         {"None", "User Defined", "AztecOO"})
        .optional_int("Max Iterations", 0, "linear iterations per solve; 0: the number of unknowns")
        .optional_double("Tolerance", 1e-8, "", "relative residual of each linear solve (Kerf's default)", 0.0, true)
        .check(l, lpath);
    linear_.matrix_free = get_string(l, "Jacobian Operator", lpath) == "Matrix-Free";
    linear_.preconditioner = get_string(l, "Preconditioner", lpath) == "None" ? "None" : "Jacobi";
    linear_.max_iterations = get_int(l, "Max Iterations", lpath);
    linear_.tolerance = get_double(l, "Tolerance", lpath);
  }
  void read_line_search(const Teuchos::ParameterList& p, const std::string& path) {
    if (!p.isSublist("Line Search")) return;
    const std::string lpath = join_path(path, "Line Search");
    Teuchos::ParameterList l = p.sublist("Line Search");
    ComponentSpec("Line Search", "NOX line search")
        .optional_string("Method", "Full Step", "Polynomial or Backtrack: Kerf's backtracking; Full Step",
                         {"Polynomial", "Backtrack", "Full Step"})
        .check(l, lpath);
    full_step_ = get_string(l, "Method", lpath) == "Full Step";
  }
};
}  // namespace

KERF_REGISTER(Solver, "QuasiStatic", QuasiStatic)
KERF_REGISTER(Solver, "NOXQuasiStatic", NoxQuasiStatic)

}  // namespace kerf
