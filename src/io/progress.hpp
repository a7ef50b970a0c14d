#pragma once
// The progress line of long runs: percent, step, simulated time, ETA, bond updates per second.
#include <chrono>
#include <string>

namespace kerf {

class Progress {
 public:
  Progress(bool silent, long long total_steps, double bonds_per_step);
  void note(const std::string& line) const;  // a line of its own
  void update(long long step, double time);  // prints at most every couple of seconds
  void finish();

 private:
  bool silent_;
  long long total_;
  double bonds_;
  bool printed_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace kerf
