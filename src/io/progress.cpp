#include "io/progress.hpp"

#include <cstdio>

namespace kerf {

Progress::Progress(bool silent, long long total_steps, double bonds_per_step)
    : silent_(silent), total_(total_steps), bonds_(bonds_per_step), start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::note(const std::string& line) const {
  if (!silent_) std::fprintf(stderr, "%s\n", line.c_str());
}

void Progress::update(long long step, double time) {
  if (silent_) return;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < 2.0 && step != total_) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta = step > 0 ? elapsed * (total_ - step) / step : 0.0;
  const double rate = elapsed > 0 ? bonds_ * step / elapsed : 0.0;
  std::fprintf(stderr, "\r%5.1f%%  step %lld/%lld  t = %.6g s  ETA %.0f s  %.3g bond updates/s   ",
               total_ > 0 ? 100.0 * step / total_ : 100.0, step, total_, time, eta, rate);
  printed_ = true;
}

void Progress::finish() {
  if (printed_ && !silent_) std::fprintf(stderr, "\n");
  printed_ = false;
}

}  // namespace kerf
