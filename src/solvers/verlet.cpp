// `Verlet`: explicit central-difference (velocity Verlet) integration, Peridigm's step counting.
#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "io/progress.hpp"
#include "solvers/solver.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

namespace kerf {

namespace {

class Verlet : public Solver {
 public:
  static ComponentSpec spec() {
    return ComponentSpec("Verlet", "explicit velocity-Verlet time integration")
        .optional_double("Fixed dt", 0.0, "s", "time step; when absent, the Silling-Askari stable estimate", 0.0)
        .optional_double("Safety Factor", 1.0, "", "multiplies the time step (fixed or estimated), as in Peridigm", 0.0,
                         true)
        .optional_double("Numerical Damping", 0.0, "",
                         "fraction of every free point's velocity removed per step, after the first half kick "
                         "(PeriHub's Peridigm: v <- (1 - eta) v); below 1. 0 (default): undamped; "
                         "-ln(1 - eta)/dt is the equivalent mass-proportional damping rate c (1/s)",
                         0.0)
        .optional_int("Output Frequency", 0, "accepted for Peridigm decks (the Output list's frequency is used)");
  }
  Verlet(const Teuchos::ParameterList& p, const std::string& path)
      : fixed_dt_(get_double(p, "Fixed dt", path)),
        safety_(get_double(p, "Safety Factor", path)),
        damping_(get_double(p, "Numerical Damping", path)),
        path_(path) {
    if (!(damping_ < 1.0))
      throw DeckError(join_path(path, "Numerical Damping"),
                      "value " + fmt(damping_) + " out of range (expected >= 0 and < 1: the fraction of the velocity "
                      "removed per step)");
  }

  void run(Scene& s, RunControl& rc) override {
    const double stable = stable_time_step(s);
    double dt = (fixed_dt_ > 0 ? fixed_dt_ : stable) * safety_;
    if (rc.resume) {
      // The checkpoint's step, so the time grid stays the same; the estimate may differ in the
      // last bits when the rank count changed (sums over neighbors in another order).
      if (std::abs(rc.resume->dt - dt) > 1e-10 * dt)
        throw DeckError(path_, "the time step " + fmt(dt) + " s differs from the checkpoint's " + fmt(rc.resume->dt) + " s");
      dt = rc.resume->dt;
    }
    const double t0 = rc.initial_time;
    // Peridigm: nsteps = floor((final - initial) / dt).
    const long long nsteps = static_cast<long long>(std::floor((rc.final_time - t0) / dt));
    if (rc.resume && rc.resume->solver_step > nsteps)
      throw DeckError(path_, "the checkpoint is at step " + std::to_string(rc.resume->solver_step) + " of this list, which now has " +
                                 std::to_string(nsteps) + " steps (Final Time lowered?)");
    const int n3 = 3 * s.dec.num_owned;
    double* u = s.fields.get(field::displacement);
    double* v = s.fields.get(field::velocity);
    double* a = s.fields.get(field::acceleration);
    double* y = s.fields.get(field::current_position);
    const double* x = s.fields.get(field::coordinates);
    BCState bc = s.bc_state();
    const double half_dt = 0.5 * dt;
    const double keep = 1.0 - damping_;

    auto force_timed = [&](double t) {
      auto start = std::chrono::steady_clock::now();
      s.time = t;
      s.evaluate_internal_force(dt);
      rc.force_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      s.compute_acceleration(t);
    };

    const long long first = rc.resume ? rc.resume->solver_step + 1 : 1;
    if (rc.first_solver && !rc.resume) {
      for (auto& c : s.conditions) c->apply_initial(bc, t0);
      s.set_current_position();
      force_timed(t0);
      rc.write_outputs(rc.first_step, t0);
    }
    auto position = [&](long long step) {
      return RunPosition{rc.solver_index, step, rc.first_step + static_cast<int>(step), t0 + step * dt, dt,
                         rc.output_context.nonlinear_solver_iterations, rc.output_context.linear_solver_iterations};
    };
    Progress progress(rc.quiet || s.rank != 0, nsteps, static_cast<double>(s.global_bonds));
    if (s.rank == 0 && !rc.quiet)
      progress.note("Verlet: dt = " + fmt(dt) + " s (stable estimate " + fmt(stable) + " s), " +
                    std::to_string(nsteps) + " steps" +
                    (damping_ > 0 ? ", numerical damping " + fmt(damping_) + " per step (c = " +
                                        fmt(-std::log1p(-damping_) / dt) + " 1/s)"
                                  : std::string()));
    for (long long step = first; step <= nsteps; ++step) {
      const double t_old = t0 + (step - 1) * dt, t_new = t0 + step * dt;
      // The half kick, then Numerical Damping (PeriHub's Peridigm): v^{n+1/2} <- (1 - eta)
      // v^{n+1/2}, before the prescribed DOFs take their velocity (so they are not damped); undamped,
      // keep = 1 leaves every bit as it was.
      for (int k = 0; k < n3; ++k) v[k] = (v[k] + half_dt * a[k]) * keep;
      for (auto& c : s.conditions) c->set_velocity(bc, t_old, t_new);
      // y = (x + u^n) + dt v^{n+1/2}, then u^{n+1} = u^n + dt v^{n+1/2}: Peridigm's order of
      // operations, so results agree to the last bit where the arithmetic is the same.
      for (int k = 0; k < n3; ++k) y[k] = x[k] + u[k] + dt * v[k];
      for (int k = 0; k < n3; ++k) u[k] += dt * v[k];
      force_timed(t_new);
      for (int k = 0; k < n3; ++k) v[k] += half_dt * a[k];
      s.fields.advance_state();
      const int global_step = rc.first_step + static_cast<int>(step);
      // Checked before any record is written, so a blown-up state never reaches an output file.
      if (step % 64 == 0 || step == nsteps || rc.output_due(global_step)) check_finite(s, step, t_new, dt, stable);
      rc.write_outputs(global_step, t_new);
      progress.update(step, t_new);
      // A signal may reach the ranks at different steps: they agree on it every 16 steps (every
      // step when serial), then write the completed step and stop together.
      const bool sync_point = s.num_ranks == 1 || step % 16 == 0 || step == nsteps;
      rc.checkpoints->step_completed(position(step), sync_point);
      if (sync_point) {
        int mine = interrupt_requested(), any = 0;
        MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, s.comm);
        if (any) {
          check_finite(s, step, t_new, dt, stable);
          // The checkpoint first: it records the outputs without the extra record below, so a
          // resumed run's files equal an uninterrupted run's.
          const std::string checkpoint = rc.checkpoints->write(position(step));
          rc.write_outputs(global_step, t_new, true);
          progress.finish();
          throw Interrupted("interrupted after step " + std::to_string(step) + " of " + std::to_string(nsteps) +
                            " (time " + fmt(t_new) + " s); every output holds the state up to that step; checkpoint " +
                            checkpoint);
        }
      }
    }
    progress.finish();
    // Peridigm writes its restart files at the end of every solver list.
    if (rc.checkpoints->enabled()) rc.checkpoints->write(position(nsteps));
    if (nsteps >= first) rc.steps_taken += nsteps - first + 1;
    rc.first_step += static_cast<int>(nsteps);
  }

 private:
  static std::string fmt(double v) {
    std::ostringstream os;
    os.precision(6);
    os << v;
    return os.str();
  }

  // A blown-up solution (a non-finite displacement, or one a thousand times the body's size)
  // stops the run with what was written kept, never NaN output.
  void check_finite(Scene& s, long long step, double t, double dt, double stable) {
    const double* u = s.fields.get(field::displacement);
    const double limit2 = 1e6 * s.size_squared;
    int bad = 0;
    for (int i = 0; i < s.dec.num_owned && !bad; ++i) {
      const double u2 = u[3 * i] * u[3 * i] + u[3 * i + 1] * u[3 * i + 1] + u[3 * i + 2] * u[3 * i + 2];
      bad = !(u2 <= limit2);  // also true for NaN
    }
    int any = 0;
    MPI_Allreduce(&bad, &any, 1, MPI_INT, MPI_MAX, s.comm);
    if (!any) return;
    std::string cause = dt > stable ? "the time step " + fmt(dt) + " s exceeds the stable estimate " + fmt(stable) +
                                          " s: lower 'Fixed dt' or 'Safety Factor' in " + path_
                                    : "loads or boundary conditions too strong for the material, or a material instability";
    throw RunError("solution blew up (non-finite or runaway displacement) by step " + std::to_string(step) + ", time " + fmt(t) +
                   " s; likely cause: " + cause + ". Output up to the last written record is kept.");
  }

  double fixed_dt_, safety_, damping_;
  std::string path_;
};

}  // namespace

KERF_REGISTER(Solver, "Verlet", Verlet)

}  // namespace kerf
